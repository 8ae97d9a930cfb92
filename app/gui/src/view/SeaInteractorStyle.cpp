// The turntable camera of the 3D view, kept inside the camera's limits.
#include <seastate/app/gui/view/SeaInteractorStyle.h>

#include <vtkCamera.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <cmath>

namespace seastate::app {

vtkStandardNewMacro(SeaInteractorStyle)

namespace {

CameraPose poseOf(vtkCamera* camera) {
    CameraPose pose;
    camera->GetPosition(pose.position.data());
    camera->GetFocalPoint(pose.focal.data());
    camera->GetViewUp(pose.viewUp.data());
    return pose;
}

void setPose(vtkCamera* camera, const CameraPose& pose) {
    camera->SetFocalPoint(pose.focal.data());
    camera->SetPosition(pose.position.data());
    camera->SetViewUp(pose.viewUp.data());
    camera->OrthogonalizeViewUp();
}

} // namespace

bool SeaInteractorStyle::enforceLimits() {
    if (CurrentRenderer == nullptr) {
        return false;
    }
    vtkCamera* camera = CurrentRenderer->GetActiveCamera();
    const CameraPose pose = poseOf(camera);
    CameraPose next = pose;
    if (m_limits) {
        const CameraLimits limits = m_limits();
        if (!insideLimits(pose, limits)) {
            next = clampPose(pose, limits);
        }
    }
    next = levelled(next); // up stays up
    const auto moved = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
        return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 1e-9;
    };
    if (!moved(next.position, pose.position) && !moved(next.focal, pose.focal) &&
        std::abs(rollDeg(pose)) < 1e-6) {
        return false;
    }
    setPose(camera, next);
    CurrentRenderer->ResetCameraClippingRange();
    return true;
}

template <typename Move>
void SeaInteractorStyle::limited(Move move) {
    if (CurrentRenderer == nullptr) {
        return;
    }
    vtkRenderWindowInteractor* interactor = Interactor;
    if (interactor == nullptr) {
        move();
        return;
    }
    const bool render = interactor->GetEnableRender();
    interactor->SetEnableRender(false);
    move();
    interactor->SetEnableRender(render);
    enforceLimits();
    interactor->Render();
}

bool SeaInteractorStyle::seaUnder(int x, int y, double hit[3]) {
    CurrentRenderer->SetDisplayPoint(x, y, 0.0);
    CurrentRenderer->DisplayToWorld();
    double nearPoint[4];
    CurrentRenderer->GetWorldPoint(nearPoint);
    CurrentRenderer->SetDisplayPoint(x, y, 1.0);
    CurrentRenderer->DisplayToWorld();
    double farPoint[4];
    CurrentRenderer->GetWorldPoint(farPoint);
    if (nearPoint[3] == 0.0 || farPoint[3] == 0.0) {
        return false;
    }
    double origin[3];
    double direction[3];
    for (int i = 0; i < 3; ++i) {
        origin[i] = nearPoint[i] / nearPoint[3];
        direction[i] = farPoint[i] / farPoint[3] - origin[i];
    }
    return seaPlaneHit(origin, direction, hit);
}

void SeaInteractorStyle::Rotate() {
    // A turntable: horizontal drags turn about the vertical through the focal point, vertical
    // drags raise or lower the camera; no roll.
    limited([this] {
        const int* now = Interactor->GetEventPosition();
        const int* last = Interactor->GetLastEventPosition();
        vtkCamera* camera = CurrentRenderer->GetActiveCamera();
        // As VTK's trackball: a drag to the right turns the camera by +azimuth about the vertical
        // (the sea turns right), a drag down lowers it.
        const CameraPose next = orbit(poseOf(camera), kOrbitDegPerPixel * (now[0] - last[0]),
                                      kOrbitDegPerPixel * (now[1] - last[1]));
        setPose(camera, next);
    });
}

void SeaInteractorStyle::Spin() {
    Rotate(); // no roll: a spin turns like a rotation
}

void SeaInteractorStyle::Pan() {
    // The sea point under the pointer follows the pointer: camera and focal point shift by the
    // move of the sea plane's point under it (or, above the horizon, by the base class's pan
    // made horizontal).
    limited([this] {
        const int* now = Interactor->GetEventPosition();
        const int* last = Interactor->GetLastEventPosition();
        double from[3];
        double to[3];
        vtkCamera* camera = CurrentRenderer->GetActiveCamera();
        CameraPose pose = poseOf(camera);
        if (seaUnder(last[0], last[1], from) && seaUnder(now[0], now[1], to)) {
            const double dx = from[0] - to[0];
            const double dz = from[2] - to[2];
            pose.position[0] += dx;
            pose.position[2] += dz;
            pose.focal[0] += dx;
            pose.focal[2] += dz;
            setPose(camera, pose);
            return;
        }
        vtkInteractorStyleTrackballCamera::Pan();
        CameraPose panned = poseOf(camera);
        const double dy = panned.focal[1] - pose.focal[1];
        panned.focal[1] -= dy;
        panned.position[1] -= dy;
        setPose(camera, panned);
    });
}

void SeaInteractorStyle::OnMouseWheelForward() {
    m_wheel = true;
    vtkInteractorStyleTrackballCamera::OnMouseWheelForward();
    m_wheel = false;
}

void SeaInteractorStyle::OnMouseWheelBackward() {
    m_wheel = true;
    vtkInteractorStyleTrackballCamera::OnMouseWheelBackward();
    m_wheel = false;
}

void SeaInteractorStyle::Dolly(double factor) {
    // The wheel zooms toward the sea under the pointer; a drag (or a pointer over the sky) toward
    // the focal point.
    limited([this, factor] {
        vtkCamera* camera = CurrentRenderer->GetActiveCamera();
        const CameraPose pose = poseOf(camera);
        double target[3] = {pose.focal[0], pose.focal[1], pose.focal[2]};
        if (m_wheel) {
            const int* at = Interactor->GetEventPosition();
            double hit[3];
            if (seaUnder(at[0], at[1], hit)) {
                target[0] = hit[0];
                target[1] = hit[1];
                target[2] = hit[2];
            }
        }
        setPose(camera, zoomToward(pose, target, factor));
    });
}

} // namespace seastate::app
