# Benchmarks: built with the project, run by tests/benchmarks/run (never by ctest).
find_package(benchmark QUIET)
if(SILO_BUILD_ANALYSIS AND benchmark_FOUND)
  add_subdirectory(analysis)
endif()
