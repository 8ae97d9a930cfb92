# Benchmarks (Google Benchmark), ctest label bench: excluded from the default test run.
find_package(benchmark REQUIRED)

add_executable(bench_grid ViewGridBench.cpp)
target_link_libraries(bench_grid PRIVATE SeaState::core benchmark::benchmark_main)
seastate_configure_target(bench_grid)
add_test(NAME bench_grid COMMAND bench_grid --benchmark_repetitions=5
                                            --benchmark_report_aggregates_only=true)
set_tests_properties(bench_grid PROPERTIES LABELS bench)
