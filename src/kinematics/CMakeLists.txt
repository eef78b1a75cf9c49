# The kinematics library (docs/equations.md §8): dual quaternions, the TRR chain, its inverse kinematics.
sixbar_library(kinematics
  SOURCES quaternion.cc dual_quaternion.cc trr_chain.cc tr_inverse_kinematics.cc
  DEPS Eigen3::Eigen)
