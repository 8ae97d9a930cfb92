# Application tests: scenario files, and the seastate command line run as a separate process.
find_package(nlohmann_json 3.10 REQUIRED)

add_executable(seastate_app_tests
  MeasuredScenarioTest.cpp
  RecordSummaryTest.cpp
  ScenarioJsonTest.cpp
  TransitionCliTest.cpp
)
target_link_libraries(seastate_app_tests PRIVATE seastate_scenario SeaState::core
                      nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(seastate_app_tests PRIVATE
  SEASTATE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios"
  SEASTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SEASTATE_EXECUTABLE="$<TARGET_FILE:seastate>")
add_dependencies(seastate_app_tests seastate)
seastate_configure_target(seastate_app_tests)
gtest_discover_tests(seastate_app_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
