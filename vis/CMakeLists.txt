# seastate_vis: VTK data sets of SeaState's sea (surface poly data, component points) and the
# ParaView export (.vtp/.pvd series, CSV tables), and the GUI's 3D scene, colormaps, charts and
# offscreen rendering. Depends on core and VTK; no Qt.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  CommonMisc
  CommonExecutionModel
  IOCore
  IOXML
  IOXMLParser
  # The GUI's vertical section: velocity glyphs (vtkGlyph3D, vtkArrowSource).
  FiltersCore
  FiltersSources
  # The 3D scene, colormaps, charts and offscreen rendering of the GUI:
  ChartsCore
  CommonColor
  IOImage
  InteractionStyle
  RenderingAnnotation
  RenderingContext2D
  RenderingContextOpenGL2
  RenderingCore
  RenderingFreeType
  RenderingOpenGL2
  RenderingUI
  ViewsContext2D
  # Charts saved as SVG, PDF or EPS (vis/ChartFiles.h):
  IOExportGL2PS
  RenderingGL2PSOpenGL2
)

add_library(seastate_vis
  src/export/OutputFolder.cpp
  src/export/TextFolder.cpp
  src/export/VtkThreads.cpp
  src/scene/CachedLayerPass.cpp
  src/charts/ChartFiles.cpp
  src/charts/ChartMath.cpp
  src/charts/ChartOverlays.cpp
  src/charts/ChartOverlayTables.cpp
  src/charts/ChartPages.cpp
  src/charts/ChartStyle.cpp
  src/charts/ChartPicking.cpp
  src/charts/ChartTable.cpp
  src/charts/ComponentStates.cpp
  src/charts/DirectionChart.cpp
  src/charts/SpectrumAxis.cpp
  src/scene/Colormaps.cpp
  src/charts/GaugeCharts.cpp
  src/scene/GaugeMarkers.cpp
  src/charts/RecordPlots.cpp
  src/scene/RenderUtils.cpp
  src/scene/ScalarBar.cpp
  src/scene/SeaScene.cpp
  src/scene/SectionView.cpp
  src/scene/SceneMarkers.cpp
  src/scene/FarField.cpp
  src/datasets/ComponentPoints.cpp
  src/export/CsvAppender.cpp
  src/export/ExportEstimate.cpp
  src/export/ExportWriter.cpp
  src/export/FrameFiles.cpp
  src/export/ParallelExport.cpp
  src/export/FileStreamBuf.cpp
  src/export/PolyDataFile.cpp
  src/export/PvdSeries.cpp
  src/datasets/SurfaceArrays.cpp
  src/datasets/SurfacePieces.cpp
  src/datasets/SurfacePolyData.cpp
  src/datasets/VtkMessages.cpp
  src/export/VolumeSeries.cpp
  src/export/vtkBufferedBase64OutputStream.cpp
  src/export/vtkCheckedCompressors.cpp
)
add_library(SeaState::vis ALIAS seastate_vis)
target_include_directories(seastate_vis
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
# libdeflate writes the zlib-format blocks of exported files (vis/src/export/vtkCheckedCompressors.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
target_link_libraries(seastate_vis PUBLIC SeaState::core ${VTK_LIBRARIES}
                                   PRIVATE PkgConfig::LIBDEFLATE)
target_compile_definitions(seastate_vis PRIVATE SEASTATE_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS seastate_vis MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_vis)
