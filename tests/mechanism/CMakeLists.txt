# Tests of src/mechanism, one file per header.
