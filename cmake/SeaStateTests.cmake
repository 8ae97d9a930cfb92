# How SeaState's tests reach an X server, and how QTest functions become ctest tests.
#
# GUI and render tests share one Xvfb per ctest run (the fixture "display", tests/display/): a
# server per test cost about 1.7 s of xvfb-run before the test's first line. Without Xvfb the
# tests run on whatever DISPLAY the caller has.
find_program(SEASTATE_XVFB Xvfb)
set(SEASTATE_DISPLAY_DIR "${CMAKE_BINARY_DIR}/display")
if(SEASTATE_XVFB)
  set(SEASTATE_WITH_DISPLAY "${PROJECT_SOURCE_DIR}/tests/display/with_display.sh"
      "${SEASTATE_DISPLAY_DIR}")
else()
  set(SEASTATE_WITH_DISPLAY "")
endif()

# Marks TEST as one that draws: it runs on the shared display, with Qt's xcb platform (the
# offscreen platform gives black grabs).
function(seastate_needs_display test)
  if(SEASTATE_XVFB)
    set_property(TEST ${test} APPEND PROPERTY FIXTURES_REQUIRED display)
  endif()
  set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT QT_QPA_PLATFORM=xcb)
endfunction()

# seastate_discover_qtests(TARGET PREFIX TIMEOUT [LABELS ...]): one ctest PREFIX.<function> per
# test function of the QTest executable TARGET, found after each build by running it with
# -functions (as gtest_discover_tests does for GoogleTest), so that a new function is never left
# unrun. Each runs alone in its own process on the shared display.
function(seastate_discover_qtests target prefix timeout)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS gui)
  endif()
  set(ctest_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_tests.cmake")
  string(REPLACE ";" "," labels "${ARG_LABELS}")
  string(REPLACE ";" "," runner "${SEASTATE_WITH_DISPLAY}")
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND "${CMAKE_COMMAND}" -D "EXECUTABLE=$<TARGET_FILE:${target}>" -D "PREFIX=${prefix}"
            -D "TIMEOUT=${timeout}" -D "LABELS=${labels}" -D "RUNNER=${runner}"
            -D "CTEST_FILE=${ctest_file}"
            -P "${PROJECT_SOURCE_DIR}/cmake/DiscoverQtTests.cmake"
    BYPRODUCTS "${ctest_file}"
    VERBATIM)
  # ctest reads the list through a guard, as gtest_discover_tests does: a target not built yet
  # shows as one failing test instead of stopping ctest.
  set(include_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake")
  file(WRITE "${include_file}"
       "if(EXISTS \"${ctest_file}\")\n  include(\"${ctest_file}\")\nelse()\n"
       "  add_test(${prefix}.NOT_BUILT ${target}_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include_file}")
endfunction()
