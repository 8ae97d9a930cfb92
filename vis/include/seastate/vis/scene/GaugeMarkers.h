// Markers of the wave gauges on the sea: a vertical staff at each gauge's position, in the
// gauge's colour (gaugeColour), through the surface and standing above it, with the gauge's
// number at its top; and picking a point of the surface under the
// mouse, which is where a click places a gauge.
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <optional>
#include <vector>

class vtkActor;
class vtkBillboardTextActor3D;
class vtkPolyData;
class vtkRenderer;

namespace seastate::vis {

class GaugeMarkers {
public:
    GaugeMarkers();
    ~GaugeMarkers();
    GaugeMarkers(const GaugeMarkers&) = delete;
    GaugeMarkers& operator=(const GaugeMarkers&) = delete;

    /// Staff line width (pixels), drawn as a tube.
    static constexpr float kStaffWidth = 6.0F;
    /// The staff's top, in units of halfHeight above the still water level.
    static constexpr double kStaffTop = 6.0;

    /// Adds the markers' actors (staffs and numbers) to `renderer` (the sea's).
    void attach(vtkRenderer* renderer);
    /// One staff per (x, z) (m) from y = -halfHeight to kStaffTop halfHeight (m), gauge i in
    /// gaugeColour(i), labelled i + 1 at its top.
    void setGauges(const std::vector<std::array<double, 2>>& positions, double halfHeight);
    vtkActor* actor() const;
    vtkPolyData* polyData() const;
    /// The gauges' numbers, one per staff, in order.
    const std::vector<vtkSmartPointer<vtkBillboardTextActor3D>>& labels() const;

private:
    vtkSmartPointer<vtkPolyData> m_lines;
    vtkSmartPointer<vtkActor> m_actor;
    std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> m_labels;
    vtkRenderer* m_renderer = nullptr; // not owned: the sea's renderer, once attached
};

/// The world point (x, y, z) (m) of `surface` (an actor of `renderer`) under the display pixel
/// (x, y) (VTK display coordinates: origin bottom left, device pixels), or none when the pixel
/// shows no part of it.
std::optional<std::array<double, 3>> pickSurface(vtkRenderer* renderer, vtkActor* surface, double x,
                                                 double y);

} // namespace seastate::vis
