# `mpirun -np 2 seastate run` against serial runs (run.sh): label mpi, a few seconds each.
if(NOT SEASTATE_MPI OR NOT MPIEXEC_EXECUTABLE)
  return()
endif()
foreach(case identical failing badinput signal singleton tiled idle)
  add_test(NAME mpi.${case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run.sh" ${case} "$<TARGET_FILE:seastate>"
                   "${MPIEXEC_EXECUTABLE}")
  set_tests_properties(mpi.${case} PROPERTIES LABELS mpi TIMEOUT 120 COST 10)
endforeach()
