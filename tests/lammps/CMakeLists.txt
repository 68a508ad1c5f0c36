# LAMMPS-level tests: styles run in-process (as LAMMPS's own unittest does), and lmp_silo /
# mpirun / plugin load as child processes where LAMMPS must be able to end the process.
set(SILO_PLUGIN_LMP "" CACHE FILEPATH "lmp with the PLUGIN package, for the plugin load test")

add_library(silo_testlib STATIC silo_test.cpp)
silo_lammps_headers(silo_testlib)
target_include_directories(silo_testlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(silo_testlib PUBLIC silo_styles LAMMPS::lammps GTest::gtest MPI::MPI_CXX)
target_compile_definitions(silo_testlib PUBLIC
  SILO_LMP_SILO="$<TARGET_FILE:lmp_silo>"
  SILO_PLUGIN_SO="$<TARGET_FILE:siloplugin>"
  SILO_PLUGIN_LMP="${SILO_PLUGIN_LMP}"
  SILO_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  SILO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
silo_warnings(silo_testlib)

# label lammps and target silo_lammps_tests: scripts/test.sh builds and runs only these against a
# second LAMMPS version (ctest -L lammps)
set(_silo_lammps_tests test_obstacle test_outflow test_processes test_stability test_extremes
                       test_computes
                       test_mpi test_pair2d)
foreach(t ${_silo_lammps_tests})
  add_executable(${t} ${t}.cpp)
  silo_lammps_headers(${t})
  target_link_libraries(${t} PRIVATE silo_testlib)
  silo_warnings(${t})
  add_dependencies(${t} lmp_silo siloplugin)
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS lammps)
endforeach()
add_custom_target(silo_lammps_tests DEPENDS ${_silo_lammps_tests})
