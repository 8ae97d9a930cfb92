# Measured spectra (NDBC, CSV; plain or gzip) read from their files, and a record's summary.
seastate_add_library(seastate_measured
  SOURCES
    src/MeasuredFiles.cpp
    src/RecordSummary.cpp
  HEADERS
    include/seastate/app/measured/MeasuredFiles.h
    include/seastate/app/measured/RecordSummary.h
  PUBLIC SeaState::core
  PRIVATE seastate_input ZLIB::ZLIB
)
