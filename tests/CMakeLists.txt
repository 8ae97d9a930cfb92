# SeaState's test suites: one GoogleTest executable per layer, plus command-line tests.
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(core)
add_subdirectory(vis)
add_subdirectory(cli)
add_subdirectory(app)
add_subdirectory(bad_inputs)
add_subdirectory(faults)
add_subdirectory(soak)
if(SEASTATE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
