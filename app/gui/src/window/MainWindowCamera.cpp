// The main window's camera: view presets, framing the sea, the camera's limits, moving the
// viewpoint and the status bar's view readout.
#include <seastate/app/gui/view/CameraMath.h>
#include <seastate/app/gui/view/SeaInteractorStyle.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Compass.h>

#include <QLabel>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <cmath>
#include <string>

namespace seastate::app {

namespace {

/// "159 deg true (SSE)": the bearing things travelling toward theta (rad) come from.
std::string compassText(double theta) {
    const double from = core::bearingFrom(theta);
    return std::to_string(static_cast<int>(std::lround(from)) % 360) + " deg true (" +
           core::compassPoint(from) + ")";
}

} // namespace

void MainWindow::resetView() {
    applyViewPreset(ViewPreset::Oblique);
}

void MainWindow::applyViewPreset(ViewPreset preset) {
    m_framedWavelength = peakWavelength();
    const CameraLimits limits = cameraLimits();
    const double distance = framingDistance(m_framedWavelength, m_controller->grid(), limits);
    const CameraPose pose =
        clampPose(presetPose(preset, m_controller->viewX(), m_controller->viewZ(), distance,
                             m_controller->windDirection()),
                  limits);
    m_scene->setCamera(pose.position.data(), pose.focal.data(), pose.viewUp.data(),
                       m_controller->viewX(), m_controller->viewZ(), kViewAngleDeg);
    showViewState();
}

void MainWindow::reframeIfSeaChanged() {
    const double wavelength = peakWavelength();
    if (!needsReframe(m_framedWavelength, wavelength) || m_style->dragging()) {
        return;
    }
    m_framedWavelength = wavelength;
    const CameraLimits limits = cameraLimits();
    vtkCamera* camera = m_scene->renderer()->GetActiveCamera();
    CameraPose pose;
    camera->GetPosition(pose.position.data());
    camera->GetFocalPoint(pose.focal.data());
    camera->GetViewUp(pose.viewUp.data());
    const double scale =
        framingDistance(wavelength, m_controller->grid(), limits) / camera->GetDistance();
    for (int i = 0; i < 3; ++i) {
        pose.position.at(i) = pose.focal.at(i) + scale * (pose.position.at(i) - pose.focal.at(i));
    }
    pose = clampPose(pose, limits);
    m_scene->setCamera(pose.position.data(), pose.focal.data(), pose.viewUp.data(),
                       m_controller->viewX(), m_controller->viewZ(), kViewAngleDeg);
}

double MainWindow::peakWavelength() const {
    return m_controller->session().peakWavelength(); // on the sea's depth, as the grid follows it
}

CameraLimits MainWindow::cameraLimits() const {
    return app::cameraLimits(m_controller->grid(), m_controller->info().hsTarget);
}

QString MainWindow::viewReadout() const {
    const SeaInfo info = m_controller->info();
    const QString where =
        tr("viewpoint (%1, %2) m  camera %3 m")
            .arg(m_controller->viewX(), 0, 'f', 0)
            .arg(m_controller->viewZ(), 0, 'f', 0)
            .arg(m_scene->renderer()->GetActiveCamera()->GetDistance(), 0, 'f', 0);
    if (info.measured) {
        // A measured sea has no wind: the record says what the sea is.
        return tr("%1  measured record %2: %3")
            .arg(where,
                 QString::fromStdString(info.recordTime.empty() ? "of a table" : info.recordTime),
                 QString::fromStdString(info.recordFacts));
    }
    const double direction = m_controller->windDirection();
    return tr("%1  wind %2 m/s toward %3 deg, from %4")
        .arg(where)
        .arg(m_controller->windSpeed(), 0, 'f', 1)
        .arg(core::wrapDegrees(core::radToDeg(direction)), 0, 'f', 0)
        .arg(QString::fromStdString(compassText(direction)));
}

void MainWindow::showViewState() {
    const SeaInfo info = m_controller->info();
    if (info.measured) {
        // The arrow shows where the record's waves go, at the length of a 10 m/s wind's.
        constexpr double kMeasuredArrowSpeed = 10.0;
        m_scene->setWind(kMeasuredArrowSpeed, info.arrowDirection);
        m_scene->setArrowLabel(
            (std::isnan(info.meanDirection) ? "waves (assumed) from " : "mean waves from ") +
            compassText(info.arrowDirection));
    } else {
        m_scene->setWind(m_controller->windSpeed(), m_controller->windDirection());
        m_scene->setArrowLabel("wind from " + compassText(m_controller->windDirection()));
    }
    m_viewLabel->setText(viewReadout());
}

double MainWindow::viewpointStep() const {
    return app::viewpointStep(m_controller->grid());
}

void MainWindow::moveViewpoint(double forward, double right) {
    double position[3];
    double focal[3];
    vtkCamera* camera = m_scene->renderer()->GetActiveCamera();
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    const PlaneStep step = viewpointMove(position, focal, forward, right, viewpointStep());
    m_controller->moveViewpoint(step.dx, step.dz);
    m_scene->followViewpoint(m_controller->viewX(), m_controller->viewZ());
    showViewState();
}

} // namespace seastate::app
