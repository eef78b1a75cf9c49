sixbar_test(concurrency_test
  SOURCES thread_group_test.cc parallel_for_test.cc ordered_pipeline_test.cc
  DEPS sixbar_concurrency)
