# The readers' fuzz targets (clang's libFuzzer with ASan/UBSan, run by scripts/fuzz.sh) and, in
# every other build, the replay of their committed corpus and the truncated-series property test.
add_library(csd_fuzz_inputs STATIC fuzz_inputs.cpp)
target_link_libraries(csd_fuzz_inputs PUBLIC csd)
silo_warnings(csd_fuzz_inputs)

if(SILO_FUZZ)
  foreach(target AveTime Dump Log Runs Avalanches)
    string(TOLOWER ${target} name)
    add_executable(fuzz_${name} fuzz_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE CSD_FUZZ_TARGET=${target})
    target_link_libraries(fuzz_${name} PRIVATE csd_fuzz_inputs)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    silo_warnings(fuzz_${name})
  endforeach()
else()
  add_executable(csd_fuzz_corpus_tests test_corpus.cpp)
  target_link_libraries(csd_fuzz_corpus_tests PRIVATE csd_fuzz_inputs GTest::gtest GTest::gtest_main)
  target_compile_definitions(csd_fuzz_corpus_tests PRIVATE
    CSD_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus"
    CSD_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/unit/analysis/data")
  silo_warnings(csd_fuzz_corpus_tests)
  gtest_discover_tests(csd_fuzz_corpus_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
