add_executable(test_shapes test_shapes.cpp)
target_link_libraries(test_shapes PRIVATE silo_core GTest::gtest_main)
silo_warnings(test_shapes)
gtest_discover_tests(test_shapes)
