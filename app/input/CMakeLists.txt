# The one reader of whole input files (scenario files, measured spectra, stats records), checked
# on the open descriptor.
seastate_add_library(seastate_input
  SOURCES
    src/CappedFile.cpp
  HEADERS
    include/seastate/app/input/CappedFile.h
)
