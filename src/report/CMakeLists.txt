# The report stage (docs/report.md): typed results in, one self-contained report.html out. No numerics.
sixbar_library(report
  SOURCES html.cc tables.cc figures.cc animation.cc animation_script.cc report.cc
  DEPS sixbar_io sixbar_trajectory)
