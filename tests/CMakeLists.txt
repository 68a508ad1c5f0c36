# The pass/fail suite (ctest). Benchmarks live in tests/benchmarks and are not part of it.
if(SILO_BUILD_ANALYSIS)
  add_subdirectory(unit/analysis)
endif()
if(SILO_BUILD_PLUGIN)
  add_subdirectory(unit/plugin)
  add_subdirectory(lammps)
endif()
