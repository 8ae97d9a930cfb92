# A scenario run frame by frame (the frame loop of `seastate run` and of the GUI's export, so
# both write the same series).
seastate_add_library(seastate_run
  SOURCES
    src/SeaRun.cpp
  HEADERS
    include/seastate/app/run/SeaRun.h
    include/seastate/app/run/SeaRunSource.h
  PUBLIC SeaState::core SeaState::vis
)
