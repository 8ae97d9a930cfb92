# Faults during `seastate run` (run.sh, check_series.py); labels cli and faults (the sanitizer
# preset leaves faults out to keep CI short). Needs root for its mounts and /usr/bin/python3 with
# python3-vtk9 to read the series back.
add_test(NAME run_faults
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run.sh" "$<TARGET_FILE:seastate>"
                 "${CMAKE_BINARY_DIR}/reports/faults.txt"
                 "$<$<TARGET_EXISTS:seastate-gui>:$<TARGET_FILE:seastate-gui>>")
set_tests_properties(run_faults PROPERTIES LABELS "cli;faults" TIMEOUT 900 RUN_SERIAL ON)
