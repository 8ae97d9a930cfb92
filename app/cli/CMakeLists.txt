# The command line's parsing, subcommands and dispatch (runCli), shared by seastate and the
# argument fuzzer.
seastate_add_library(seastate_cli
  SOURCES
    src/AddressSpace.cpp
    src/Cli.cpp
    src/ComponentsCommand.cpp
    src/ExportInputsCommand.cpp
    src/JsonText.cpp
    src/KinematicsCommand.cpp
    src/KinematicsVolumeOutput.cpp
    src/ModelOptions.cpp
    src/ProbeCommand.cpp
    src/RunCommand.cpp
    src/RunEstimate.cpp
    src/RunGridOptions.cpp
    src/ScenarioAt.cpp
    src/SpectrumCommand.cpp
    src/StatsCommand.cpp
    src/SummaryCommand.cpp
    src/TextOutput.cpp
    src/TransitionCommand.cpp
  HEADERS
    include/seastate/app/cli/AddressSpace.h
    include/seastate/app/cli/Cli.h
    include/seastate/app/cli/Commands.h
    include/seastate/app/cli/FolderRefusals.h
    include/seastate/app/cli/InputTools.h
    include/seastate/app/cli/JsonText.h
    include/seastate/app/cli/KinematicsVolumeOutput.h
    include/seastate/app/cli/ModelOptions.h
    include/seastate/app/cli/NameOption.h
    include/seastate/app/cli/RunEstimate.h
    include/seastate/app/cli/RunGridOptions.h
    include/seastate/app/cli/ScenarioAt.h
    include/seastate/app/cli/TextOutput.h
    include/seastate/app/cli/UsageError.h
  PUBLIC SeaState::core SeaState::vis seastate_input seastate_scenario seastate_run seastate_mpi CLI11::CLI11
         nlohmann_json::nlohmann_json Threads::Threads
)
# Every command includes CLI11 (about 6 s per file at -O2): compiled in batches.
seastate_unity_build(seastate_cli)
