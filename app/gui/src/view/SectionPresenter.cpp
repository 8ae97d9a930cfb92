// The vertical section's actions and its resampling before each render.
#include <seastate/app/gui/view/SectionPresenter.h>
#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/core/evaluation/KinematicsVolume.h>
#include <seastate/core/session/SeaSession.h>

#include <QAction>
#include <QActionGroup>
#include <QMenu>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cmath>

namespace seastate::app {

SectionPresenter::SectionPresenter(const SimulationController& controller, vtkRenderWindow* window,
                                   vtkRenderer* sea, QObject* parent)
    : QObject(parent), m_controller(controller), m_window(window) {
    m_view.attach(window, sea);
    m_toggle = new QAction(tr("Vertical &section"), this);
    m_toggle->setCheckable(true);
    m_toggle->setChecked(false);
    m_toggle->setToolTip(tr("The water under a line through the viewpoint along the wind, with "
                            "velocity arrows, drawn over the sea"));
    m_fields = new QActionGroup(this);
    m_bySpeed = new QAction(tr("Section by speed"), m_fields);
    m_byPressure = new QAction(tr("Section by dynamic pressure"), m_fields);
    for (QAction* action : {m_bySpeed, m_byPressure}) {
        action->setCheckable(true);
    }
    m_bySpeed->setChecked(true);
    connect(m_toggle, &QAction::toggled, this, [this](bool on) {
        m_view.setVisible(on);
        m_sampledAt[0] = NAN; // resample now
        m_window->Render();
    });
    connect(m_fields, &QActionGroup::triggered, this, [this](QAction* action) {
        m_view.setField(action == m_byPressure ? vis::SectionField::DynamicPressure
                                               : vis::SectionField::Speed);
        m_window->Render();
    });
    // Before every render of the 3D view, so that the section follows each frame without a hook
    // in the frame loop.
    m_beforeRender = vtkSmartPointer<vtkCallbackCommand>::New();
    m_beforeRender->SetClientData(this);
    m_beforeRender->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
        static_cast<SectionPresenter*>(self)->update();
    });
    window->AddObserver(vtkCommand::StartEvent, m_beforeRender);
}

SectionPresenter::~SectionPresenter() {
    m_window->RemoveObserver(m_beforeRender);
}

void SectionPresenter::fillMenu(QMenu* view) const {
    view->addAction(m_toggle);
    view->addAction(m_bySpeed);
    view->addAction(m_byPressure);
}

void SectionPresenter::update() {
    if (!m_view.visible()) {
        return;
    }
    const double state[4] = {m_controller.time(), m_controller.viewX(), m_controller.viewZ(),
                             m_controller.windDirection()};
    if (std::equal(state, state + 4, m_sampledAt)) {
        return;
    }
    std::copy(state, state + 4, m_sampledAt);
    const core::SeaParams sea = m_controller.model().currentSea();
    const std::vector<core::WaveComponent>& waves = m_controller.session().waves();
    // The largest component's wavelength sets the scale, as it sets the camera's framing.
    double kPeak = 0.0;
    double largest = 0.0;
    for (const core::WaveComponent& c : waves) {
        if (c.amplitude > largest && c.k > 0.0) {
            largest = c.amplitude;
            kPeak = c.k;
        }
    }
    const double wavelength = kPeak > 0.0 ? 2.0 * std::acos(-1.0) / kPeak : 50.0;
    core::SectionLine line;
    line.centreX = state[1];
    line.centreZ = state[2];
    line.direction = state[3];
    line.length = std::clamp(2.0 * wavelength, 20.0, 1000.0);
    // Orbits shrink as e^{k y}: at 0.3 wavelengths down to 15 % of the surface's.
    line.depth = std::min(0.3 * wavelength, sea.depth);
    core::KinematicsParams params;
    params.gravity = sea.gravity;
    params.depth = sea.depth;
    const core::Kinematics kinematics(waves, params);
    m_view.update(core::sampleSection(kinematics, line, state[0]));
}

} // namespace seastate::app
