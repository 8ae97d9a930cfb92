# The scenario library: scenario files (JSON) into core::Scenario, measured scenarios among them.
find_package(nlohmann_json 3.10 REQUIRED)

add_executable(seastate_scenario_tests
  MeasuredScenarioTest.cpp
  ScenarioJsonTest.cpp
)
target_link_libraries(seastate_scenario_tests PRIVATE seastate_scenario SeaState::core
                      nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(seastate_scenario_tests PRIVATE
  SEASTATE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios"
  SEASTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
seastate_configure_target(seastate_scenario_tests)
seastate_unity_build(seastate_scenario_tests)
gtest_discover_tests(seastate_scenario_tests PROPERTIES LABELS app DISCOVERY_TIMEOUT 60)
