# Soak tests (label soak): long runs that must stay finite, bounded and flat in memory. They run in
# the ci preset only; the sanitizer preset would make them slow without finding more.
add_executable(seastate_soak_tests WindSoakTest.cpp)
target_link_libraries(seastate_soak_tests PRIVATE SeaState::core GTest::gtest_main)
target_compile_definitions(seastate_soak_tests PRIVATE
  SEASTATE_REPORT_DIR="${CMAKE_BINARY_DIR}/reports")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/reports")
seastate_configure_target(seastate_soak_tests)
gtest_discover_tests(seastate_soak_tests PROPERTIES LABELS soak TIMEOUT 600 COST 15
                     DISCOVERY_TIMEOUT 60)
