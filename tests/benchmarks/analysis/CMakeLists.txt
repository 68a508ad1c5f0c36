# Parsing throughput of the readers on generated 1 GB files (not part of ctest); see run.sh.
add_executable(csd_bench_parse bench_parse.cpp)
target_link_libraries(csd_bench_parse PRIVATE csd benchmark::benchmark)
silo_warnings(csd_bench_parse)

# Long series modelled on a real one, for the end-to-end `csd run` benchmark (run_large.sh).
add_executable(csd_gen_series gen_series.cpp)
target_link_libraries(csd_gen_series PRIVATE csd)
silo_warnings(csd_gen_series)
