# Command-line tests: run the seastate executable and check its output and exit status.
add_test(NAME cli.smoke COMMAND seastate summary)
set_tests_properties(cli.smoke PROPERTIES LABELS cli)

# `seastate run`: the export read back with VTK and compared with core.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOXML IOXMLParser)
add_executable(seastate_run_tests
  Process.cpp
  RunCommandTest.cpp
)
target_include_directories(seastate_run_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/vis")
target_link_libraries(seastate_run_tests PRIVATE seastate_scenario SeaState::core ${VTK_LIBRARIES}
                      GTest::gtest_main)
target_compile_definitions(seastate_run_tests PRIVATE SEASTATE_EXECUTABLE="$<TARGET_FILE:seastate>")
add_dependencies(seastate_run_tests seastate)
vtk_module_autoinit(TARGETS seastate_run_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_run_tests)
gtest_discover_tests(seastate_run_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
