sixbar_library(homotopy
  SOURCES double_double.cc
          path_result.cc linear_solver.cc homotopy.cc parameter_homotopy.cc total_degree.cc
          tracker.cc solve.cc
          expression.cc expanded_polynomial.cc straight_line_program.cc polynomial_system.cc bertini_parser.cc
          monodromy.cc set_file.cc solution_store.cc
  DEPS Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json)
# Complex products and quotients without the C99 Annex G inf/NaN recovery (a branch and a libcall on every
# product): the tracker keeps |x| far below 1e154 and treats non-finite values as failures itself.
target_compile_options(sixbar_homotopy PRIVATE -fcx-limited-range)
