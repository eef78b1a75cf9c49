# The synthesis layer (docs/generic-set.md): monodromy over the
# Stephenson II system with its symmetry group, the generic set file, and parameter homotopies to tasks.
sixbar_library(synthesis
  SOURCES start_pair.cc generic_set.cc synthesize.cc verify_generic_set.cc planted_preimage.cc
    task_space_set.cc task_space_start.cc
    route.cc route_pilot.cc cognate_rescue.cc cognate_choice.cc
  DEPS sixbar_mechanism sixbar_homotopy sixbar_io Eigen3::Eigen)
sixbar_eigen_sources(start_pair.cc task_space_start.cc)
