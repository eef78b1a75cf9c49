# Tests of src/candidates, one file per header.
sixbar_test(candidates_test
  SOURCES
    task_selection_test.cc
    candidate_set_test.cc
    evaluation_test.cc
    generator_search_test.cc
    cognate_analysis_test.cc
    refinement_test.cc
  DEPS sixbar_candidates sixbar_test_support)
