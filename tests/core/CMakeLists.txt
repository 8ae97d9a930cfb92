# Core tests: formulas against reference values under tolerances derived from the maths.
add_executable(seastate_core_tests
  ComponentSetTest.cpp
  DiagnosticsTest.cpp
  DispersionTest.cpp
  EffectiveSpectrumTest.cpp
  FiniteDepthTest.cpp
  FrequencySamplingTest.cpp
  GridCoverageTest.cpp
  GridSpacingTest.cpp
  JonswapLimitsTest.cpp
  KinematicsTest.cpp
  KinematicsVolumeTest.cpp
  LimitsTest.cpp
  MeasuredSpectrumTest.cpp
  NonUniformFftTest.cpp
  NufftGridTest.cpp
  NamesTest.cpp
  OpenFoamWavesTest.cpp
  ProductKernelTest.cpp
  PeriodicSamplingTest.cpp
  QuadratureTest.cpp
  QuotedTest.cpp
  RecordStatisticsTest.cpp
  ReferenceEvaluatorTest.cpp
  ResourceEstimateTest.cpp
  ScenarioTest.cpp
  SeaSessionTest.cpp
  SessionEditsTest.cpp
  SessionRecordTest.cpp
  SeaStateTableTest.cpp
  SincosTest.cpp
  SpectrumTest.cpp
  SpreadingTest.cpp
  SurfaceEvaluatorTest.cpp
  TextFormsTest.cpp
  TmaTest.cpp
  ViewGridTest.cpp
  WindModelRecordsTest.cpp
  WindModelTest.cpp
  WindScheduleTest.cpp
  WaveGaugeTest.cpp
  GaugeRecordsTest.cpp
  WorkerPoolTest.cpp
)
target_link_libraries(seastate_core_tests PRIVATE SeaState::core GTest::gtest_main)
# SincosTest and WorkerPoolTest check internal headers of the evaluator.
target_include_directories(seastate_core_tests PRIVATE "${PROJECT_SOURCE_DIR}/core/src")
# MeasuredSpectrumTest reads the NDBC samples in data/ndbc.
target_compile_definitions(seastate_core_tests PRIVATE SEASTATE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
seastate_configure_target(seastate_core_tests)
seastate_unity_build(seastate_core_tests)
gtest_discover_tests(seastate_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

# The grid evaluator's frames allocate nothing after the first (the NUFFT case disabled until it
# holds): its own executable, since it replaces malloc for the whole process (never in a unity
# batch). Not under the sanitizers, whose runtimes own malloc.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_executable(seastate_frame_allocation_tests FrameAllocationTest.cpp)
  target_link_libraries(seastate_frame_allocation_tests PRIVATE SeaState::core GTest::gtest_main)
  target_include_directories(seastate_frame_allocation_tests PRIVATE "${PROJECT_SOURCE_DIR}/core/src")
  seastate_configure_target(seastate_frame_allocation_tests)
  gtest_discover_tests(seastate_frame_allocation_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
endif()
