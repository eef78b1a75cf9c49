# Tests of src/kinematics, one file per header.
