# The synthesis layer (docs/generic-set.md): monodromy over the
# Stephenson II system with its symmetry group, the generic set file, and parameter homotopies to tasks.
sixbar_library(synthesis
  SOURCES start_pair.cc generic_set.cc generic_set_status.cc generic_set_statistics.cc synthesize.cc
    first_stretch.cc final_stretch.cc finite_orbits.cc verify_generic_set.cc
    task_space_set.cc task_space_start.cc
    route.cc route_pilot.cc cognate_rescue.cc cognate_choice.cc
  DEPS sixbar_mechanism sixbar_homotopy sixbar_io_base Eigen3::Eigen)
sixbar_eigen_sources(start_pair.cc task_space_start.cc)
