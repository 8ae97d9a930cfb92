# GUI tests (QTest): the main window driven by key presses and its export, each run under Xvfb
# (VTK renders through GLX only; the offscreen Qt platform would give black views).
find_package(Qt5 5.15 REQUIRED COMPONENTS Test Widgets)
find_program(XVFB_RUN xvfb-run)
add_executable(seastate_gui_tests MainWindowTest.cpp)
set_target_properties(seastate_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(seastate_gui_tests PRIVATE seastate_gui Qt5::Test)
target_compile_definitions(seastate_gui_tests PRIVATE SEASTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vtk_module_autoinit(TARGETS seastate_gui_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_gui_tests)
foreach(test_name controllerStepsTheSession wheelOverTheDocksChangesNothing windowOpens keysChangeWindSpeedAndDirection viewpointMovesGridBySnappedSteps
        amplitudeOverlayFollowsModel malformedScenarioChangesNothing buoySpectrumBecomesTheSea
        seaSettingsReachTheModel exportDialogRefusesBadValues exportDialogWarnsOfAGridSmallerThanTheSea
        cameraMathMovesAlongTheViewOnTheSeaPlane
        colourMenusTickTheCurrentChoice
        pauseActionButtonAndKeyAreOneState overlaysActionAndKeyAreOneState
        chartsDockLeavesTheSeaVisible resetLayoutRestoresTheDocks spectrumLogScaleToggles
        previousWindIsTheWindBeforeTheRamp effectiveSpectrumHasNoGapsDuringAChange
        fixedColourRangeFreezesTheRange
        exportWritesValidSeries exportWritesWhatTheViewShows exportCancelLeavesValidSeries
        exportTimeWindowWritesTheWholeExportsFrames exportFixedGridStaysInPlace)
  if(XVFB_RUN)
    add_test(NAME gui.${test_name}
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
                     $<TARGET_FILE:seastate_gui_tests> ${test_name})
  else()
    add_test(NAME gui.${test_name} COMMAND seastate_gui_tests ${test_name})
  endif()
  set_tests_properties(gui.${test_name} PROPERTIES LABELS gui TIMEOUT 180
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()

# The analysis tools: the timeline (seeks replay the session; steps, slider and charts follow the
# time) and the wave gauges.
add_executable(seastate_analysis_tools_tests AnalysisToolsTest.cpp)
set_target_properties(seastate_analysis_tools_tests PROPERTIES AUTOMOC ON)
target_link_libraries(seastate_analysis_tools_tests PRIVATE seastate_gui Qt5::Test)
vtk_module_autoinit(TARGETS seastate_analysis_tools_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_analysis_tools_tests)
foreach(test_name seekBackReplaysTheSeaItShowed aWindSetAfterASeekBackRewritesTheLaterEdits
        stepsAndSliderMoveTheWindowsTime gaugesRecordTheSurfaceAtTheirPositionAtEachSampleTime
        gaugeCsvHasTheProbesColumnsAndReadsBack gaugesAndTheirRecordsAreCapped
        aClickOnTheSeaPlacesAGaugeThere directionsDockShowsAWindTurn hoveringOverAComponentNamesIt)
  if(XVFB_RUN)
    add_test(NAME gui.tools.${test_name}
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
                     $<TARGET_FILE:seastate_analysis_tools_tests> ${test_name})
  else()
    add_test(NAME gui.tools.${test_name} COMMAND seastate_analysis_tools_tests ${test_name})
  endif()
  set_tests_properties(gui.tools.${test_name} PROPERTIES LABELS gui TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()

# Saving charts as PNG and CSV, and the spectrum chart's axes.
add_executable(seastate_chart_saving_tests ChartSavingTest.cpp)
set_target_properties(seastate_chart_saving_tests PROPERTIES AUTOMOC ON)
target_link_libraries(seastate_chart_saving_tests PRIVATE seastate_gui Qt5::Test)
vtk_module_autoinit(TARGETS seastate_chart_saving_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_chart_saving_tests)
foreach(test_name everyChartIsInTheSaveChartMenu spectrumSavesAsThePictureAndTheNumbersItShows
        spectrumAxisChoiceChangesTheChartAndItsTable badNamesAndHiddenChartsAreRefusedAndWriteNothing
        aRightClickOnAChartOffersToSaveThatChart gaugeChartsSaveTheirCurves)
  if(XVFB_RUN)
    add_test(NAME gui.charts.${test_name}
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
                     $<TARGET_FILE:seastate_chart_saving_tests> ${test_name})
  else()
    add_test(NAME gui.charts.${test_name} COMMAND seastate_chart_saving_tests ${test_name})
  endif()
  set_tests_properties(gui.charts.${test_name} PROPERTIES LABELS gui TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()

# The 3D view: camera framing, presets and limits, the view readout and the wind arrow.
add_executable(seastate_view_tests ViewTest.cpp)
set_target_properties(seastate_view_tests PROPERTIES AUTOMOC ON)
target_link_libraries(seastate_view_tests PRIVATE seastate_gui Qt5::Test)
vtk_module_autoinit(TARGETS seastate_view_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_view_tests)
foreach(test_name cameraMathFramesAndLimits presetsLookWhereTheyAreNamed
        resetFramesSeveralPeakWavelengths bigSeaChangeReframesButNotDuringADrag
        dragsAndWheelStayInsideTheLimits statusBarReadsViewpointDistanceAndWind
        windArrowFollowsTheWind)
  if(XVFB_RUN)
    add_test(NAME gui.view.${test_name}
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
                     $<TARGET_FILE:seastate_view_tests> ${test_name})
  else()
    add_test(NAME gui.view.${test_name} COMMAND seastate_view_tests ${test_name})
  endif()
  set_tests_properties(gui.view.${test_name} PROPERTIES LABELS gui TIMEOUT 180
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()

# The command line's first look: help and version without a display, a clear message without one,
# a first window that fits a 1024x700 screen.
if(XVFB_RUN)
  add_test(NAME gui.firstWindow
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/first_window.sh $<TARGET_FILE:seastate-gui>)
  set_tests_properties(gui.firstWindow PROPERTIES LABELS gui TIMEOUT 120)
endif()

# GUI soak (label soak): random keys and wind changes for SEASTATE_GUI_SOAK_SECONDS (default 60 s).
add_executable(seastate_gui_soak GuiSoakTest.cpp)
set_target_properties(seastate_gui_soak PROPERTIES AUTOMOC ON)
target_link_libraries(seastate_gui_soak PRIVATE seastate_gui Qt5::Test)
target_compile_definitions(seastate_gui_soak PRIVATE
  SEASTATE_REPORT_DIR="${CMAKE_BINARY_DIR}/reports")
vtk_module_autoinit(TARGETS seastate_gui_soak MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_gui_soak)
if(XVFB_RUN)
  add_test(NAME gui.soak COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
                                 $<TARGET_FILE:seastate_gui_soak>)
else()
  add_test(NAME gui.soak COMMAND seastate_gui_soak)
endif()
set_tests_properties(gui.soak PROPERTIES LABELS "gui;soak" TIMEOUT 600
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# The allocator settings of seastate-gui (no display needed).
add_executable(seastate_heap_settings_tests HeapSettingsTest.cpp)
target_link_libraries(seastate_heap_settings_tests PRIVATE seastate_gui GTest::gtest_main)
seastate_configure_target(seastate_heap_settings_tests)
gtest_discover_tests(seastate_heap_settings_tests PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)
