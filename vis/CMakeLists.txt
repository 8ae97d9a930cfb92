# seastate_vis: the VTK layer of SeaState (no Qt): colormaps, charts, the 3D scene, offscreen render.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor
  ChartsCore RenderingContext2D RenderingContextOpenGL2
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType RenderingUI
  InteractionStyle IOImage)

add_library(seastate_vis
  src/ChartOverlays.cpp
  src/Colormaps.cpp
  src/RenderUtils.cpp
  src/SeaScene.cpp
)
add_library(SeaState::vis ALIAS seastate_vis)
target_include_directories(seastate_vis PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(seastate_vis PUBLIC SeaState::core ${VTK_LIBRARIES})
# Without the module auto-initialisation render windows render nothing and charts crash.
vtk_module_autoinit(TARGETS seastate_vis MODULES ${VTK_LIBRARIES})
seastate_configure_target(seastate_vis)
