# The silo benchmark's log summariser (run by tests/benchmarks/silo/run.sh, not by ctest).
add_executable(bench_summary bench_summary.cpp)
target_link_libraries(bench_summary PRIVATE csd)    # csd brings nlohmann_json
silo_warnings(bench_summary)
# the MPI message time that bounds the 2-rank speed-up (run.sh)
add_executable(pingpong pingpong.cpp)
target_link_libraries(pingpong PRIVATE MPI::MPI_CXX)
silo_warnings(pingpong)
