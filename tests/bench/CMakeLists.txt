# Benchmarks (Google Benchmark, ctest label bench, excluded from the default run): the view grid's
# construction; the fast evaluator against the reference evaluator and the machine's FMA peak.
find_package(benchmark REQUIRED)

add_executable(bench_grid ViewGridBench.cpp)
target_link_libraries(bench_grid PRIVATE SeaState::core benchmark::benchmark_main)
seastate_configure_target(bench_grid)
add_test(NAME bench_grid COMMAND bench_grid --benchmark_repetitions=5
                                            --benchmark_report_aggregates_only=true)
set_tests_properties(bench_grid PROPERTIES LABELS bench)

add_executable(bench_evaluate EvaluateBenchmark.cpp)
target_link_libraries(bench_evaluate PRIVATE SeaState::core benchmark::benchmark Threads::Threads)
seastate_configure_target(bench_evaluate)
add_test(NAME bench.evaluate COMMAND bench_evaluate --benchmark_repetitions=3
                                     --benchmark_report_aggregates_only=true)
set_tests_properties(bench.evaluate PROPERTIES LABELS bench)
