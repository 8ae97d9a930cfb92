# seastate: the command line.
add_executable(seastate main.cpp)
target_link_libraries(seastate PRIVATE seastate_cli)
# The VTK modules seastate uses through seastate_vis, for VTK's object-factory initialisation
# (the rendering ones draw the charts of `seastate stats --plot`).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore IOXML ChartsCore RenderingContext2D
             RenderingContextOpenGL2 RenderingFreeType RenderingOpenGL2 RenderingUI ViewsContext2D)
vtk_module_autoinit(TARGETS seastate MODULES ${VTK_LIBRARIES})
# Both programs in build/<preset>/bin.
set_target_properties(seastate PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
seastate_configure_target(seastate)
