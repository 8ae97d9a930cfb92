# seastate-gui: the Qt analysis window. Wiring only: the sea comes from core, the drawing from vis.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets)
find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 InteractionStyle
  InteractionWidgets RenderingAnnotation)

# The window's logic that needs no widgets (the camera's geometry, the keyboard table, the
# timeline's scale; the gauges' records are core's): core and QtCore only, so its tests run
# without a display.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core)
add_library(seastate_gui_logic STATIC CameraMath.cpp KeyTable.cpp TimelineScale.cpp)
target_include_directories(seastate_gui_logic PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(seastate_gui_logic PUBLIC SeaState::core Qt5::Core)
seastate_configure_target(seastate_gui_logic)

# Everything but main(), so the GUI tests link the same window.
add_library(seastate_gui STATIC
  ChartDock.cpp
  ChartSaving.cpp
  ChartsDock.cpp
  ComponentTooltip.cpp
  ControlsDock.cpp
  DirectionsDock.cpp
  DockLayout.cpp
  ExportDialog.cpp
  ExportJob.cpp
  ExportRunner.cpp
  FileActions.cpp
  FrameBenchmark.cpp
  GaugeDock.cpp
  FramePresenter.cpp
  GuiDialogs.cpp
  GuiSettings.cpp
  HeapSettings.cpp
  InfoPanel.cpp
  MainWindow.cpp
  MainWindowAnalysis.cpp
  MainWindowCamera.cpp
  MainWindowKeys.cpp
  MainWindowMenus.cpp
  MainWindowSettings.cpp
  OrientationTriad.cpp
  SeaInfo.cpp
  SessionCharts.cpp
  SavableCharts.cpp
  SimulationController.cpp
  SeaInteractorStyle.cpp
  SectionPresenter.cpp
  Timeline.cpp
  ViewActions.cpp
  WheelGuard.cpp
)
set_target_properties(seastate_gui PROPERTIES AUTOMOC ON)
target_include_directories(seastate_gui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
                                                "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(seastate_gui PUBLIC seastate_gui_logic SeaState::vis seastate_scenario seastate_run Qt5::Widgets
                                          ${VTK_LIBRARIES})
target_compile_definitions(seastate_gui PRIVATE SEASTATE_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS seastate_gui MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_gui)

add_executable(seastate-gui main.cpp)
target_link_libraries(seastate-gui PRIVATE seastate_gui)
target_compile_definitions(seastate-gui PRIVATE SEASTATE_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS seastate-gui MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate-gui)
