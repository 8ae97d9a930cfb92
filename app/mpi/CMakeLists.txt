# `seastate run` over MPI ranks (time-parallel); without SEASTATE_MPI a world of one process.
seastate_add_library(seastate_mpi
  SOURCES
    src/MpiWorld.cpp
    src/ParallelRun.cpp
  HEADERS
    include/seastate/app/mpi/MpiWorld.h
    include/seastate/app/mpi/ParallelRun.h
  PUBLIC seastate_run
)
if(SEASTATE_MPI)
  target_link_libraries(seastate_mpi PRIVATE MPI::MPI_C)
  # The C API only: mpi.h would otherwise pull in the deprecated C++ bindings of OpenMPI.
  target_compile_definitions(seastate_mpi PRIVATE SEASTATE_WITH_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
