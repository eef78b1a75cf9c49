# Tests of src/trajectory, one file per header.
