// The markers of the 3D view that follow the camera: the wind arrow on the sea and the scale bar.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkActor;
class vtkActor2D;
class vtkPoints;
class vtkRenderer;
class vtkTextActor;
class vtkTransform;

namespace seastate::vis {

class SceneMarkers {
public:
    /// Adds the arrow and the scale bar to `renderer`.
    explicit SceneMarkers(vtkRenderer* renderer);

    /// The wind: speed (m/s) and the direction it blows toward (rad, from +x toward +z). A calm
    /// wind hides the arrow.
    void setWind(double speed, double direction);
    /// The label drawn beside the arrow's tip (empty: none), e.g. the compass bearing of a
    /// measured sea's mean wave direction.
    void setArrowLabel(const std::string& label);
    const std::string& arrowLabel() const { return m_arrowText; }
    /// Where the arrow's tail and tip were last drawn, in display pixels (x right, y up, of the
    /// render window); false when the arrow is hidden.
    bool arrowOnScreen(double tail[2], double tip[2]) const;
    /// Places the arrow at the viewpoint (m) and sizes arrow and scale bar for the renderer's
    /// camera and viewport; called before each render.
    void update(double viewX, double viewZ);

    /// The arrow's direction (unit, y = 0) as its actor draws it, and its length (m).
    void arrow(double direction[3], double& length) const;
    bool arrowVisible() const;
    /// The scale bar's length (m) and its label.
    double scaleLength() const { return m_scaleLength; }
    std::string scaleLabel() const;

    /// The arrow's length for a wind speed (m/s) seen from `distance` (m): 12 % of the distance
    /// at 10 m/s, in proportion to the speed up to 30 m/s.
    static double arrowLength(double speed, double distance);

private:
    vtkRenderer* m_renderer;
    vtkSmartPointer<vtkActor> m_arrow;
    vtkSmartPointer<vtkTransform> m_arrowTransform;
    vtkSmartPointer<vtkActor2D> m_bar;
    vtkSmartPointer<vtkPoints> m_barPoints;
    vtkSmartPointer<vtkTextActor> m_label;
    vtkSmartPointer<vtkTextActor> m_arrowLabel;
    std::string m_arrowText;
    double m_tail[2] = {0.0, 0.0};
    double m_tip[2] = {0.0, 0.0};
    double m_speed = 0.0;
    double m_direction = 0.0;
    double m_arrowLength = 0.0;
    double m_scaleLength = 0.0;
};

} // namespace seastate::vis
