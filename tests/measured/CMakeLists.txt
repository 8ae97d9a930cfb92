# The measured library: buoy and CSV spectra read from their files, and a record's summary.
add_executable(seastate_measured_tests
  RecordSummaryTest.cpp
)
target_link_libraries(seastate_measured_tests PRIVATE seastate_measured SeaState::core
                      GTest::gtest_main)
target_compile_definitions(seastate_measured_tests PRIVATE SEASTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
seastate_configure_target(seastate_measured_tests)
gtest_discover_tests(seastate_measured_tests PROPERTIES LABELS app DISCOVERY_TIMEOUT 60)
