# Unit tests of the analysis library and the csd CLI (run as a child process).
add_executable(csd_tests
  test_readers.cpp
  test_fit.cpp
  test_window.cpp
  test_hinge.cpp
  test_stability_study.cpp
  test_csdfit.cpp
  test_stability.cpp
  test_table.cpp
  test_cli.cpp
  test_profile.cpp
  test_beverloo.cpp
  test_avalanche.cpp
  test_bad_inputs.cpp
  test_replicas.cpp
  test_packing.cpp
  test_budget.cpp
  test_csdmodel.cpp
  test_coverage.cpp
  test_stream.cpp
  test_shape_table.cpp
  test_thresholds.cpp
  test_columns.cpp
  test_drift.cpp
  test_beyond.cpp
  test_report.cpp
  test_causes.cpp
  test_report_tables.cpp
  test_collect.cpp)
target_link_libraries(csd_tests PRIVATE csd GTest::gtest GTest::gtest_main)
target_compile_definitions(csd_tests PRIVATE
  CSD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CSD_BIN="$<TARGET_FILE:csd_cli>")
add_dependencies(csd_tests csd_cli)
silo_warnings(csd_tests)
gtest_discover_tests(csd_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
