# libFuzzer targets (clang only; the asan preset): the scenario reader and the command line's
# argument handling. Each corpus replays as a ctest, so every input found to crash stays a
# regression test; scripts/fuzz.sh runs the fuzzers themselves for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SEASTATE_BUILD_FUZZERS needs clang (use the asan preset)")
endif()

add_executable(seastate_fuzz_scenario ScenarioFuzzer.cpp)
target_link_libraries(seastate_fuzz_scenario PRIVATE seastate_scenario SeaState::core)
target_link_options(seastate_fuzz_scenario PRIVATE -fsanitize=fuzzer)
seastate_configure_target(seastate_fuzz_scenario)

add_executable(seastate_fuzz_cli CliFuzzer.cpp)
target_link_libraries(seastate_fuzz_cli PRIVATE seastate_cli)
target_link_options(seastate_fuzz_cli PRIVATE -fsanitize=fuzzer)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore IOXML)
vtk_module_autoinit(TARGETS seastate_fuzz_cli MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_fuzz_cli)

# -runs=0 executes every corpus file once and stops. The CLI corpus names scenario files relative
# to the source folder, so it runs there.
set(fuzz_options -runs=0 -timeout=10 -rss_limit_mb=2048)
add_test(NAME fuzz_scenario_corpus
         COMMAND seastate_fuzz_scenario ${fuzz_options} "${CMAKE_CURRENT_SOURCE_DIR}/scenario"
                 "${PROJECT_SOURCE_DIR}/tests/bad_inputs/scenarios"
         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(fuzz_scenario_corpus PROPERTIES LABELS core)
add_test(NAME fuzz_cli_corpus
         COMMAND seastate_fuzz_cli ${fuzz_options} "${CMAKE_CURRENT_SOURCE_DIR}/cli"
         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(fuzz_cli_corpus PROPERTIES LABELS cli)
