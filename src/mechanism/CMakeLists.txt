# The mechanism library (docs/equations.md §8); sources are listed here as they are added.
sixbar_library(mechanism
  SOURCES
    linkage.cc
    synthesis_system.cc
    stephenson_lanes.cc
    symmetry.cc
    task_positions.cc
    position_analysis.cc
    crank_turn.cc
    crank_samples.cc
    sextic_family.cc
    real_configuration.cc
    task_interpolant.cc
    function_analysis.cc
    newton.cc
    uneliminated_system.cc
    task_space_system.cc
  DEPS sixbar_homotopy Eigen3::Eigen)
sixbar_eigen_sources(position_analysis.cc)
