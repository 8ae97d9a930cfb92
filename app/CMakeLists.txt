# app: the seastate command line (and, later, the GUI). Wiring only; physics lives in core.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_executable(seastate
  cli/main.cpp
  cli/ModelOptions.cpp
  cli/TextOutput.cpp
  cli/SpectrumCommand.cpp
  cli/ComponentsCommand.cpp
  cli/ProbeCommand.cpp
  cli/SummaryCommand.cpp
)
target_link_libraries(seastate PRIVATE SeaState::core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(seastate PRIVATE SEASTATE_VERSION="${PROJECT_VERSION}")
seastate_configure_target(seastate)
