// The analysis tools in the window. The timeline: the window's steps, slider and charts follow the
// time. The wave gauges: a click on the sea places one. The Directions and Charts docks. What
// SimulationController does without a window (seeks replay the session, the gauges' records and
// their CSV) is SimulationControllerTest's; the timeline's arithmetic is TimelineScaleTest's.
#include "ShownWindow.h"
#include "SmallScenario.h"

#include <seastate/app/gui/docks/ChartsDock.h>
#include <seastate/app/gui/docks/DirectionsDock.h>
#include <seastate/app/gui/docks/GaugeDock.h>
#include <seastate/app/gui/docks/Timeline.h>
#include <seastate/app/gui/docks/TimelineScale.h>
#include <seastate/app/gui/files/ChartSaving.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/MainWindowParts.h>
#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/vis/charts/ChartOverlays.h>
#include <seastate/vis/charts/ChartPicking.h>
#include <seastate/vis/charts/DirectionChart.h>

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QLabel>
#include <QSettings>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QToolTip>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkChartXY.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

using namespace seastate;

namespace {

using core::kPi;

/// |a - b| as an angle, in [0, pi] (rad).
double angleBetween(double a, double b) {
    return std::abs(std::remainder(a - b, 2.0 * kPi));
}

/// The circular mean of the directions (rad) of the points the direction chart's plots of
/// `state` draw, and how many there are.
std::pair<double, int> meanPlottedDirection(const vis::DirectionChart& chart,
                                            vis::ComponentState state) {
    double sx = 0.0;
    double sz = 0.0;
    int n = 0;
    for (int size = 0; size < vis::DirectionChart::kSizeClasses; ++size) {
        vtkTable* table = chart.statePlot(state, size)->GetInput();
        for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row) {
            const double x = table->GetValue(row, 0).ToDouble();
            const double z = -table->GetValue(row, 1).ToDouble(); // drawn with +z down
            const double r = std::hypot(x, z);
            sx += x / r;
            sz += z / r;
            ++n;
        }
    }
    return {std::atan2(sz, sx), n};
}

/// The component of `points` (pixels of a chart's data) farthest from its nearest neighbour: the
/// one a pointer picks most surely.
std::size_t loneliestPoint(const std::vector<std::array<double, 2>>& points) {
    std::size_t best = 0;
    double bestGap = -1.0;
    for (std::size_t c = 0; c < points.size(); ++c) {
        double gap = 1e300;
        for (std::size_t d = 0; d < points.size(); ++d) {
            if (d != c) {
                gap = std::min(
                    gap, std::hypot(points[d][0] - points[c][0], points[d][1] - points[c][1]));
            }
        }
        if (gap > bestGap) {
            bestGap = gap;
            best = c;
        }
    }
    return best;
}

/// The component of `points` nearest `pixel`.
std::size_t nearestTo(const std::vector<std::array<double, 2>>& points,
                      const std::array<double, 2>& pixel) {
    std::size_t best = 0;
    for (std::size_t c = 1; c < points.size(); ++c) {
        if (std::hypot(points[c][0] - pixel[0], points[c][1] - pixel[1]) <
            std::hypot(points[best][0] - pixel[0], points[best][1] - pixel[1])) {
            best = c;
        }
    }
    return best;
}

/// Moves the mouse over the pixel (render window pixels, origin bottom left) of `view`, to the
/// nearest whole widget position; returns the render window pixel the mouse is at.
std::array<double, 2> moveMouseTo(QWidget* view, const std::array<double, 2>& pixel) {
    const qreal ratio = view->devicePixelRatioF();
    const QPoint at(static_cast<int>(std::lround(pixel[0] / ratio)),
                    static_cast<int>(std::lround(view->height() - 1 - pixel[1] / ratio)));
    QMouseEvent move(QEvent::MouseMove, at, view->mapToGlobal(at), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QApplication::sendEvent(view, &move);
    return {at.x() * ratio, (view->height() - 1 - at.y()) * ratio};
}

/// Hovers over the loneliest of `pixels` in `view` and checks that the tooltip names the
/// component nearest the mouse.
bool tooltipNamesTheComponent(QWidget* view, const std::vector<std::array<double, 2>>& pixels,
                              const std::vector<std::uint64_t>& ids) {
    const std::array<double, 2> mouse = moveMouseTo(view, pixels[loneliestPoint(pixels)]);
    const QString named = QStringLiteral("id %1\n").arg(ids[nearestTo(pixels, mouse)]);
    if (!QToolTip::text().contains(named)) {
        qWarning(R"(tooltip "%s" does not name "%s")", qPrintable(QToolTip::text()),
                 qPrintable(named));
        return false;
    }
    return true;
}

core::Scenario steadyWind() {
    core::Scenario scenario;
    scenario.grid.cells = 16;
    scenario.grid.levels = 2;
    scenario.wind = {{0.0, 10.0, 0.0, core::WindChange::Step}};
    return scenario;
}

} // namespace

