// The 3D view's mouse interaction: a turntable camera (up stays up) on VTK's trackball style,
// without its one-letter keys, kept inside the camera's limits.
#pragma once

#include <seastate/app/gui/view/CameraMath.h>

#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>

#include <functional>

namespace seastate::app {

// A turntable camera without VTK's one-letter keys (w, s, e, q, r, f, p, 3, ...): the window
// owns the keyboard, and 'e'/'q' would otherwise end the interactor. A left drag orbits about the
// focal point (CameraMath's orbit: elevation in [kMinElevationDeg, 90], roll 0; ctrl-drag, VTK's
// spin, does the same), a middle or shift-left drag pans over the sea (the point under the
// pointer follows it), the wheel zooms toward the sea under the pointer and a right drag toward
// the focal point. Every move ends levelled and inside the limits the window gives (CameraMath's
// clampPose) before the view is drawn.
class SeaInteractorStyle : public vtkInteractorStyleTrackballCamera {
public:
    static SeaInteractorStyle* New();
    vtkTypeMacro(SeaInteractorStyle, vtkInteractorStyleTrackballCamera)
    void OnChar() override {}
    void OnKeyPress() override {}

    /// Where the camera may go; without it the camera is not limited.
    void setLimits(std::function<CameraLimits()> limits) { m_limits = std::move(limits); }
    /// Moves the renderer's camera into the limits and levels it (roll 0); true if it had to move.
    bool enforceLimits();
    /// Whether a drag is in progress (rotate, pan, spin or zoom).
    bool dragging() { return GetState() != VTKIS_NONE; }

    void Rotate() override;
    void Spin() override;
    void Pan() override;
    void OnMouseWheelForward() override;
    void OnMouseWheelBackward() override;

protected:
    void Dolly(double factor) override;

private:
    /// Runs one of the base class's camera moves without drawing, then limits and draws.
    template <typename Move>
    void limited(Move move);

    /// Where the sea plane is under the display pixel (x, y) (m); false above the horizon.
    bool seaUnder(int x, int y, double hit[3]);

    std::function<CameraLimits()> m_limits;
    bool m_wheel = false; ///< a Dolly from the wheel (toward the pointer)
};

} // namespace seastate::app
