# Core tests: formulas against reference values under tolerances derived from the maths.
add_executable(seastate_core_tests
  ComponentSetTest.cpp
  DiagnosticsTest.cpp
  DispersionTest.cpp
  QuadratureTest.cpp
  ReferenceEvaluatorTest.cpp
  SeaStateTableTest.cpp
  SpectrumTest.cpp
  SpreadingTest.cpp
  ViewGridTest.cpp
)
target_link_libraries(seastate_core_tests PRIVATE SeaState::core GTest::gtest_main)
seastate_configure_target(seastate_core_tests)
gtest_discover_tests(seastate_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
