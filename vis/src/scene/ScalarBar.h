// The scalar bar of the 3D view: the colours with round tick values under them, and the field's
// title in a text box of its own above them (vtkScalarBarActor puts its title on the labels' side,
// where the two overlap at some view sizes), both on opaque backdrops.
#pragma once

#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <string>

class vtkRenderer;
class vtkScalarsToColors;

namespace seastate::vis::detail {

class ScalarBar {
public:
    ScalarBar();
    ~ScalarBar();
    ScalarBar(const ScalarBar&) = delete;
    ScalarBar& operator=(const ScalarBar&) = delete;

    void addTo(vtkRenderer* renderer);
    void setTitle(const std::string& title);
    void setVisible(bool visible);
    /// The colours of `table` over [lo, hi], labelled with round values (1-2-5 steps, 0 among them
    /// when [lo, hi] spans it, a step of at least a sixth of the range).
    void setTable(vtkScalarsToColors* table, double lo, double hi);

    vtkScalarBarActor* bar() const { return m_bar; }
    vtkTextActor* title() const { return m_title; }

private:
    vtkSmartPointer<vtkScalarBarActor> m_bar;
    vtkSmartPointer<vtkTextActor> m_title;
};

} // namespace seastate::vis::detail
