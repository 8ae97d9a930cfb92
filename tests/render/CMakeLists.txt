# Render regression tests: offscreen renders of a fixed sea compared with data/baselines/. Debian's
# VTK renders through GLX only, so they run on the suite's shared Xvfb.
add_executable(seastate_render_tests RenderRegressionTest.cpp)
target_link_libraries(seastate_render_tests PRIVATE SeaState::vis GTest::gtest_main)
target_compile_definitions(seastate_render_tests PRIVATE
  SEASTATE_BASELINES="${PROJECT_SOURCE_DIR}/data/baselines"
  SEASTATE_RENDER_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/render-output")
vtk_module_autoinit(TARGETS seastate_render_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_render_tests)
# Three tests of about a third of the renders each, which ctest runs side by side: the charts,
# the field and colormap pairs, and the rest.
set(render_parts charts fields scene)
set(render_filter_charts "Charts.*:ScalarBar.*")
set(render_filter_fields "AllPairs/*")
set(render_filter_scene "-Charts.*:ScalarBar.*:AllPairs/*")
foreach(part ${render_parts})
  add_test(NAME render.regression.${part}
           COMMAND ${SEASTATE_WITH_DISPLAY} $<TARGET_FILE:seastate_render_tests>
                   "--gtest_filter=${render_filter_${part}}")
  set_tests_properties(render.regression.${part} PROPERTIES LABELS render TIMEOUT 300 COST 15)
  seastate_needs_display(render.regression.${part})
endforeach()

# The directional chart and the charts' hover hit test, drawn offscreen.
add_executable(seastate_direction_chart_tests DirectionChartTest.cpp)
target_link_libraries(seastate_direction_chart_tests PRIVATE SeaState::vis GTest::gtest_main)
vtk_module_autoinit(TARGETS seastate_direction_chart_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_direction_chart_tests)
# One test per suite, each in its own process. (Under xvfb-run, in one process, the picking
# suite's first window sometimes failed to reach the X server after the chart suite's windows:
# an X server without -noreset resets when its last client leaves. The shared display has
# -noreset.)
foreach(suite DirectionChart ChartPicking)
  add_test(NAME render.${suite}
           COMMAND ${SEASTATE_WITH_DISPLAY} $<TARGET_FILE:seastate_direction_chart_tests>
                   --gtest_filter=${suite}.*)
  set_tests_properties(render.${suite} PROPERTIES LABELS render TIMEOUT 120)
  seastate_needs_display(render.${suite})
endforeach()

# The GUI's vertical section, drawn offscreen.
add_executable(seastate_section_tests SectionViewTest.cpp)
target_link_libraries(seastate_section_tests PRIVATE SeaState::vis GTest::gtest_main)
target_compile_definitions(seastate_section_tests PRIVATE
  SEASTATE_RENDER_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/render-output")
vtk_module_autoinit(TARGETS seastate_section_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_section_tests)
add_test(NAME render.SectionView
         COMMAND ${SEASTATE_WITH_DISPLAY} $<TARGET_FILE:seastate_section_tests>)
set_tests_properties(render.SectionView PROPERTIES LABELS render TIMEOUT 120)
seastate_needs_display(render.SectionView)
# Charts saved at a chosen size and as SVG, PDF and EPS, read back.
add_executable(seastate_chart_files_tests ChartFilesTest.cpp)
target_link_libraries(seastate_chart_files_tests PRIVATE SeaState::vis GTest::gtest_main)
vtk_module_autoinit(TARGETS seastate_chart_files_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_chart_files_tests)
add_test(NAME render.ChartFiles COMMAND ${SEASTATE_WITH_DISPLAY}
                                        $<TARGET_FILE:seastate_chart_files_tests>)
set_tests_properties(render.ChartFiles PROPERTIES LABELS render TIMEOUT 120)
seastate_needs_display(render.ChartFiles)

# The charts of stats --plot: the band against chi-square quantiles, the target, drawn offscreen.
add_executable(seastate_record_plots_tests RecordPlotsTest.cpp)
target_link_libraries(seastate_record_plots_tests PRIVATE SeaState::vis GTest::gtest_main)
vtk_module_autoinit(TARGETS seastate_record_plots_tests MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_record_plots_tests)
add_test(NAME render.RecordPlots COMMAND ${SEASTATE_WITH_DISPLAY}
                                         $<TARGET_FILE:seastate_record_plots_tests>)
set_tests_properties(render.RecordPlots PROPERTIES LABELS render TIMEOUT 120)
seastate_needs_display(render.RecordPlots)
