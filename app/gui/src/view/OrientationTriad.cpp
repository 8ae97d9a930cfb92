// The orientation triad of the 3D view.
#include <seastate/app/gui/view/OrientationTriad.h>

#include <vtkAxesActor.h>
#include <vtkCaptionActor2D.h>
#include <vtkNew.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace seastate::app {

vtkSmartPointer<vtkOrientationMarkerWidget>
makeOrientationTriad(vtkRenderWindowInteractor* interactor) {
    vtkNew<vtkAxesActor> axes;
    axes->SetXAxisLabelText("x");
    axes->SetYAxisLabelText("y (up)");
    axes->SetZAxisLabelText("z");
    axes->SetShaftTypeToCylinder();
    axes->SetTotalLength(1.0, 1.0, 1.0);
    for (vtkCaptionActor2D* caption :
         {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(),
          axes->GetZAxisCaptionActor2D()}) {
        vtkTextProperty* text = caption->GetCaptionTextProperty();
        text->SetColor(0.05, 0.05, 0.10);
        text->ShadowOff();
        text->ItalicOff();
        text->BoldOn();
        text->SetFontSize(14);
        caption->GetTextActor()->SetTextScaleModeToNone();
    }
    auto widget = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
    widget->SetOrientationMarker(axes);
    widget->SetInteractor(interactor);
    widget->SetViewport(0.0, 0.0, 0.17, 0.25); // room for the labels at 1024 x 700
    widget->SetEnabled(1);
    widget->InteractiveOff();
    return widget;
}

} // namespace seastate::app
