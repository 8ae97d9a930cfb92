# vis tests: the surface poly data and the export files, read back with VTK's own readers.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOXMLParser)

add_executable(seastate_vis_tests
  BufferedBase64Test.cpp
  ChartMathTest.cpp
  ChartTableTest.cpp
  ScaleBarTest.cpp
  ComponentStatesTest.cpp
  SpectrumAxisTest.cpp
  CompressorsTest.cpp
  ExportEstimateTest.cpp
  ExportWriterTest.cpp
  FrameFilesTest.cpp
  GaugeMarkersTest.cpp
  ParallelExportTest.cpp
  OutputFolderTest.cpp
  PvdSeriesTest.cpp
  SurfaceArraysTest.cpp
  SurfacePolyDataTest.cpp
  VolumeSeriesTest.cpp
  TextFolderTest.cpp
)
# White-box tests of vis internals include their private headers.
target_include_directories(seastate_vis_tests PRIVATE "${PROJECT_SOURCE_DIR}/vis/src")
target_link_libraries(seastate_vis_tests PRIVATE SeaState::vis ${VTK_LIBRARIES} GTest::gtest_main)
vtk_module_autoinit(TARGETS seastate_vis_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_vis_tests)
seastate_unity_build(seastate_vis_tests)
gtest_discover_tests(seastate_vis_tests PROPERTIES LABELS vis DISCOVERY_TIMEOUT 60)

