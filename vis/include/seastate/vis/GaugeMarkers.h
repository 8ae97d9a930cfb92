// Markers of the wave gauges on the sea: a vertical staff at each gauge's position, in the
// gauge's colour (gaugeColour), through the surface; and picking a point of the surface under the
// mouse, which is where a click places a gauge.
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <optional>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace seastate::vis {

class GaugeMarkers {
public:
    GaugeMarkers();
    ~GaugeMarkers();
    GaugeMarkers(const GaugeMarkers&) = delete;
    GaugeMarkers& operator=(const GaugeMarkers&) = delete;

    /// Adds the markers' actor to `renderer` (the sea's).
    void attach(vtkRenderer* renderer);
    /// One staff per (x, z) (m) from y = -halfHeight to +halfHeight (m), gauge i in gaugeColour(i).
    void setGauges(const std::vector<std::array<double, 2>>& positions, double halfHeight);
    vtkActor* actor() const;
    vtkPolyData* polyData() const;

private:
    vtkSmartPointer<vtkPolyData> m_lines;
    vtkSmartPointer<vtkActor> m_actor;
};

/// The world point (x, y, z) (m) of `surface` (an actor of `renderer`) under the display pixel
/// (x, y) (VTK display coordinates: origin bottom left, device pixels), or none when the pixel
/// shows no part of it.
std::optional<std::array<double, 3>> pickSurface(vtkRenderer* renderer, vtkActor* surface, double x,
                                                 double y);

} // namespace seastate::vis
