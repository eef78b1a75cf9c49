# The kinematics library (DESIGN.md §4): dual quaternions, the TRR chain, its inverse kinematics.
sixbar_library(kinematics
  SOURCES quaternion.cc dual_quaternion.cc trr_chain.cc tr_inverse_kinematics.cc
  DEPS Eigen3::Eigen)
