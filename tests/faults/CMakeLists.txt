# Faults during `seastate run` (run.sh, check_series.py); labels cli and faults (the sanitizer
# preset leaves faults out to keep CI short). Needs root for its mounts and /usr/bin/python3 with
# python3-vtk9 to read the series back. The script's sections run as ten tests that ctest runs
# side by side, but for the two that measure how fast a run keeps its index or stops: those run
# alone (RUN_SERIAL), since a loaded machine would stretch what they time. scripts/summary.sh adds
# up their reports.
set(fault_tests
    "filesystem:1 2" "signals:3 10" "index:4" "latency:5 9" "symlinks:6" "memory_run:7"
    "memory_commands:8" "names:11 14" "cpu:12" "gui:13")
foreach(entry ${fault_tests})
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 sections)
  separate_arguments(sections)
  add_test(NAME faults.${name}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run.sh" "$<TARGET_FILE:seastate>"
                   "${CMAKE_BINARY_DIR}/reports/faults-${name}.txt"
                   "$<$<TARGET_EXISTS:seastate-gui>:$<TARGET_FILE:seastate-gui>>" ${sections})
  set_tests_properties(faults.${name} PROPERTIES LABELS "cli;faults" TIMEOUT 900 COST 20)
  if(name STREQUAL "index" OR name STREQUAL "latency")
    set_tests_properties(faults.${name} PROPERTIES RUN_SERIAL ON)
  endif()
endforeach()
