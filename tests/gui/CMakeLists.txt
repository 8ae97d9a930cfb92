# GUI tests (QTest): the main window driven by key presses and its export, each run under Xvfb
# (VTK renders through GLX only; the offscreen Qt platform would give black views).
find_package(Qt5 5.15 REQUIRED COMPONENTS Test Widgets)
find_program(XVFB_RUN xvfb-run)

# A QTest executable from SOURCE, and one ctest per test function (TESTS), named PREFIX.<function>,
# each under its own Xvfb server: a failure names the function, and no state leaks between them.
function(seastate_add_qtests target source prefix timeout)
  cmake_parse_arguments(ARG "" "" "TESTS;DEFINITIONS" ${ARGN})
  add_executable(${target} ${source})
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_link_libraries(${target} PRIVATE seastate_gui Qt5::Test)
  if(ARG_DEFINITIONS)
    target_compile_definitions(${target} PRIVATE ${ARG_DEFINITIONS})
  endif()
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
  seastate_configure_target(${target})
  foreach(test_name ${ARG_TESTS})
    if(XVFB_RUN)
      add_test(NAME ${prefix}.${test_name}
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:${target}> ${test_name})
    else()
      add_test(NAME ${prefix}.${test_name} COMMAND ${target} ${test_name})
    endif()
    set_tests_properties(${prefix}.${test_name} PROPERTIES LABELS gui TIMEOUT ${timeout}
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  endforeach()
endfunction()

seastate_add_qtests(seastate_gui_tests MainWindowTest.cpp gui 180
  DEFINITIONS SEASTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TESTS
    controllerStepsTheSession wheelOverTheDocksChangesNothing everyControlHasATooltip windowOpens
    timelineAndAboutFollowQtConventions directionsChartIsSquareAndLargeAt1280x800
    openedScenariosAreInTheRecentMenu
    keysChangeWindSpeedAndDirection viewpointMovesGridBySnappedSteps
    amplitudeOverlayFollowsModel malformedScenarioChangesNothing buoySpectrumBecomesTheSea
    seaSettingsReachTheModel exportDialogRefusesBadValues
    exportDialogWarnsOfAGridSmallerThanTheSea cameraMathMovesAlongTheViewOnTheSeaPlane
    colourMenusTickTheCurrentChoice pauseActionButtonAndKeyAreOneState
    overlaysActionAndKeyAreOneState chartsDockLeavesTheSeaVisible resetLayoutRestoresTheDocks
    spectrumLogScaleToggles previousWindIsTheWindBeforeTheRamp
    effectiveSpectrumHasNoGapsDuringAChange fixedColourRangeFreezesTheRange
    exportWritesValidSeries exportWritesWhatTheViewShows exportCancelLeavesValidSeries
    exportTimeWindowWritesTheWholeExportsFrames exportFixedGridStaysInPlace)

# The analysis tools: the timeline (seeks replay the session; steps, slider and charts follow the
# time) and the wave gauges.
seastate_add_qtests(seastate_analysis_tools_tests AnalysisToolsTest.cpp gui.tools 120
  TESTS
    seekBackReplaysTheSeaItShowed aWindSetAfterASeekBackRewritesTheLaterEdits
    stepsAndSliderMoveTheWindowsTime gaugesRecordTheSurfaceAtTheirPositionAtEachSampleTime
    gaugeCsvHasTheProbesColumnsAndReadsBack gaugesAndTheirRecordsAreCapped
    aClickOnTheSeaPlacesAGaugeThere directionsDockShowsAWindTurn hoveringOverAComponentNamesIt
    chartsBehindAnotherTabAreNotDrawn)

# Saving charts as PNG and CSV, and the spectrum chart's axes.
seastate_add_qtests(seastate_chart_saving_tests ChartSavingTest.cpp gui.charts 120
  TESTS
    everyChartIsInTheSaveChartMenu spectrumSavesAsThePictureAndTheNumbersItShows
    spectrumAxisChoiceChangesTheChartAndItsTable
    badNamesAndHiddenChartsAreRefusedAndWriteNothing aRightClickOnAChartOffersToSaveThatChart
    gaugeChartsSaveTheirCurves)

# The 3D view: camera framing, presets and limits, the view readout and the wind arrow.
seastate_add_qtests(seastate_view_tests ViewTest.cpp gui.view 180
  TESTS
    cameraMathFramesAndLimits presetsLookWhereTheyAreNamed resetFramesSeveralPeakWavelengths
    bigSeaChangeReframesButNotDuringADrag dragsAndWheelStayInsideTheLimits
    leftDragsTurnTheCameraWithoutRoll everyPresetShowsSeaBelowTheHorizon
    statusBarReadsViewpointDistanceAndWind windArrowFollowsTheWind)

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

# The turntable camera's and the horizon's geometry (no display needed).
add_executable(seastate_camera_math_tests CameraMathTest.cpp)
target_link_libraries(seastate_camera_math_tests PRIVATE seastate_gui GTest::gtest_main)
seastate_configure_target(seastate_camera_math_tests)
gtest_discover_tests(seastate_camera_math_tests PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)

# The allocator settings of seastate-gui (no display needed).
add_executable(seastate_heap_settings_tests HeapSettingsTest.cpp)
target_link_libraries(seastate_heap_settings_tests PRIVATE seastate_gui GTest::gtest_main)
seastate_configure_target(seastate_heap_settings_tests)
gtest_discover_tests(seastate_heap_settings_tests PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)
