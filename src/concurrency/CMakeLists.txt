# The one way to run in parallel (docs/homotopy.md, "Threads"): the thread count, a group of threads safe
# to leave by an exception, a parallel for over indices and an ordered pipeline. Below every numerics
# library; knows nothing of paths.
sixbar_library(concurrency
  SOURCES thread_count.cc
  DEPS Threads::Threads)
