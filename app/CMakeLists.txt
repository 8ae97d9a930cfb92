# app: SeaState's two programs and the libraries they share. Wiring only: the physics lives in core,
# the drawing and the files in vis. Each library has its folder (src/, include/seastate/app/LIB/)
# and is made by seastate_add_library (cmake/SeaStateTarget.cmake).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(ZLIB REQUIRED)

add_subdirectory(input)
add_subdirectory(measured)
add_subdirectory(scenario)
add_subdirectory(run)
add_subdirectory(mpi)
add_subdirectory(cli)
add_subdirectory(seastate)

# The Qt analysis window (seastate-gui).
if(SEASTATE_BUILD_GUI)
  add_subdirectory(gui)
  add_subdirectory(seastate-gui)
endif()
