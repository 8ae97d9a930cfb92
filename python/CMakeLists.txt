# The Python module `seastate` (pybind11, NumPy arrays): core's spectra, seas, evaluators, gauges,
# kinematics and record statistics, and vis's ParaView series (the frame loop of `seastate run`,
# seastate_run). The sea options are read by the command line's own ModelOptions (and measured
# files and scenarios by seastate_scenario), so the module accepts and rejects what the CLI does,
# with the same messages.
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

pybind11_add_module(seastate_python MODULE NO_EXTRAS
  src/Module.cpp
  src/SeaOptions.cpp
  src/BindSpectra.cpp
  src/BindSea.cpp
  src/BindKinematics.cpp
  src/BindDirectional.cpp
  src/BindRecords.cpp
  src/BindSession.cpp
  src/BindSeries.cpp
  "${PROJECT_SOURCE_DIR}/app/cli/src/ModelOptions.cpp"
)
set_target_properties(seastate_python PROPERTIES OUTPUT_NAME seastate
                                                 LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
target_include_directories(seastate_python PRIVATE "${PROJECT_SOURCE_DIR}/app/cli/include")
target_link_libraries(seastate_python PRIVATE seastate_scenario seastate_run SeaState::core
                                             SeaState::vis CLI11::CLI11 ZLIB::ZLIB
                                             nlohmann_json::nlohmann_json)
# write_series writes through vis (VTK's XML writers): VTK's object factories must be initialised.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore IOXML)
vtk_module_autoinit(TARGETS seastate_python MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_python)
seastate_unity_build(seastate_python)
# A shared module links core's, vis's, the input, measured, scenario and run libraries' objects: they must be
# position independent.
set_property(TARGET seastate_core seastate_vis seastate_input seastate_measured seastate_scenario
                    seastate_run PROPERTY POSITION_INDEPENDENT_CODE ON)

# Relative to the install prefix; the default is on Debian's sys.path for the prefix /usr/local.
set(SEASTATE_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS seastate_python LIBRARY DESTINATION "${SEASTATE_PYTHON_INSTALL_DIR}"
        COMPONENT python)

# pytest suites under the interpreter the module was built for, with the module and the CLI of
# this build (label python).
if(SEASTATE_BUILD_TESTS)
  file(GLOB SEASTATE_PYTHON_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py")
  foreach(test_file IN LISTS SEASTATE_PYTHON_TESTS)
    get_filename_component(test_name "${test_file}" NAME_WE)
    add_test(NAME "python.${test_name}"
             COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${test_file}"
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties("python.${test_name}" PROPERTIES
      LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SEASTATE_CLI=$<TARGET_FILE:seastate>;SEASTATE_SOURCE=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
