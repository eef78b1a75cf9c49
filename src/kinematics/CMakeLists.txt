# The kinematics library (DESIGN.md §4); sources are listed here as they are added.
