// The wave components of one frame as a vtkPolyData of vertices in wave-number space.
#pragma once

#include <seastate/vis/export/FrameInfo.h>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <vector>

namespace seastate::vis::detail {

/// One vertex per component at (kx, 0, kz) (rad/m) with point arrays Amplitude (m),
/// TargetAmplitude (m), Frequency (rad/s), Direction (rad) and Id, plus field data Time (s).
/// Arrays are reused between frames and only grow.
class ComponentPoints {
public:
    ComponentPoints();
    void update(double time, const std::vector<ComponentRow>& rows);
    vtkPolyData* polyData() const { return m_polyData; }

private:
    vtkNew<vtkPolyData> m_polyData;
};

} // namespace seastate::vis::detail
