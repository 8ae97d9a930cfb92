// GUI tests of the 3D view (QTest): the window's camera framing, presets and limits (their
// geometry is CameraMathTest's), the status bar's view readout and the wind arrow.
#include "GuiTestMain.h"
#include "ShownWindow.h"

#include <seastate/app/gui/view/CameraMath.h>
#include <seastate/app/gui/view/SeaInteractorStyle.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/MainWindowParts.h>
#include <seastate/core/common/Angles.h>
#include <seastate/vis/scene/FarField.h>

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

using namespace seastate;

namespace {

using core::kPi;

app::CameraPose cameraPose(app::MainWindow& window) {
    vtkCamera* camera = window.scene().renderer()->GetActiveCamera();
    app::CameraPose pose;
    camera->GetPosition(pose.position.data());
    camera->GetFocalPoint(pose.focal.data());
    camera->GetViewUp(pose.viewUp.data());
    return pose;
}

double distanceOf(const app::CameraPose& pose) {
    return std::sqrt(std::pow(pose.position[0] - pose.focal[0], 2) +
                     std::pow(pose.position[1] - pose.focal[1], 2) +
                     std::pow(pose.position[2] - pose.focal[2], 2));
}

// The horizontal unit direction the camera looks along.
std::array<double, 2> lookDirection(const app::CameraPose& pose) {
    const double x = pose.focal[0] - pose.position[0];
    const double z = pose.focal[2] - pose.position[2];
    const double n = std::hypot(x, z);
    return {x / n, z / n};
}

void mouse(QWidget* widget, QEvent::Type type, QPoint at, Qt::MouseButton button,
           Qt::MouseButtons held) {
    QMouseEvent event(type, at, widget->mapToGlobal(at), button, held, Qt::NoModifier);
    QApplication::sendEvent(widget, &event);
}

void wheel(QWidget* widget, int notches) {
    const QPoint centre(widget->width() / 2, widget->height() / 2);
    QWheelEvent event(centre, widget->mapToGlobal(centre), QPoint(), QPoint(0, 120 * notches),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &event);
}

} // namespace

class ViewTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        m_window = test::shownWindow(core::Scenario{}, QSize(1024, 700));
        QVERIFY(m_window);
    }
    void cleanup() { m_window.reset(); }

    void presetsLookWhereTheyAreNamed() {
        const double wind = core::degToRad(60.0);
        const double wx = std::cos(wind);
        const double wz = std::sin(wind);
        const auto top = app::presetPose(app::ViewPreset::Top, 5.0, 7.0, 100.0, wind);
        QCOMPARE(top.position, (std::array<double, 3>{5.0, 100.0, 7.0}));
        // North up whatever the wind (docs/directions.md): +x right, +z down.
        QCOMPARE(top.viewUp, (std::array<double, 3>{0.0, 0.0, -1.0}));
        for (const auto preset : {app::ViewPreset::Oblique, app::ViewPreset::Downwind}) {
            const auto pose = app::presetPose(preset, 5.0, 7.0, 100.0, wind);
            const auto look = lookDirection(pose);
            QVERIFY(std::abs(look[0] - wx) < 1e-12 && std::abs(look[1] - wz) < 1e-12);
            QVERIFY(std::abs(distanceOf(pose) - 100.0) < 1e-9);
        }
        const auto across = app::presetPose(app::ViewPreset::Across, 5.0, 7.0, 100.0, wind);
        const auto look = lookDirection(across);
        // right = (-fz, fx) is the wind.
        QVERIFY(std::abs(-look[1] - wx) < 1e-12 && std::abs(look[0] - wz) < 1e-12);

        // In the window: keys 1 to 4 are the View menu's presets.
        auto* menu = m_window->findChild<QMenu*>("cameraPresetMenu");
        QVERIFY(menu != nullptr);
        QCOMPARE(menu->actions().size(), 4);
        for (int i = 0; i < 4; ++i) {
            QCOMPARE(menu->actions().at(i)->shortcut(), QKeySequence(Qt::Key_1 + i));
        }
        QTest::keyClick(m_window->parts().view, Qt::Key_1);
        app::CameraPose pose = cameraPose(*m_window);
        QVERIFY(app::elevationDeg(pose) > 89.0);
        QTest::keyClick(m_window->parts().view, Qt::Key_3);
        pose = cameraPose(*m_window);
        QVERIFY(std::abs(app::elevationDeg(pose) - app::kDownwindElevationDeg) < 1e-6);
        QVERIFY(lookDirection(pose)[0] > 0.999); // the default wind blows toward +x
        QTest::keyClick(m_window->parts().view, Qt::Key_4);
        pose = cameraPose(*m_window);
        QVERIFY(std::abs(lookDirection(pose)[0]) < 1e-9);
        QTest::keyClick(m_window->parts().view, Qt::Key_2);
        pose = cameraPose(*m_window);
        QVERIFY(std::abs(app::elevationDeg(pose) - app::kObliqueElevationDeg) < 1e-6);
    }

    void resetFramesSeveralPeakWavelengths() {
        QTest::keyClick(m_window->parts().view, Qt::Key_3);
        m_window->actions()->resetCamera()->trigger();
        const double wavelength = m_window->peakWavelength();
        QVERIFY(wavelength > 50.0); // 10 m/s: w_p about 0.86 rad/s
        const app::CameraPose pose = cameraPose(*m_window);
        QVERIFY(std::abs(app::elevationDeg(pose) - app::kObliqueElevationDeg) < 1e-6);
        const double viewHeight =
            2.0 * distanceOf(pose) * std::tan(0.5 * app::kViewAngleDeg * kPi / 180.0);
        QVERIFY2(viewHeight >= 3.0 * wavelength,
                 qPrintable(QString("%1 m for L = %2 m").arg(viewHeight).arg(wavelength)));
        QVERIFY(app::insideLimits(pose, m_window->cameraLimits()));
        QCOMPARE(m_window->parts().framedWavelength, wavelength);
        // R resets sea and camera alike.
        QTest::keyClick(m_window->parts().view, Qt::Key_1);
        QTest::keyClick(m_window->parts().view, Qt::Key_R);
        QVERIFY(std::abs(elevationDeg(cameraPose(*m_window)) - app::kObliqueElevationDeg) < 1e-6);
    }

    void bigSeaChangeReframesButNotDuringADrag() {
        const double before = distanceOf(cameraPose(*m_window));
        const double framed = m_window->parts().framedWavelength;
        QWidget* view = m_window->parts().view;
        const QPoint centre(view->width() / 2, view->height() / 2);
        // Wind 10 -> 20 m/s: the peak wavelength grows 4 times. No new framing while dragging.
        mouse(view, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
        QVERIFY(m_window->parts().interactorStyle->dragging());
        QTest::keyClicks(view, QString(10, '+'));
        QCOMPARE(m_window->controller().windSpeed(), 20.0);
        QCOMPARE(m_window->parts().framedWavelength, framed);
        mouse(view, QEvent::MouseButtonRelease, centre, Qt::LeftButton, Qt::NoButton);
        QTest::keyClick(view, Qt::Key_Plus); // any refresh of the state after the drag
        QVERIFY(m_window->parts().framedWavelength > 2.0 * framed);
        QVERIFY(distanceOf(cameraPose(*m_window)) > 1.5 * before);
        QVERIFY(app::insideLimits(cameraPose(*m_window), m_window->cameraLimits()));
    }

    void dragsAndWheelStayInsideTheLimits() {
        QWidget* view = m_window->parts().view;
        const QPoint centre(view->width() / 2, view->height() / 2);
        const app::CameraPose start = cameraPose(*m_window);
        // Orbit down hard (dragging down lowers the camera toward the horizon and below), up
        // again, pan and zoom by drags: every step must end inside.
        const auto drag = [&](Qt::MouseButton button, QPoint step, int steps) {
            mouse(view, QEvent::MouseButtonPress, centre, button, button);
            QPoint at = centre;
            for (int i = 0; i < steps; ++i) {
                at += step;
                mouse(view, QEvent::MouseMove, at, Qt::NoButton, button);
                QVERIFY(app::insideLimits(cameraPose(*m_window), m_window->cameraLimits()));
            }
            mouse(view, QEvent::MouseButtonRelease, at, button, Qt::NoButton);
        };
        drag(Qt::LeftButton, QPoint(0, 40), 15);
        const app::CameraPose orbited = cameraPose(*m_window);
        QVERIFY(orbited.position != start.position);
        // It went as low as the turntable and the limits allow.
        const double lowest =
            std::max(m_window->cameraLimits().minHeight,
                     distanceOf(orbited) * std::sin(app::kMinElevationDeg * kPi / 180.0));
        QVERIFY(orbited.position[1] - std::max(orbited.focal[1], 0.0) < 1.01 * lowest);
        drag(Qt::LeftButton, QPoint(0, -40), 15);
        drag(Qt::MiddleButton, QPoint(30, -30), 10);
        drag(Qt::RightButton, QPoint(0, 50), 10);
        // A notch zooms by 1.1^(factor / 5): 1.46 here, so 20 notches pass either limit.
        m_window->parts().interactorStyle->SetMouseWheelMotionFactor(20.0);
        for (int i = 0; i < 20; ++i) {
            wheel(view, 1);
            QVERIFY(app::insideLimits(cameraPose(*m_window), m_window->cameraLimits()));
        }
        const double closest = distanceOf(cameraPose(*m_window));
        QVERIFY2(std::abs(closest - m_window->cameraLimits().minDistance) <
                     1e-6 * m_window->cameraLimits().minDistance,
                 qPrintable(QString("%1 m, limit %2 m")
                                .arg(closest)
                                .arg(m_window->cameraLimits().minDistance)));
        for (int i = 0; i < 20; ++i) {
            wheel(view, -1);
            QVERIFY(app::insideLimits(cameraPose(*m_window), m_window->cameraLimits()));
        }
        QVERIFY(distanceOf(cameraPose(*m_window)) > 0.999 * m_window->cameraLimits().maxDistance);
    }

    void leftDragsTurnTheCameraWithoutRoll() {
        // Short and long drags in eight directions: up stays up (roll 0), the elevation stays in
        // [kMinElevationDeg, 90], and two far points of the sea left and right of the view's
        // line stand on one row (the horizon is level).
        QWidget* view = m_window->parts().view;
        const QPoint centre(view->width() / 2, view->height() / 2);
        vtkRenderer* renderer = m_window->scene().renderer();
        const QPoint directions[] = {{1, 0},  {1, 1},   {0, 1},  {-1, 1},
                                     {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
        for (const int length : {3, 250}) {
            for (const QPoint& direction : directions) {
                mouse(view, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
                const QPoint end = centre + direction * length;
                mouse(view, QEvent::MouseMove, end, Qt::NoButton, Qt::LeftButton);
                mouse(view, QEvent::MouseButtonRelease, end, Qt::LeftButton, Qt::NoButton);
                const app::CameraPose pose = cameraPose(*m_window);
                QVERIFY2(std::abs(app::rollDeg(pose)) < 1e-6,
                         qPrintable(QString("roll %1 deg").arg(app::rollDeg(pose))));
                const double elevation = app::elevationDeg(pose);
                QVERIFY2(elevation >= app::kMinElevationDeg - 1e-6 && elevation <= 90.0 + 1e-6,
                         qPrintable(QString("elevation %1 deg").arg(elevation)));
                if (elevation > 89.0) {
                    continue; // straight down there is no horizon
                }
                const auto look = lookDirection(pose);
                double rows[2];
                for (int side = 0; side < 2; ++side) {
                    const double across = side == 0 ? -0.2 : 0.2;
                    renderer->SetWorldPoint(
                        pose.position[0] + 1e5 * (look[0] - across * look[1]), 0.0,
                        pose.position[2] + 1e5 * (look[1] + across * look[0]), 1.0);
                    renderer->WorldToDisplay();
                    rows[side] = renderer->GetDisplayPoint()[1];
                }
                QVERIFY2(std::abs(rows[0] - rows[1]) < 0.5,
                         qPrintable(QString("horizon rows %1 and %2").arg(rows[0]).arg(rows[1])));
            }
        }
    }

    void everyPresetShowsSeaBelowTheHorizon() {
        // For a calm, a strong and a storm wind, from every preset and from the lowest orbit:
        // the rows of the 3D view below the horizon (computed from the camera's elevation and
        // view angle, with a margin of 2 % of the height for the haze) show no bare sky, i.e. no
        // pixel on the sky's gradient from its horizon colour to its zenith colour.
        m_window.reset();
        const vis::FogParams sky;
        const auto isSky = [&sky](QRgb pixel) {
            const double c[3] = {qRed(pixel) / 255.0, qGreen(pixel) / 255.0, qBlue(pixel) / 255.0};
            double along = 0.0;
            double length = 0.0;
            for (int i = 0; i < 3; ++i) {
                along += (c[i] - sky.skyHorizon[i]) * (sky.skyZenith[i] - sky.skyHorizon[i]);
                length += std::pow(sky.skyZenith[i] - sky.skyHorizon[i], 2);
            }
            const double t = std::clamp(along / length, 0.0, 1.0);
            double off = 0.0;
            for (int i = 0; i < 3; ++i) {
                off += std::pow(
                    c[i] - (sky.skyHorizon[i] + t * (sky.skyZenith[i] - sky.skyHorizon[i])), 2);
            }
            return std::sqrt(off) < 0.04;
        };
        for (const double speed : {3.0, 14.0, 30.0}) {
            core::Scenario scenario;
            scenario.wind = {{0.0, speed, 0.0, core::WindChange::Step}};
            auto window = test::shownWindow(scenario, QSize(1024, 700));
            QVERIFY(window);
            // The balance colormap's light blues (the scalar bar's, and the sea's at slightly
            // negative heights, lit) lie on the sky's gradient: the sea is coloured by viridis,
            // which has no colour near it, and the scalar bar is hidden.
            vis::ColoringOptions colouring = window->scene().coloring();
            colouring.colormap = vis::Colormap::Viridis;
            colouring.showScalarBar = false;
            window->applyColoring(colouring);
            auto* view = static_cast<QVTKOpenGLNativeWidget*>(window->parts().view);
            const auto check = [&](const QString& name) {
                window->frame();
                const QImage image = view->grabFramebuffer();
                vtkCamera* camera = window->scene().renderer()->GetActiveCamera();
                const double horizon = app::horizonRow(app::elevationDeg(cameraPose(*window)),
                                                       camera->GetViewAngle(), image.height());
                const int first =
                    std::max(0, static_cast<int>(std::ceil(horizon + 0.02 * image.height())) + 1);
                long bare = 0;
                long checked = 0;

                for (int row = first; row < image.height(); ++row) {
                    for (int column = 0; column < image.width(); ++column) {
                        bare += isSky(image.pixel(column, row)) ? 1 : 0;
                        ++checked;
                    }
                }
                QVERIFY2(checked > 0 && bare <= checked / 1000,
                         qPrintable(QString("%1 m/s, %2: %3 of %4 pixels below the horizon (row "
                                            "%5) are sky")
                                        .arg(speed)
                                        .arg(name)
                                        .arg(bare)
                                        .arg(checked)
                                        .arg(horizon)));
            };
            for (const auto preset : {app::ViewPreset::Top, app::ViewPreset::Oblique,
                                      app::ViewPreset::Downwind, app::ViewPreset::Across}) {
                window->applyViewPreset(preset);
                check(QString("preset %1").arg(static_cast<int>(preset)));
            }
            // As low and as far as the camera goes.
            vtkRenderer* renderer = window->scene().renderer();
            app::CameraPose low = app::orbit(cameraPose(*window), 0.0, -90.0);
            low = app::clampPose(app::zoomToward(low, low.focal.data(), 1e-3),
                                 window->cameraLimits());
            low = app::levelled(low);
            renderer->GetActiveCamera()->SetPosition(low.position.data());
            renderer->GetActiveCamera()->SetFocalPoint(low.focal.data());
            renderer->GetActiveCamera()->SetViewUp(low.viewUp.data());
            check("lowest and farthest");
        }
    }

    void statusBarReadsViewpointDistanceAndWind() {
        auto* label = m_window->findChild<QLabel*>("viewReadout");
        QVERIFY(label != nullptr);
        const double distance = distanceOf(cameraPose(*m_window));
        QCOMPARE(label->text(),
                 QString("viewpoint (0, 0) m  camera %1 m  wind 10.0 m/s toward 0 deg, from 270 "
                         "deg true (W)")
                     .arg(distance, 0, 'f', 0));
        QTest::keyClick(m_window->parts().view, Qt::Key_BracketRight);
        QTest::keyClick(m_window->parts().view, Qt::Key_Minus);
        QTest::keyClick(m_window->parts().view, Qt::Key_W);
        m_window->frame();
        QVERIFY2(label->text().contains("wind 9.0 m/s toward 15 deg"), qPrintable(label->text()));
        QVERIFY2(!label->text().startsWith("viewpoint (0, 0)"), qPrintable(label->text()));
        QCOMPARE(label->text(), m_window->viewReadout());
    }

    void windArrowFollowsTheWind() {
        double direction[3];
        double length = 0.0;
        QVERIFY(m_window->scene().windArrow(direction, length));
        QVERIFY(std::abs(direction[0] - 1.0) < 1e-9 && std::abs(direction[2]) < 1e-9);
        const double slow = length;
        for (int i = 0; i < 6; ++i) {
            QTest::keyClick(m_window->parts().view, Qt::Key_BracketRight); // +90 degrees in all
        }
        QTest::keyClick(m_window->parts().view, Qt::Key_Plus);
        m_window->frame();
        QVERIFY(m_window->scene().windArrow(direction, length));
        QVERIFY(std::abs(direction[0]) < 1e-9 && std::abs(direction[2] - 1.0) < 1e-9);
        QVERIFY(std::abs(direction[1]) < 1e-12);
        QVERIFY(length > slow); // 11 m/s against 10 m/s, at about the same distance
        QVERIFY(m_window->scene().scaleBarLength() > 0.0);
    }

private:
    std::unique_ptr<app::MainWindow> m_window;
};

int main(int argc, char** argv) {
    return seastate::test::runGuiTests<ViewTest>(argc, argv, "seastate-view-tests");
}

#include "ViewTest.moc"
