# GUI tests (QTest): the main window driven by key presses and its export, on the suite's shared
# Xvfb (VTK renders through GLX only; the offscreen Qt platform would give black views).
find_package(Qt5 5.15 REQUIRED COMPONENTS Test Widgets)
find_program(XVFB_RUN xvfb-run)

# A QTest executable from SOURCE, and one ctest per test function, named PREFIX.<function> and
# found by seastate_discover_qtests: a failure names the function, and no state leaks between them.
function(seastate_add_qtests target source prefix timeout)
  cmake_parse_arguments(ARG "" "" "DEFINITIONS" ${ARGN})
  add_executable(${target} ${source})
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_link_libraries(${target} PRIVATE seastate_gui Qt5::Test)
  if(ARG_DEFINITIONS)
    target_compile_definitions(${target} PRIVATE ${ARG_DEFINITIONS})
  endif()
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
  seastate_configure_target(${target})
  seastate_discover_qtests(${target} ${prefix} ${timeout})
endfunction()

seastate_add_qtests(seastate_gui_tests MainWindowTest.cpp gui 180
  DEFINITIONS SEASTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The analysis tools: the timeline (seeks replay the session; steps, slider and charts follow the
# time) and the wave gauges.
seastate_add_qtests(seastate_analysis_tools_tests AnalysisToolsTest.cpp gui.tools 120)

# A saved session (File > Save session) replays what was watched: `seastate run` on it writes
# the view's frames bit for bit.
seastate_add_qtests(seastate_saved_session_tests SavedSessionTest.cpp gui.session 180
  DEFINITIONS SEASTATE_EXECUTABLE="$<TARGET_FILE:seastate>")
add_dependencies(seastate_saved_session_tests seastate)

# Saving charts as PNG and CSV, and the spectrum chart's axes.
seastate_add_qtests(seastate_chart_saving_tests ChartSavingTest.cpp gui.charts 120)

# The 3D view: camera framing, presets and limits, the view readout and the wind arrow.
seastate_add_qtests(seastate_view_tests ViewTest.cpp gui.view 180)

# One convention for directions on screen: the dial, the 3D view's top preset, the Directions chart.
seastate_add_qtests(seastate_direction_convention_tests DirectionConventionTest.cpp gui.directions
                    120)

# The 3D view's vertical section: off by default, toggled from the View menu.
seastate_add_qtests(seastate_section_gui_tests SectionTest.cpp gui.section 120)
# How the docks share the window at 1024x700, 1280x800 and 1920x1080 (DockLayout).
seastate_add_qtests(seastate_dock_layout_tests DockLayoutTest.cpp gui.layout 120
  DEFINITIONS SEASTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The command line's first look: help and version without a display, a clear message without one,
# a first window that fits a 1024x700 screen.
if(XVFB_RUN)
  add_test(NAME gui.firstWindow
       COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/first_window.sh $<TARGET_FILE:seastate-gui>)
  set_tests_properties(gui.firstWindow PROPERTIES LABELS gui TIMEOUT 120 COST 30)
endif()

# GUI soak (label soak): random keys and wind changes for SEASTATE_GUI_SOAK_SECONDS (default 60 s).
add_executable(seastate_gui_soak GuiSoakTest.cpp)
set_target_properties(seastate_gui_soak PROPERTIES AUTOMOC ON)
target_link_libraries(seastate_gui_soak PRIVATE seastate_gui Qt5::Test)
target_compile_definitions(seastate_gui_soak PRIVATE
  SEASTATE_REPORT_DIR="${CMAKE_BINARY_DIR}/reports")
vtk_module_autoinit(TARGETS seastate_gui_soak MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_gui_soak)
add_test(NAME gui.soak COMMAND ${SEASTATE_WITH_DISPLAY} $<TARGET_FILE:seastate_gui_soak>)
set_tests_properties(gui.soak PROPERTIES LABELS "gui;soak" TIMEOUT 600 COST 60)
seastate_needs_display(gui.soak)

# The turntable camera's and the horizon's geometry (no display needed).
add_executable(seastate_camera_math_tests CameraMathTest.cpp)
target_link_libraries(seastate_camera_math_tests PRIVATE seastate_gui_logic GTest::gtest_main)
seastate_configure_target(seastate_camera_math_tests)
gtest_discover_tests(seastate_camera_math_tests PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)

# The window's logic in seastate_gui that needs no display: the simulation controller's seeks and
# gauges, the docks' sizing rule and the save-chart sizes.
add_executable(seastate_gui_nodisplay_tests SimulationControllerTest.cpp DockSizesTest.cpp
                                            ChartSizeTest.cpp)
target_link_libraries(seastate_gui_nodisplay_tests PRIVATE seastate_gui GTest::gtest_main)
vtk_module_autoinit(TARGETS seastate_gui_nodisplay_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_gui_nodisplay_tests)
gtest_discover_tests(seastate_gui_nodisplay_tests PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)

# The allocator settings of seastate-gui (no display needed).
add_executable(seastate_heap_settings_tests HeapSettingsTest.cpp)
target_link_libraries(seastate_heap_settings_tests PRIVATE seastate_gui GTest::gtest_main)
seastate_configure_target(seastate_heap_settings_tests)
gtest_discover_tests(seastate_heap_settings_tests PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)

# The keyboard table, the gauges' records, the timeline's scale and the Beaufort force (no display,
# no widgets: seastate_gui_logic).
add_executable(seastate_gui_logic_tests GuiLogicTest.cpp TimelineScaleTest.cpp BeaufortTest.cpp)
target_link_libraries(seastate_gui_logic_tests PRIVATE seastate_gui_logic GTest::gtest_main)
seastate_configure_target(seastate_gui_logic_tests)
gtest_discover_tests(seastate_gui_logic_tests PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)
