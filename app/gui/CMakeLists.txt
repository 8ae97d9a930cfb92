# The Qt analysis window's widgets, docks and actions: everything of seastate-gui but main(), so
# that the GUI tests link the same window. The sea comes from core, the drawing from vis.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets)
find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 InteractionStyle
  InteractionWidgets RenderingAnnotation)

# The window's logic that needs no widgets (the camera's geometry, the keyboard table, the
# timeline's scale; the gauges' records are core's): core and QtCore only, so its tests run
# without a display.
seastate_add_library(seastate_gui_logic
  SOURCES
    src/docks/TimelineScale.cpp
    src/view/CameraMath.cpp
    src/view/KeyTable.cpp
  HEADERS
    include/seastate/app/gui/docks/TimelineScale.h
    include/seastate/app/gui/view/CameraMath.h
    include/seastate/app/gui/view/KeyTable.h
  PUBLIC SeaState::core Qt5::Core
)

# Everything of seastate-gui but main(), so that the GUI tests link the same window.
seastate_add_library(seastate_gui
  SOURCES
    src/docks/ChartDock.cpp
    src/docks/ChartsDock.cpp
    src/docks/ComponentTooltip.cpp
    src/docks/ControlsDock.cpp
    src/docks/DirectionsDock.cpp
    src/docks/DockLayout.cpp
    src/docks/GaugeDock.cpp
    src/docks/InfoPanel.cpp
    src/docks/SeaInfo.cpp
    src/docks/SessionCharts.cpp
    src/docks/Timeline.cpp
    src/docks/WheelGuard.cpp
    src/files/ChartSaving.cpp
    src/files/ExportDialog.cpp
    src/files/ExportJob.cpp
    src/files/ExportRunner.cpp
    src/files/FileActions.cpp
    src/files/SavableCharts.cpp
    src/view/FramePresenter.cpp
    src/view/OrientationTriad.cpp
    src/view/SeaInteractorStyle.cpp
    src/view/SectionPresenter.cpp
    src/view/ViewActions.cpp
    src/window/FrameBenchmark.cpp
    src/window/GuiDialogs.cpp
    src/window/GuiSettings.cpp
    src/window/HeapSettings.cpp
    src/window/MainWindow.cpp
    src/window/MainWindowAnalysis.cpp
    src/window/MainWindowCamera.cpp
    src/window/MainWindowKeys.cpp
    src/window/MainWindowMenus.cpp
    src/window/MainWindowSettings.cpp
    src/window/SimulationController.cpp
  HEADERS
    include/seastate/app/gui/docks/Beaufort.h
    include/seastate/app/gui/docks/ChartDock.h
    include/seastate/app/gui/docks/ChartsDock.h
    include/seastate/app/gui/docks/ComponentTooltip.h
    include/seastate/app/gui/docks/ControlsDock.h
    include/seastate/app/gui/docks/DirectionsDock.h
    include/seastate/app/gui/docks/DockLayout.h
    include/seastate/app/gui/docks/GaugeDock.h
    include/seastate/app/gui/docks/InfoPanel.h
    include/seastate/app/gui/docks/NameCombo.h
    include/seastate/app/gui/docks/SeaInfo.h
    include/seastate/app/gui/docks/SessionCharts.h
    include/seastate/app/gui/docks/Timeline.h
    include/seastate/app/gui/docks/WheelGuard.h
    include/seastate/app/gui/files/ChartSaving.h
    include/seastate/app/gui/files/ExportDialog.h
    include/seastate/app/gui/files/ExportJob.h
    include/seastate/app/gui/files/ExportRunner.h
    include/seastate/app/gui/files/FileActions.h
    include/seastate/app/gui/files/SavableCharts.h
    include/seastate/app/gui/view/FramePresenter.h
    include/seastate/app/gui/view/OrientationTriad.h
    include/seastate/app/gui/view/SeaInteractorStyle.h
    include/seastate/app/gui/view/SectionPresenter.h
    include/seastate/app/gui/view/ViewActions.h
    include/seastate/app/gui/window/FrameBenchmark.h
    include/seastate/app/gui/window/GuiDialogs.h
    include/seastate/app/gui/window/GuiSettings.h
    include/seastate/app/gui/window/HeapSettings.h
    include/seastate/app/gui/window/MainWindow.h
    include/seastate/app/gui/window/MainWindowParts.h
    include/seastate/app/gui/window/SimulationController.h
  PUBLIC seastate_gui_logic SeaState::vis seastate_scenario seastate_run Qt5::Widgets ${VTK_LIBRARIES}
)
set_target_properties(seastate_gui PROPERTIES AUTOMOC ON)
vtk_module_autoinit(TARGETS seastate_gui MODULES ${VTK_LIBRARIES})
# For the program's own object-factory initialisation (app/seastate-gui).
set(SEASTATE_GUI_VTK_MODULES ${VTK_LIBRARIES} PARENT_SCOPE)
