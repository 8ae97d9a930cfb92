# Command-line tests: run the seastate executable and check its output and exit status.
find_package(nlohmann_json 3.10 REQUIRED)

add_executable(seastate_cli_tests
  TransitionCliTest.cpp
  BadInputTest.cpp
  BandOptionTest.cpp
  CliRunner.cpp
  ExportInputsFoamWecSimTest.cpp
  ExportInputsTest.cpp
  CommandMatrixTest.cpp
  FrequencyOptionTest.cpp
  KinematicsCommandTest.cpp
  MeasuredCommandsTest.cpp
  ModelCommandsTest.cpp
  NameOptionsTest.cpp
  OutputConventionsTest.cpp
  ProbeGaugeTest.cpp
  ScenarioShapesTest.cpp
  StatsCommandTest.cpp
)
find_package(ZLIB REQUIRED)
target_link_libraries(seastate_cli_tests PRIVATE seastate_scenario SeaState::core nlohmann_json::nlohmann_json
                                                 ZLIB::ZLIB GTest::gtest_main)
target_compile_definitions(seastate_cli_tests PRIVATE
  SEASTATE_EXECUTABLE="$<TARGET_FILE:seastate>"
  SEASTATE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  SEASTATE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
add_dependencies(seastate_cli_tests seastate)
seastate_configure_target(seastate_cli_tests)
seastate_unity_build(seastate_cli_tests)
gtest_discover_tests(seastate_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
add_test(NAME cli.smoke COMMAND seastate summary)
set_tests_properties(cli.smoke PROPERTIES LABELS cli)
# The fast point evaluator agrees with the reference to 1e-5 m, also far out and late.
add_test(NAME cli.probe.agrees COMMAND seastate probe --check-reference --x0 1e6 --z0 -1e6
                                       --t0 1e6 --duration 20 --dt 0.5)
set_tests_properties(cli.probe.agrees PROPERTIES LABELS cli)
add_test(NAME cli.probe.reference COMMAND seastate probe --reference --duration 1)
set_tests_properties(cli.probe.reference PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "^t \\(s\\),dx \\(m\\),dy \\(m\\),dz \\(m\\)")

# `seastate run`: the export read back with VTK and compared with core.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOXML IOXMLParser)
add_executable(seastate_run_tests
  KinematicsVolumeCommandTest.cpp
  MemoryEstimateTest.cpp
  OutputErrorsTest.cpp
  Process.cpp
  RunCommandTest.cpp
  RunDryRunTest.cpp
)
target_include_directories(seastate_run_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/vis")
target_link_libraries(seastate_run_tests PRIVATE seastate_scenario SeaState::core ${VTK_LIBRARIES}
                      GTest::gtest_main)
target_compile_definitions(seastate_run_tests PRIVATE SEASTATE_EXECUTABLE="$<TARGET_FILE:seastate>"
                           SEASTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(seastate_run_tests seastate)
vtk_module_autoinit(TARGETS seastate_run_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_run_tests)
seastate_unity_build(seastate_run_tests)
gtest_discover_tests(seastate_run_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