class AnalysisToolsTest : public QObject {
    Q_OBJECT

private slots:
    void stepsAndSliderMoveTheWindowsTime() {
        QTemporaryDir settings;
        const auto window = test::shownWindow(test::smallScenario(), QSize(1024, 700));
        QVERIFY(window);
        for (int i = 0; i < 10; ++i) {
            window->frame();
        }
        app::Timeline* timeline = window->parts().timeline;
        QAction* pause = window->actions()->pause();
        QVERIFY(!pause->isChecked());

        const double before = window->controller().time();
        QTest::keyClick(window->parts().view, Qt::Key_Period);
        QVERIFY(pause->isChecked()); // a step pauses on its frame
        QCOMPARE(window->controller().time(), before + app::Timeline::kStep);
        window->frame();
        window->frame();
        QCOMPARE(window->controller().time(), before + app::Timeline::kStep);
        QTest::keyClick(window->parts().view, Qt::Key_Comma);
        QTest::keyClick(window->parts().view, Qt::Key_Comma);
        QCOMPARE(window->controller().time(), before - app::Timeline::kStep);

        // The slider reaches the scenario's end and shows the time it is set to; the charts
        // follow: after the ramp (8 to 12 m/s, ending at 0.8 s) the spectrum chart shows the 12 m/s
        // sea's Hs.
        QSlider* slider = timeline->slider();
        QCOMPARE(slider->maximum(),
                 app::TimelineScale(window->controller().time(), window->timelineEnd()).lastTick());
        slider->setValue(60); // 3 s
        QCOMPARE(window->controller().time(), 60 * app::TimelineScale::kTick);
        QCOMPARE(window->controller().windSpeed(), 12.0);
        window->frame();
        QCOMPARE(window->scene().overlays().spectrum().hs,
                 window->controller().info().hsComponents);
        slider->setValue(10); // 0.5 s, in the ramp from 8 to 12 m/s that ends at 0.8 s
        core::SeaSession reference(test::smallScenario());
        reference.advanceTo(0.5);
        QCOMPARE(window->controller().windSpeed(), reference.model().windSpeed());
        QVERIFY(window->controller().windSpeed() < 12.0);
        QCOMPARE(window->scene().overlays().spectrum().hs,
                 window->controller().info().hsComponents);
        QCOMPARE(slider->value(), 10);
    }

    void aClickOnTheSeaPlacesAGaugeThere() {
        const auto window = test::shownWindow(test::smallScenario());
        QVERIFY(window);
        app::GaugeDock* dock = window->gauges();
        QVERIFY(!dock->isVisible());
        // The camera looks at the viewpoint: the view's centre shows the sea near it.
        dock->placeByClick()->setChecked(true);
        QWidget* view = window->parts().view;
        vtkCamera* camera = window->scene().renderer()->GetActiveCamera();
        double before[3];
        camera->GetPosition(before);
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, view->rect().center());
        QCOMPARE(window->controller().gauges().gauges().size(), std::size_t{1});
        QVERIFY(!dock->placeByClick()->isChecked()); // one gauge per click
        QVERIFY(dock->isVisible());
        const core::GaugeRecord& gauge = window->controller().gauges().gauges().front();
        const core::ViewGrid& grid = window->controller().grid();
        QVERIFY(std::abs(gauge.x - window->controller().viewX()) < grid.levelSize(0));
        QVERIFY(std::abs(gauge.z - window->controller().viewZ()) < grid.levelSize(0));
        double after[3];
        camera->GetPosition(after);
        QCOMPARE(after[0], before[0]); // the click did not turn the camera
        for (int i = 0; i < 30; ++i) {
            window->frame();
            QTest::qWait(10);
        }
        dock->refresh();
        QVERIFY(dock->statistics()->text().contains(QStringLiteral("<b>1</b>")));
        QVERIFY(dock->charts().elevationChart()->GetNumberOfPlots() >= 1);

