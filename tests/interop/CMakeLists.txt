# Interoperability checked by the tools themselves (ctest label `interop`): OpenFOAM v1912
# (Debian's openfoam, scripts/install-deps.sh) runs SeaState's waveProperties at a tank's inlet.
# Without OpenFOAM the tests fail and say how to install it.
find_program(SEASTATE_INTERFOAM interFoam)
if(SEASTATE_INTERFOAM)
  get_filename_component(seastate_openfoam_bin "${SEASTATE_INTERFOAM}" DIRECTORY)
else()
  set(seastate_openfoam_bin "/usr/bin")
endif()
# Debian's applications find their etc/ files through WM_PROJECT_DIR (when the caller has none).
set(SEASTATE_OPENFOAM_DIR "/usr/share/openfoam" CACHE PATH "OpenFOAM's project directory (etc/)")

add_executable(seastate_interop_tests OpenFoamInletTest.cpp)
target_link_libraries(seastate_interop_tests PRIVATE SeaState::core GTest::gtest_main)
target_compile_definitions(seastate_interop_tests PRIVATE
  SEASTATE_OPENFOAM_BIN="${seastate_openfoam_bin}"
  SEASTATE_OPENFOAM_DIR="${SEASTATE_OPENFOAM_DIR}"
  SEASTATE_INTEROP_CASE="${CMAKE_CURRENT_SOURCE_DIR}/case")
seastate_configure_target(seastate_interop_tests)
gtest_discover_tests(seastate_interop_tests
  PROPERTIES LABELS interop TIMEOUT 180
  DISCOVERY_TIMEOUT 60)
