# The bad-input battery (cases.tsv, run.sh) against the seastate executable, label cli: four tests
# of every fourth case each, which ctest runs side by side; scripts/summary.sh adds up their
# reports.
set(shards 4)
foreach(shard RANGE 1 ${shards})
  add_test(NAME bad_inputs.${shard}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run.sh" "$<TARGET_FILE:seastate>"
                   "${CMAKE_CURRENT_SOURCE_DIR}/cases.tsv"
                   "${CMAKE_BINARY_DIR}/reports/bad-inputs-${shard}.txt" "${shard}/${shards}")
  set_tests_properties(bad_inputs.${shard} PROPERTIES LABELS cli TIMEOUT 900 COST 40)
endforeach()
