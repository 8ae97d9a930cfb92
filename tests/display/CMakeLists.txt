# The X server shared by every test that draws (fixture "display"): started before the first of
# them, stopped after the last. ctest adds these two to any selection that needs them.
if(NOT SEASTATE_XVFB)
  return()
endif()
add_test(NAME display.start
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/start_display.sh" "${SEASTATE_DISPLAY_DIR}")
set_tests_properties(display.start PROPERTIES FIXTURES_SETUP display TIMEOUT 30)
add_test(NAME display.stop
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/stop_display.sh" "${SEASTATE_DISPLAY_DIR}")
set_tests_properties(display.stop PROPERTIES FIXTURES_CLEANUP display TIMEOUT 30)
