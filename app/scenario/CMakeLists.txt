# Scenario files (JSON) into core::Scenario; shared by the CLI, the GUI and Python.
seastate_add_library(seastate_scenario
  SOURCES
    src/ScenarioJson.cpp
  HEADERS
    include/seastate/app/scenario/ScenarioJson.h
  PUBLIC SeaState::core seastate_measured
  PRIVATE seastate_input nlohmann_json::nlohmann_json
)
