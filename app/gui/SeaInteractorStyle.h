// The 3D view's mouse interaction: VTK's trackball camera without its one-letter keys.
#pragma once

#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>

namespace seastate::app {

// The trackball camera without VTK's one-letter keys (w, s, e, q, r, f, p, 3, ...): the window
// owns the keyboard, and 'e'/'q' would otherwise end the interactor.
class SeaInteractorStyle : public vtkInteractorStyleTrackballCamera {
public:
    static SeaInteractorStyle* New();
    vtkTypeMacro(SeaInteractorStyle, vtkInteractorStyleTrackballCamera)
    void OnChar() override {}
    void OnKeyPress() override {}
};

} // namespace seastate::app
