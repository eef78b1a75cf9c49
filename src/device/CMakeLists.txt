# The device stage (paper §9, Fig. 7-9): the four generators packaged on one crank, their dimension tables
# and fabrication outlines, and the simulation of the device against the target motion (docs/device.md).
sixbar_library(device
  SOURCES device.cc branch_following.cc packaging.cc dimension_table.cc fabrication_outline.cc simulation.cc
  DEPS sixbar_kinematics sixbar_trajectory sixbar_mechanism)
