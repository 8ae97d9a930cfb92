// The 3D scene of the sea: renderer, surface actor coloured by a field, scalar bar, sun light, sky
// background, a camera that follows the viewpoint, and the charts (drawn in a window of their own).
#pragma once

#include <seastate/vis/charts/ChartOverlays.h>
#include <seastate/vis/scene/Colormaps.h>

#include <vtkSmartPointer.h>

#include <array>
#include <memory>
#include <string>

class vtkActor;
class vtkCallbackCommand;
class vtkLight;
class vtkLookupTable;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderWindow;
class vtkRenderer;
class vtkScalarBarActor;

namespace seastate::vis::detail {
class ScalarBar;
}

namespace seastate::vis {

class SceneMarkers;

/// How the surface is coloured.
struct ColoringOptions {
    ColorField field = ColorField::Height;
    Colormap colormap = Colormap::Balance;
    bool automaticRange = true; ///< range from the current frame (symmetric for Balance)
    double rangeMin = -1.0;     ///< fixed range, used when automaticRange is false (field unit)
    double rangeMax = 1.0;
    bool showScalarBar = true;
};

/// The sea's renderers and actors. Feed it a surface poly data (updated in place by its owner);
/// call updateColoring() after each update. Not thread-safe: use from the rendering thread.
class SeaScene {
public:
    SeaScene();
    ~SeaScene();
    SeaScene(const SeaScene&) = delete;
    SeaScene& operator=(const SeaScene&) = delete;

    /// Adds the sea renderer to a window. The window must outlive the scene's use of it.
    void attach(vtkRenderWindow* window);
    /// Adds the charts' renderers to their own window (ChartOverlays::attach).
    void attachCharts(vtkRenderWindow* window) { m_overlays->attach(window); }

    /// The surface to draw: points already displaced, point arrays as SurfacePolyData writes them
    /// (Height, HorizontalDisplacement, Jacobian, Normals). The scene adds a "Slope" array when
    /// colouring by slope. Not owned beyond a reference count.
    void setSurface(vtkPolyData* surface);

    /// Changes field, colormap or range. Throws std::invalid_argument for a fixed range that is
    /// not finite with min < max.
    void setColoring(const ColoringOptions& options);
    const ColoringOptions& coloring() const { return m_coloring; }
    /// The range the lookup table currently spans (field unit).
    void currentRange(double& lo, double& hi) const;

    /// Recomputes derived arrays and, with an automatic range, the range; call after every
    /// surface update.
    void updateColoring();

    /// Moves the camera with the viewpoint: camera and focal point shift by the viewpoint's change,
    /// so the user's orbit and zoom are kept. (m)
    void followViewpoint(double viewX, double viewZ);
    /// Puts the camera looking at the viewpoint from `distance` (m), 30 degrees down, from the
    /// side opposite to `windDirection` (rad) so waves run away from the viewer.
    void resetCamera(double viewX, double viewZ, double distance, double windDirection);
    /// Puts the camera at `position` looking at `focal` with `viewUp` ((x, y, z), m) and a
    /// vertical view angle (deg). (viewX, viewZ) is the viewpoint (m) followViewpoint follows from.
    void setCamera(const double position[3], const double focal[3], const double viewUp[3],
                   double viewX, double viewZ, double viewAngleDeg);

    /// The wind the arrow on the sea shows: speed (m/s) and the direction it blows toward (rad,
    /// from +x toward +z).
    void setWind(double speed, double direction);
    /// The wind arrow as drawn: its direction (unit, on the sea plane) and length (m); false when
    /// it is hidden (calm).
    bool windArrow(double direction[3], double& length) const;
    /// The label beside the arrow's tip (empty: none): the compass bearing of what it shows.
    void setArrowLabel(const std::string& label);
    std::string arrowLabel() const;
    /// The arrow's tail and tip as last drawn, in display pixels (x right, y up); false when it
    /// is hidden.
    bool windArrowOnScreen(double tail[2], double tip[2]) const;
    /// The scale bar's length (m) as last drawn.
    double scaleBarLength() const;

    ChartOverlays& overlays() { return *m_overlays; }
    vtkRenderer* renderer() const;
    vtkActor* surfaceActor() const;
    /// The colours and round labels of the scalar bar (its title is a text box above it).
    vtkScalarBarActor* scalarBarActor() const;

private:
    void applyLookupTable(double lo, double hi);
    /// Before each render: markers sized for the camera, fog and far sea for the camera, and a
    /// near clipping plane as far out as the scene above the sea allows (depth precision).
    void beforeRender();

    vtkSmartPointer<vtkRenderer> m_renderer;
    vtkSmartPointer<vtkActor> m_actor;
    vtkSmartPointer<vtkActor> m_farSea; ///< mean sea level to the horizon, and the sky
    vtkSmartPointer<vtkPolyDataMapper> m_mapper;
    std::unique_ptr<detail::ScalarBar> m_scalarBar;
    vtkSmartPointer<vtkLight> m_sun;
    vtkSmartPointer<vtkPolyData> m_surface;
    vtkSmartPointer<vtkLookupTable> m_table;
    std::unique_ptr<ChartOverlays> m_overlays;
    std::unique_ptr<SceneMarkers> m_markers;
    vtkSmartPointer<vtkCallbackCommand> m_beforeRender;
    ColoringOptions m_coloring;
    double m_rangeLo = -1.0;
    double m_rangeHi = 1.0;
    double m_viewX = 0.0;
    double m_viewZ = 0.0;
    double m_gridHalfSize = 0.0;        ///< of the surface's rest square (m); 0 = no fog
    std::array<double, 3> m_fogShown{}; ///< the surface's fog uniforms last set
};

} // namespace seastate::vis
