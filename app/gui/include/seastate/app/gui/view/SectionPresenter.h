// The 3D view's vertical section (View > Vertical section, off by default): the water under a
// line through the viewpoint along the wind, coloured by speed or dynamic pressure, with velocity
// arrows (vis::SectionView), resampled from the live components whenever the sea moves on.
#pragma once

#include <seastate/vis/scene/SectionView.h>

#include <QObject>
#include <vtkSmartPointer.h>

#include <cmath>

class QAction;
class QActionGroup;
class QMenu;
class vtkCallbackCommand;
class vtkRenderWindow;
class vtkRenderer;

namespace seastate::app {

class SimulationController;

class SectionPresenter : public QObject {
    Q_OBJECT
public:
    /// Adds the section's layer to `window` over `sea` (the scene's renderer). The controller and
    /// the window outlive the presenter.
    SectionPresenter(const SimulationController& controller, vtkRenderWindow* window,
                     vtkRenderer* sea, QObject* parent = nullptr);
    ~SectionPresenter() override;
    SectionPresenter(const SectionPresenter&) = delete;
    SectionPresenter& operator=(const SectionPresenter&) = delete;

    /// Adds the toggle and the colouring choice to the View menu.
    void fillMenu(QMenu* view) const;
    QAction* toggle() const { return m_toggle; }
    QAction* byPressure() const { return m_byPressure; }
    vis::SectionView& view() { return m_view; }

    /// The section's line: through the viewpoint along the wind, two wavelengths of the largest
    /// component long (20 to 1000 m), down to 0.3 of one or the bed. Resamples when shown and the
    /// time, viewpoint or wind changed since the last sample; called before every render.
    void update();

private:
    const SimulationController& m_controller;
    vtkRenderWindow* m_window;
    vis::SectionView m_view;
    QAction* m_toggle;
    QAction* m_bySpeed;
    QAction* m_byPressure;
    QActionGroup* m_fields;
    vtkSmartPointer<vtkCallbackCommand> m_beforeRender;
    double m_sampledAt[4] = {NAN, NAN, NAN, NAN}; ///< time, viewpoint x, z, wind direction
};

} // namespace seastate::app
