# The candidates stage (docs/candidates.md): task positions from a joint function, design candidates from
# a synthesis, their batch analysis, rank order and Table 4, and the choice of one generator per joint.
sixbar_library(candidates
  SOURCES task_selection.cc candidate_set.cc candidate_analysis.cc cognate_motion.cc motion_extent.cc ranking.cc table4.cc evaluation.cc generator_search.cc refinement.cc
  DEPS sixbar_mechanism sixbar_synthesis sixbar_homotopy sixbar_trajectory sixbar_concurrency Eigen3::Eigen)
sixbar_eigen_sources(refinement.cc)
