// The trackball camera kept inside the camera's limits.
#include "SeaInteractorStyle.h"

#include <vtkCamera.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

namespace seastate::app {

vtkStandardNewMacro(SeaInteractorStyle)

bool SeaInteractorStyle::enforceLimits() {
    if (!m_limits || CurrentRenderer == nullptr) {
        return false;
    }
    vtkCamera* camera = CurrentRenderer->GetActiveCamera();
    CameraPose pose;
    camera->GetPosition(pose.position.data());
    camera->GetFocalPoint(pose.focal.data());
    camera->GetViewUp(pose.viewUp.data());
    const CameraLimits limits = m_limits();
    if (insideLimits(pose, limits)) {
        return false;
    }
    const CameraPose clamped = clampPose(pose, limits);
    camera->SetFocalPoint(clamped.focal.data());
    camera->SetPosition(clamped.position.data());
    camera->OrthogonalizeViewUp();
    CurrentRenderer->ResetCameraClippingRange();
    return true;
}

template <typename Move>
void SeaInteractorStyle::limited(Move move) {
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

void SeaInteractorStyle::Rotate() {
    limited([this] { vtkInteractorStyleTrackballCamera::Rotate(); });
}

void SeaInteractorStyle::Spin() {
    limited([this] { vtkInteractorStyleTrackballCamera::Spin(); });
}

void SeaInteractorStyle::Pan() {
    limited([this] { vtkInteractorStyleTrackballCamera::Pan(); });
}

void SeaInteractorStyle::Dolly(double factor) {
    limited([this, factor] { vtkInteractorStyleTrackballCamera::Dolly(factor); });
}

} // namespace seastate::app
