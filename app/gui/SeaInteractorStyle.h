// The 3D view's mouse interaction: VTK's trackball camera without its one-letter keys, kept inside
// the camera's limits.
#pragma once

#include "CameraMath.h"

#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>

#include <functional>

namespace seastate::app {

// The trackball camera without VTK's one-letter keys (w, s, e, q, r, f, p, 3, ...): the window
// owns the keyboard, and 'e'/'q' would otherwise end the interactor. Every rotation, pan, spin and
// zoom (drag or wheel) ends inside the limits the window gives (CameraMath's clampPose) before the
// view is drawn.
class SeaInteractorStyle : public vtkInteractorStyleTrackballCamera {
public:
    static SeaInteractorStyle* New();
    vtkTypeMacro(SeaInteractorStyle, vtkInteractorStyleTrackballCamera)
    void OnChar() override {}
    void OnKeyPress() override {}

    /// Where the camera may go; without it the camera is not limited.
    void setLimits(std::function<CameraLimits()> limits) { m_limits = std::move(limits); }
    /// Moves the renderer's camera into the limits; true if it had to move.
    bool enforceLimits();
    /// Whether a drag is in progress (rotate, pan, spin or zoom).
    bool dragging() { return GetState() != VTKIS_NONE; }

    void Rotate() override;
    void Spin() override;
    void Pan() override;

protected:
    void Dolly(double factor) override;

private:
    /// Runs one of the base class's camera moves without drawing, then limits and draws.
    template <typename Move>
    void limited(Move move);

    std::function<CameraLimits()> m_limits;
};

} // namespace seastate::app
