# The driver of the side-by-side benchmark against PHCpack (run.py in this folder).
add_executable(phc_files phc_files.cc)
target_link_libraries(phc_files PRIVATE sixbar_homotopy)
sixbar_configure_target(phc_files)
