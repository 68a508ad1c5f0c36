# Benchmarks: built with the project, run by tests/benchmarks/run (never by ctest).
find_package(benchmark QUIET)
if(SILO_BUILD_ANALYSIS AND benchmark_FOUND)
  add_subdirectory(analysis)
endif()
if(SILO_BUILD_PLUGIN AND SILO_BUILD_ANALYSIS)
  add_subdirectory(silo)
endif()
