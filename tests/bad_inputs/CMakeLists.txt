# The bad-input battery (cases.tsv, run.sh) against the seastate executable, label cli.
add_test(NAME bad_inputs
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run.sh" "$<TARGET_FILE:seastate>"
                 "${CMAKE_CURRENT_SOURCE_DIR}/cases.tsv" "${CMAKE_BINARY_DIR}/reports/bad-inputs.txt")
set_tests_properties(bad_inputs PROPERTIES LABELS cli TIMEOUT 900)
