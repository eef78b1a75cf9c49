# Test support, linked by tests and benchmarks only (README.md, "Layout"): linkages planted with tasks and a
# target (planting.h), the planted linkage's preimage at a generic set's parameters (planted_preimage.h),
# planted cases read from files (planted_cases.h),
# and known problems that validate the homotopy engine (validation/, docs/validation.md). Included as
# "support/x.h"; the namespaces are those of the layers they serve.
sixbar_library(test_support
  SOURCES planting.cc planted_preimage.cc planted_cases.cc
    validation/fourbar_nine_point.cc validation/fourbar_cognates.cc validation/nine_point_solve.cc
  DEPS sixbar_synthesis sixbar_mechanism sixbar_homotopy sixbar_io nlohmann_json::nlohmann_json Eigen3::Eigen)
sixbar_eigen_sources(validation/nine_point_solve.cc)
