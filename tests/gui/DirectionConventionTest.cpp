// One convention for directions on screen (docs/directions.md): a wind toward 90 deg (+z, south)
// points down in the dial, in the 3D view's top preset and in the Directions chart, each read back
// from what the widget or the renderer put on screen.
#include "ShownWindow.h"

#include <seastate/app/gui/docks/ControlsDock.h>
#include <seastate/app/gui/docks/DirectionsDock.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/MainWindowParts.h>
#include <seastate/core/common/Angles.h>
#include <seastate/vis/charts/ChartPicking.h>
#include <seastate/vis/charts/DirectionChart.h>
#include <seastate/vis/scene/SeaScene.h>

#include <QAction>
#include <QApplication>
#include <QDial>
#include <QSettings>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>
#include <vtkChartXY.h>
#include <vtkPlot.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <cmath>
#include <memory>
#include <string>

using namespace seastate;

class DirectionConventionTest : public QObject {
    Q_OBJECT
private slots:
    void ninetyDegreesPointsDownEverywhere() {
        const auto window = test::shownWindow(core::Scenario{}, QSize(1024, 700));
        QVERIFY(window);
        auto* dial = window->parts().controls->findChild<QDial*>("windDial");
        auto* box = window->parts().controls->findChild<QSpinBox*>("windDirection");
        QVERIFY(dial != nullptr && box != nullptr);
        // The dial: a click right of its centre is 0 deg, one below it 90 deg (QDial's own
        // mapping of a point to a value, as a user's click).
        const QPoint centre(dial->width() / 2, dial->height() / 2);
        QTest::mouseClick(dial, Qt::LeftButton, Qt::NoModifier,
                          centre + QPoint(dial->width() / 2 - 3, 0));
        QCOMPARE(box->value(), 0);
        QTest::mouseClick(dial, Qt::LeftButton, Qt::NoModifier,
                          centre + QPoint(0, dial->height() / 2 - 3));
        QCOMPARE(box->value(), 90);
        QVERIFY(std::abs(window->controller().windDirection() - core::degToRad(90.0)) < 1e-12);
        // Shown the other way round, the wind set elsewhere puts the dial's value where a click
        // below its centre gives.
        window->parts().controls->showWind(10.0, 0.0);
        QCOMPARE(box->value(), 0);
        window->parts().controls->showWind(10.0, 90.0);
        QCOMPARE(box->value(), 90);
        const int shown = dial->value() % 360; // 360 is 0, at the bottom
        QTest::mouseClick(dial, Qt::LeftButton, Qt::NoModifier,
                          centre + QPoint(0, dial->height() / 2 - 3));
        QCOMPARE(dial->value() % 360, shown);
        QCOMPARE(box->value(), 90);

        // The arrow in the top preset: its tip below its tail on screen (display y is up).
        QAction* top = nullptr;
        for (QAction* action : window->actions()->viewPresets()) {
            if (action->text().contains("Top")) {
                top = action;
            }
        }
        QVERIFY(top != nullptr);
        top->trigger();
        window->frame();
        double tail[2];
        double tip[2];
        QVERIFY(window->scene().windArrowOnScreen(tail, tip));
        const double drop = tail[1] - tip[1];
        QVERIFY2(drop > 10.0, qPrintable(QString("tail %1 %2, tip %3 %4")
                                             .arg(tail[0])
                                             .arg(tail[1])
                                             .arg(tip[0])
                                             .arg(tip[1])));
        QVERIFY(std::abs(tip[0] - tail[0]) < 0.05 * drop);

        // The Directions chart: the wind ray ends below the centre.
        app::DirectionsDock* dock = window->directions();
        dock->raise();
        QTRY_VERIFY(dock->shown());
        window->refreshOverlays();
        window->frame();
        dock->renderIfChanged();
        QCOMPARE(dock->chart().windDirection(), window->controller().windDirection());
        vtkChartXY* chart = dock->chart().chart();
        vtkTable* ray = nullptr;
        for (int p = 0; p < chart->GetNumberOfPlots(); ++p) {
            if (std::string(chart->GetPlot(p)->GetLabel()) == "wind") {
                ray = chart->GetPlot(p)->GetInput();
            }
        }
        QVERIFY(ray != nullptr);
        const auto origin = vis::chartPixel(chart, 0.0, 0.0);
        const auto end =
            vis::chartPixel(chart, ray->GetValue(1, 0).ToDouble(), ray->GetValue(1, 1).ToDouble());
        QVERIFY2(origin[1] - end[1] > 10.0,
                 qPrintable(QString("centre %1, end %2").arg(origin[1]).arg(end[1])));
        QVERIFY(std::abs(end[0] - origin[0]) < 1.0);
    }
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("SeaStateTests");
    QApplication::setApplicationName("seastate-direction-convention-tests");
    const QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    DirectionConventionTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "DirectionConventionTest.moc"
