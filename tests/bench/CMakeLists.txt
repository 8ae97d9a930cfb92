# Benchmarks (ctest label bench, excluded from the default run): the fast evaluator against the
# reference evaluator and the machine's float FMA peak.
find_package(benchmark REQUIRED)

add_executable(bench_evaluate EvaluateBenchmark.cpp)
target_link_libraries(bench_evaluate PRIVATE SeaState::core benchmark::benchmark Threads::Threads)
seastate_configure_target(bench_evaluate)
add_test(NAME bench.evaluate COMMAND bench_evaluate --benchmark_repetitions=3
                                     --benchmark_report_aggregates_only=true)
set_tests_properties(bench.evaluate PROPERTIES LABELS bench)
