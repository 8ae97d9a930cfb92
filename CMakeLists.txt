# SeaState: spectrum-based Gerstner ocean waves (core library, VTK layer, CLI and GUI).
cmake_minimum_required(VERSION 3.25)
project(SeaState VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Wind-driven ocean waves as a sum of spectrum-based Gerstner waves")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEASTATE_WERROR "Treat compiler warnings as errors" OFF)
option(SEASTATE_NATIVE "Optimise for the building machine (-march=native) instead of x86-64-v3" OFF)
option(SEASTATE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SEASTATE_BUILD_RENDER_TESTS "Build the render tests (they need an X display)" ON)
option(SEASTATE_BUILD_BENCHMARKS "Build the Google Benchmark targets (ctest label bench)" ON)
option(SEASTATE_BUILD_GUI "Build the Qt GUI seastate-gui" ON)
option(SEASTATE_BUILD_FUZZERS "Build the libFuzzer targets (clang; the asan preset)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SeaStateTarget)

# MPI for `mpirun -np N seastate run` (app/mpi; core and vis stay free of it). OpenMPI comes
# with libvtk9-dev on Debian.
find_package(MPI COMPONENTS C)
include(CMakeDependentOption)
cmake_dependent_option(SEASTATE_MPI "Run `seastate run` over MPI ranks (mpirun)" ON "MPI_C_FOUND"
                       OFF)

# The Python module (python/): Debian's Python 3 and pybind11 by default (the python3 first on
# PATH may be another installation without NumPy); -DPython3_EXECUTABLE chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG)
endif()
# Not under the sanitizers: the interpreter is not instrumented, so the module would not load.
cmake_dependent_option(SEASTATE_PYTHON "Build the Python module seastate (pybind11, NumPy)" ON
                       "Python3_FOUND;pybind11_FOUND;NOT CMAKE_CXX_FLAGS MATCHES sanitize" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# VTK once for the whole tree, with every module any folder uses: its imported targets are then
# visible everywhere. Otherwise each folder's find_package(VTK) re-imports all of VTK's targets but
# finds the dependencies (X11, GLEW, Freetype, Qt5::OpenGL) of its own components only, and a
# fresh configure fails at generation.
set(SEASTATE_VTK_COMPONENTS CommonCore CommonDataModel CommonMisc CommonExecutionModel IOCore
    IOXML IOXMLParser FiltersCore FiltersSources ChartsCore CommonColor IOImage InteractionStyle
    RenderingAnnotation RenderingContext2D RenderingContextOpenGL2 RenderingCore
    RenderingFreeType RenderingOpenGL2 RenderingUI ViewsContext2D IOExportGL2PS
    RenderingGL2PSOpenGL2)
if(SEASTATE_BUILD_GUI)
  list(APPEND SEASTATE_VTK_COMPONENTS GUISupportQt)
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS ${SEASTATE_VTK_COMPONENTS})

add_subdirectory(core)
add_subdirectory(vis)
add_subdirectory(app)

if(SEASTATE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEASTATE_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
if(SEASTATE_PYTHON)
  add_subdirectory(python)
endif()
