# app: the seastate command line (and, later, the GUI). Wiring only; physics lives in core.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

find_package(ZLIB REQUIRED)

# Scenario files (JSON) into core::Scenario, and measured spectra (NDBC, CSV; plain or gzip) from
# their files; shared by the CLI and the GUI.
add_library(seastate_scenario STATIC
  measured/MeasuredFiles.cpp
  measured/RecordSummary.cpp
  scenario/CappedFile.cpp
  scenario/ScenarioJson.cpp
)
target_include_directories(seastate_scenario PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
                                                    "${CMAKE_CURRENT_SOURCE_DIR}/measured"
                                                    "${CMAKE_CURRENT_SOURCE_DIR}/scenario")
target_link_libraries(seastate_scenario PUBLIC SeaState::core
                                        PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
seastate_configure_target(seastate_scenario)

# A scenario run frame by frame (the frame loop of `seastate run` and of the GUI's export, so both
# write the same series).
add_library(seastate_run STATIC
  run/SeaRun.cpp
)
target_include_directories(seastate_run PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(seastate_run PUBLIC SeaState::core SeaState::vis)
target_compile_definitions(seastate_run PRIVATE SEASTATE_VERSION="${PROJECT_VERSION}")
seastate_configure_target(seastate_run)

# `seastate run` over MPI ranks (time-parallel); without SEASTATE_MPI a world of one process.
add_library(seastate_mpi STATIC
  mpi/MpiWorld.cpp
  mpi/ParallelRun.cpp
)
target_include_directories(seastate_mpi PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/mpi")
target_link_libraries(seastate_mpi PUBLIC seastate_run)
if(SEASTATE_MPI)
  target_link_libraries(seastate_mpi PRIVATE MPI::MPI_C)
  # The C API only: mpi.h would otherwise pull in the deprecated C++ bindings of OpenMPI.
  target_compile_definitions(seastate_mpi PRIVATE SEASTATE_WITH_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
seastate_configure_target(seastate_mpi)

# The command line's parsing, subcommands and dispatch (runCli), shared by seastate and the
# argument fuzzer.
add_library(seastate_cli STATIC
  cli/AddressSpace.cpp
  cli/Cli.cpp
  cli/ModelOptions.cpp
  cli/TextOutput.cpp
  cli/JsonText.cpp
  cli/SpectrumCommand.cpp
  cli/ComponentsCommand.cpp
  cli/ProbeCommand.cpp
  cli/SummaryCommand.cpp
  cli/TransitionCommand.cpp
  cli/RunCommand.cpp
  cli/RunEstimate.cpp
  cli/RunGridOptions.cpp
  cli/ScenarioAt.cpp
  cli/StatsCommand.cpp
  cli/KinematicsCommand.cpp
  cli/KinematicsVolumeOutput.cpp
  cli/ExportInputsCommand.cpp
)
target_include_directories(seastate_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/cli")
target_link_libraries(seastate_cli PUBLIC SeaState::core SeaState::vis seastate_scenario seastate_run
                                          seastate_mpi CLI11::CLI11
                                          nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(seastate_cli PRIVATE SEASTATE_VERSION="${PROJECT_VERSION}")
seastate_configure_target(seastate_cli)

add_executable(seastate cli/main.cpp)
target_link_libraries(seastate PRIVATE seastate_cli)
# The VTK modules seastate uses through seastate_vis, for VTK's object-factory initialisation
# (the rendering ones draw the charts of `seastate stats --plot`).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore IOXML ChartsCore RenderingContext2D
             RenderingContextOpenGL2 RenderingFreeType RenderingOpenGL2 RenderingUI ViewsContext2D)
vtk_module_autoinit(TARGETS seastate MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate)

# The Qt analysis window (seastate-gui).
if(SEASTATE_BUILD_GUI)
  add_subdirectory(gui)
endif()
