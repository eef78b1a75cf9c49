# Tests of src/kinematics, one file per header.
sixbar_test(kinematics_test
  SOURCES dual_quaternion_test.cc trr_chain_test.cc tr_inverse_kinematics_test.cc
  DEPS sixbar_kinematics)
