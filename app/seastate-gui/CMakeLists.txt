# seastate-gui: the Qt analysis window.
add_executable(seastate-gui main.cpp)
target_link_libraries(seastate-gui PRIVATE seastate_gui)
target_compile_definitions(seastate-gui PRIVATE SEASTATE_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS seastate-gui MODULES ${SEASTATE_GUI_VTK_MODULES})
# Both programs in build/<preset>/bin.
set_target_properties(seastate-gui PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
seastate_configure_target(seastate-gui)
