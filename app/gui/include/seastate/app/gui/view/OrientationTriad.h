// The 3D view's orientation triad: x, y (up) and z axes in a corner, turning with the camera.
#pragma once

#include <vtkSmartPointer.h>

class vtkOrientationMarkerWidget;
class vtkRenderWindowInteractor;

namespace seastate::app {

/// A triad of the axes labelled x, y (up) and z in the lower left corner of the interactor's
/// window, enabled and not interactive (it cannot be dragged or resized).
vtkSmartPointer<vtkOrientationMarkerWidget>
makeOrientationTriad(vtkRenderWindowInteractor* interactor);

} // namespace seastate::app
