# Benchmarks (Google Benchmark), ctest label bench: excluded from the default test run.
find_package(benchmark REQUIRED)

add_executable(bench_grid ViewGridBench.cpp)
target_link_libraries(bench_grid PRIVATE SeaState::core benchmark::benchmark_main)
seastate_configure_target(bench_grid)
add_test(NAME bench_grid COMMAND bench_grid --benchmark_repetitions=5
                                            --benchmark_report_aggregates_only=true)
set_tests_properties(bench_grid PROPERTIES LABELS bench)

# The fast evaluator against the reference evaluator and the machine's float FMA peak.
add_executable(bench_evaluate EvaluateBenchmark.cpp)
target_link_libraries(bench_evaluate PRIVATE SeaState::core benchmark::benchmark Threads::Threads)
target_compile_definitions(bench_evaluate PRIVATE SEASTATE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
seastate_configure_target(bench_evaluate)
# FFTW (single precision), when present, is timed in the same run as a peer: optional.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(FFTW3F IMPORTED_TARGET fftw3f)
endif()
if(FFTW3F_FOUND)
  target_link_libraries(bench_evaluate PRIVATE PkgConfig::FFTW3F)
  target_compile_definitions(bench_evaluate PRIVATE SEASTATE_HAVE_FFTW=1)
else()
  message(STATUS "bench_evaluate: fftw3f not found, the FFT peer is left out")
endif()
add_test(NAME bench.evaluate COMMAND bench_evaluate --benchmark_repetitions=3
                                     --benchmark_report_aggregates_only=true)
set_tests_properties(bench.evaluate PROPERTIES LABELS bench)

# The ParaView export: frames per second written per compression, and where the time goes.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore IOXML)
add_executable(bench_export ExportBenchmark.cpp)
target_link_libraries(bench_export PRIVATE SeaState::vis benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_export MODULES ${VTK_LIBRARIES})
seastate_configure_target(bench_export)
add_test(NAME bench.export COMMAND bench_export --benchmark_repetitions=3
                                   --benchmark_report_aggregates_only=true)
set_tests_properties(bench.export PROPERTIES LABELS bench)

# The export's block compressors against VTK's own zlib compressor: MB/s and ratio per level.
add_executable(bench_compression CompressionBenchmark.cpp)
target_include_directories(bench_compression PRIVATE "${PROJECT_SOURCE_DIR}/vis/src")
target_link_libraries(bench_compression PRIVATE SeaState::vis benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_compression MODULES ${VTK_LIBRARIES})
seastate_configure_target(bench_compression)
add_test(NAME bench.compression COMMAND bench_compression --benchmark_repetitions=3
                                        --benchmark_report_aggregates_only=true)
set_tests_properties(bench.compression PROPERTIES LABELS bench)

# The wind model's retarget while the wind turns (1024 directions, class 6): time per step.
add_executable(bench_wind_model WindModelBenchmark.cpp)
target_link_libraries(bench_wind_model PRIVATE SeaState::core benchmark::benchmark)
seastate_configure_target(bench_wind_model)
add_test(NAME bench.wind_model COMMAND bench_wind_model --benchmark_min_time=1)
set_tests_properties(bench.wind_model PROPERTIES LABELS bench)

# Reading scenario text in the worst shapes (tests/cli/ScenarioShapes.h): time per file.
add_executable(bench_scenario_parse ScenarioParseBenchmark.cpp)
target_link_libraries(bench_scenario_parse PRIVATE seastate_scenario benchmark::benchmark)
seastate_configure_target(bench_scenario_parse)
add_test(NAME bench.scenario_parse COMMAND bench_scenario_parse --benchmark_repetitions=3
                                           --benchmark_report_aggregates_only=true)
set_tests_properties(bench.scenario_parse PROPERTIES LABELS bench)
