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
  src/OutputFolder.cpp
  src/TextFolder.cpp
  src/CachedLayerPass.cpp
  src/ChartFiles.cpp
  src/ChartMath.cpp
  src/ChartOverlays.cpp
  src/ChartOverlayTables.cpp
  src/ChartPages.cpp
  src/ChartStyle.cpp
  src/ChartPicking.cpp
  src/ChartTable.cpp
  src/ComponentStates.cpp
  src/DirectionChart.cpp
  src/SpectrumAxis.cpp
  src/Colormaps.cpp
  src/GaugeCharts.cpp
  src/GaugeMarkers.cpp
  src/RecordPlots.cpp
  src/RenderUtils.cpp
  src/ScalarBar.cpp
  src/SeaScene.cpp
  src/SectionView.cpp
  src/SceneMarkers.cpp
  src/FarField.cpp
  src/ComponentPoints.cpp
  src/CsvAppender.cpp
  src/ExportWriter.cpp
  src/FrameFiles.cpp
  src/ParallelExport.cpp
  src/FileStreamBuf.cpp
  src/PolyDataFile.cpp
  src/PvdSeries.cpp
  src/SurfaceArrays.cpp
  src/SurfacePieces.cpp
  src/SurfacePolyData.cpp
  src/VtkMessages.cpp
  src/VolumeSeries.cpp
  src/vtkBufferedBase64OutputStream.cpp
  src/vtkCheckedCompressors.cpp
)
add_library(SeaState::vis ALIAS seastate_vis)
target_include_directories(seastate_vis PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
# libdeflate writes the zlib-format blocks of exported files (vis/src/vtkCheckedCompressors.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
target_link_libraries(seastate_vis PUBLIC SeaState::core ${VTK_LIBRARIES}
                                   PRIVATE PkgConfig::LIBDEFLATE)
target_compile_definitions(seastate_vis PRIVATE SEASTATE_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS seastate_vis MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_vis)