        QTemporaryDir dir;
        const QString path = dir.filePath("gauges.csv");
        QVERIFY(dock->saveRecords(path));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.readAll().contains("t,eta_1,dx_1,dz_1"));
        QVERIFY(!dock->saveRecords(dir.filePath("missing/folder/gauges.csv")));
    }

    void directionsDockShowsAWindTurn() {
        const auto window = test::shownWindow(steadyWind());
        QVERIFY(window);
        app::DirectionsDock* dock = window->directions();
        window->frame();
        // A tab behind the charts: neither fed nor rendered, even when the sea changes.
        QVERIFY(!dock->shown());
        const unsigned long long hidden = dock->chart().generation();
        window->controller().setWind(14.0, 1.0);
        window->controller().advance(0.5);
        window->refreshOverlays();
        window->frame();
        QCOMPARE(dock->chart().generation(), hidden);
        window->controller().setWind(10.0, 0.0);
        window->controller().advance(30.0); // settled again
        dock->raise();
        QTRY_VERIFY(dock->shown());
        window->frame();
        QVERIFY(!dock->chart().data().w.empty());

        const double before = window->controller().windDirection();
        const double after = before + 0.5 * kPi;
        window->controller().setWind(10.0, after);
        window->controller().advance(0.5);
        window->refreshOverlays();
        window->frame();
        const auto [dying, dyingCount] =
            meanPlottedDirection(dock->chart(), vis::ComponentState::Dying);
        const auto [growing, growingCount] =
            meanPlottedDirection(dock->chart(), vis::ComponentState::Growing);
        QVERIFY(dyingCount > 0);
        QVERIFY(growingCount > 0);
        // Dying on the old wind's side, growing on the new one's.
        QVERIFY2(angleBetween(dying, before) < angleBetween(dying, after),
                 qPrintable(QString::number(dying)));
        QVERIFY2(angleBetween(growing, after) < angleBetween(growing, before),
                 qPrintable(QString::number(growing)));
        QCOMPARE(dock->chart().windDirection(), window->controller().windDirection());

        // File > Save chart writes what it shows: a row per component, and its picture.
        const std::vector<app::SavableChart>& savable = window->parts().chartSaving->charts();
        const auto directions = std::find_if(savable.begin(), savable.end(), [](const auto& c) {
            return c.title == QStringLiteral("Directions");
        });
        QVERIFY(directions != savable.end());
        QCOMPARE(directions->table().rows.size(), dock->chart().data().w.size());
        const QImage picture = directions->picture();
        QVERIFY(!picture.isNull());
        QCOMPARE(picture.width(),
                 static_cast<int>(dock->view()->width() * dock->view()->devicePixelRatioF()));
    }

    void chartsBehindAnotherTabAreNotDrawn() {
        // A dock behind another's tab stays "visible" as a widget: the Charts dock must not draw
        // its charts (nor the Gauges dock refresh) while the other tab is in front.
        const auto window = test::shownWindow(test::smallScenario());
        QVERIFY(window);
        app::ChartsDock* charts = window->parts().charts;
        QVERIFY(charts->shown());
        QVERIFY(window->gauges()->addGauge(1.0, 2.0)); // raises the Gauges tab over the charts
        QTest::qWait(50);
        QVERIFY(charts->isVisible()); // what Qt says of the widget ...
        QVERIFY(!charts->shown());    // ... though its tab is behind
        const vis::ChartOverlays& overlays = window->scene().overlays();
        const int drawn = overlays.chartRenders();
        window->controller().setWind(window->controller().windSpeed() + 4.0,
                                     window->controller().windDirection());
        for (int i = 0; i < 5; ++i) {
            window->frame();
        }
        window->refreshOverlays();
        QVERIFY(!charts->renderIfChanged());
        QVERIFY(charts->chartImage(0).isNull());
        QCOMPARE(overlays.chartRenders(), drawn);
        charts->raise(); // the window's next frame draws the changed charts
        QTest::qWait(50);
        QVERIFY(charts->shown());
        window->frame();
        QVERIFY(overlays.chartRenders() > drawn);
    }

    void hoveringOverAComponentNamesIt() {
        const auto window = test::shownWindow(steadyWind());
        QVERIFY(window);
        window->controller().setWind(10.0, 0.5 * kPi); // components of every state
        window->controller().advance(0.5);
        window->refreshOverlays();
        window->frame();

        // The amplitude chart of the Charts dock.
        const vis::ChartOverlays& charts = window->scene().overlays();
        const vis::AmplitudeChartData& shown = charts.amplitudes();
        std::vector<std::array<double, 2>> pixels;
        for (std::size_t c = 0; c < shown.w.size(); ++c) {
            pixels.push_back(
                vis::chartPixel(charts.amplitudeChart(),
                                vis::amplitudeChartX(shown.w[c], shown.dw[c], shown.relative[c]),
                                shown.amplitude[c]));
        }
        auto* chartsView = window->findChild<QWidget*>(QStringLiteral("chartsView"));
        QVERIFY(chartsView != nullptr);
        QVERIFY(tooltipNamesTheComponent(chartsView, pixels, shown.id));
        // Far from every marker: no tooltip.
        moveMouseTo(chartsView, {2.0, 2.0});
        QTRY_VERIFY(!QToolTip::isVisible());

        // The directional chart.
        app::DirectionsDock* dock = window->directions();
        dock->raise();
        QTRY_VERIFY(dock->shown());
        window->frame();
        const vis::AmplitudeChartData& components = dock->chart().data();
        pixels.clear();
        for (std::size_t d = 0; d < components.w.size(); ++d) {
            const std::array<double, 2> p = vis::DirectionChart::position(components, d);
            pixels.push_back(vis::chartPixel(dock->chart().chart(), p[0], p[1]));
        }
        QVERIFY(tooltipNamesTheComponent(dock->view(), pixels, components.id));
    }
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("SeaStateTests");
    QApplication::setApplicationName("seastate-analysis-tools-tests");
    const QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    AnalysisToolsTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "AnalysisToolsTest.moc"
