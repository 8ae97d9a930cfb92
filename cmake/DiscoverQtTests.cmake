# Script mode (seastate_discover_qtests): lists the test functions of a QTest executable and
# writes the ctest file that declares one test per function. Listing needs no display: it runs
# on Qt's offscreen platform.
# In: EXECUTABLE, PREFIX, TIMEOUT, LABELS and RUNNER (comma-separated), CTEST_FILE.
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env QT_QPA_PLATFORM=offscreen "${EXECUTABLE}" -functions
  OUTPUT_VARIABLE listing
  ERROR_VARIABLE errors
  RESULT_VARIABLE status
  TIMEOUT 60)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${EXECUTABLE} -functions failed (${status}): ${errors}")
endif()
string(REPLACE "," ";" labels "${LABELS}")
string(REPLACE "," ";" runner "${RUNNER}")
set(fixture "")
if(runner)
  set(fixture "FIXTURES_REQUIRED display")
endif()
set(content "# Written by DiscoverQtTests.cmake from ${EXECUTABLE} -functions.\n")
set(count 0)
string(REPLACE "\n" ";" lines "${listing}")
foreach(line IN LISTS lines)
  if(line MATCHES "^([A-Za-z_][A-Za-z0-9_]*)\\(\\)$")
    set(function "${CMAKE_MATCH_1}")
    set(name "${PREFIX}.${function}")
    set(command "")
    foreach(word IN LISTS runner ITEMS "${EXECUTABLE}" "${function}")
      string(APPEND command " [==[${word}]==]")
    endforeach()
    string(APPEND content "add_test([==[${name}]==]${command})\n")
    string(APPEND content "set_tests_properties([==[${name}]==] PROPERTIES LABELS [==[${labels}]==]"
                          " TIMEOUT ${TIMEOUT} ENVIRONMENT QT_QPA_PLATFORM=xcb ${fixture})\n")
    math(EXPR count "${count} + 1")
  endif()
endforeach()
if(count EQUAL 0)
  message(FATAL_ERROR "${EXECUTABLE} -functions listed no test function: ${listing}")
endif()
file(WRITE "${CTEST_FILE}" "${content}")
