// How the window's space is shared at 1024x700, 1280x800 and 1920x1080 (DockLayout): the window
// is the size asked for, the side and bottom docks take their proportion of it and leave the 3D
// view most of it, the Directions chart is a square of at least 250 px from 1280x800, the charts'
// legends take at most about a quarter of their chart, and the status bar's view readout is not
// cut off on a buoy record. Each is measured on the shown window.
#include "ShownWindow.h"

#include <seastate/app/gui/docks/ChartsDock.h>
#include <seastate/app/gui/docks/DirectionsDock.h>
#include <seastate/app/gui/docks/DockLayout.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/MainWindowParts.h>
#include <seastate/vis/charts/ChartOverlays.h>
#include <seastate/vis/charts/DirectionChart.h>
#include <seastate/vis/scene/SeaScene.h>

#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QSettings>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>
#include <vtkChartXY.h>
#include <vtkRenderWindow.h>

#include <memory>

using namespace seastate;

namespace {

/// The share of `chart`'s width right of its data: the legend, its padding and the axis border.
double legendShare(vtkChartXY* chart) {
    const vtkRectf size = chart->GetSize();
    const double right = size.GetX() + size.GetWidth();
    return (right - chart->GetPoint2()[0]) / size.GetWidth();
}

void addSizes() {
    QTest::addColumn<QSize>("size");
    for (const QSize size : {QSize(1024, 700), QSize(1280, 800), QSize(1920, 1080)}) {
        QTest::newRow(qPrintable(QString("%1x%2").arg(size.width()).arg(size.height()))) << size;
    }
}

} // namespace

class DockLayoutTest : public QObject {
    Q_OBJECT
private slots:
    void docksShareTheWindowInProportion_data() { addSizes(); }
    void docksShareTheWindowInProportion() {
        QFETCH(QSize, size);
        const auto window = test::shownWindow(core::Scenario{}, size);
        QVERIFY(window);
        QTest::qWait(200); // the default layout is applied once the window has its size
        QCOMPARE(window->size(), size);
        const app::DockSizes wanted = app::dockSizes(size);
        const auto* controls = window->findChild<QDockWidget*>("controlsDock");
        const auto* info = window->findChild<QDockWidget*>("infoDock");
        QVERIFY(controls != nullptr && info != nullptr);
        // Within a few pixels of the rule (the separators), and never the larger part of the
        // window: the 3D view keeps at least 60 % of the width and half the height.
        QVERIFY2(std::abs(controls->width() - wanted.sideWidth) <= 8,
                 qPrintable(QString("side docks %1 px, wanted %2")
                                .arg(controls->width())
                                .arg(wanted.sideWidth)));
        QCOMPARE(info->width(), controls->width());
        // The bottom docks' height includes their tab bar (about 30 px).
        QVERIFY2(window->parts().charts->height() <= wanted.bottomHeight + 8 &&
                     window->parts().charts->height() >= wanted.bottomHeight - 40,
                 qPrintable(QString("charts %1 px, wanted %2")
                                .arg(window->parts().charts->height())
                                .arg(wanted.bottomHeight)));
        QVERIFY2(window->parts().view->width() >= size.width() * 6 / 10,
                 qPrintable(QString("3D view %1 px wide").arg(window->parts().view->width())));
        QVERIFY(window->parts().view->height() >= size.height() / 2);
        // Sea no taller than its share or, in a low window, its rows.
        QVERIFY2(info->height() <=
                     std::max(info->minimumSizeHint().height(), wanted.infoHeight) + 8,
                 qPrintable(QString("Sea dock %1 px high").arg(info->height())));
    }

    void legendsTakeAQuarterOfAChartAtMost_data() { addSizes(); }
    void legendsTakeAQuarterOfAChartAtMost() {
        QFETCH(QSize, size);
        const auto window = test::shownWindow(core::Scenario{}, size);
        QVERIFY(window);
        QTest::qWait(200);
        window->refreshOverlays();
        window->parts().charts->renderWindow()->Render();
        vis::ChartOverlays& charts = window->scene().overlays();
        for (vtkChartXY* chart : {charts.spectrumChart(), charts.amplitudeChart()}) {
            const double share = legendShare(chart);
            QVERIFY2(share > 0.05 && share <= 0.27,
                     qPrintable(QString("legend and border take %1 % of a %2 px chart")
                                    .arg(100.0 * share, 0, 'f', 1)
                                    .arg(chart->GetSize().GetWidth())));
        }
    }

    void directionsChartIsASquareOfAtLeast250px_data() { addSizes(); }
    void directionsChartIsASquareOfAtLeast250px() {
        QFETCH(QSize, size);
        const auto window = test::shownWindow(core::Scenario{}, size);
        QVERIFY(window);
        QTest::qWait(200);
        window->directions()->raise();
        QTest::qWait(300);
        window->frame();
        QTest::qWait(100);
        const vtkRectf plot = window->directions()->chart().chart()->GetSize();
        const float least = size.height() >= 800 ? 250.0F : 200.0F;
        QVERIFY2(plot.GetWidth() == plot.GetHeight() && plot.GetWidth() >= least,
                 qPrintable(QString("plot %1 x %2 px").arg(plot.GetWidth()).arg(plot.GetHeight())));
        QCOMPARE(window->size(), size);
    }

    void statusBarShowsAllOfABuoyRecordsReadout_data() {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1024x700") << QSize(1024, 700);
        QTest::newRow("1280x800") << QSize(1280, 800);
    }
    void statusBarShowsAllOfABuoyRecordsReadout() {
        QFETCH(QSize, size);
        const auto window = test::shownWindow(core::Scenario{}, size);
        QVERIFY(window);
        QTest::qWait(200);
        const QString buoy = QStringLiteral(SEASTATE_SOURCE_DIR "/data/ndbc/41010.data_spec");
        QVERIFY(window->loadBuoySpectrum(buoy, QStringLiteral("2020-06-08 03:50")));
        window->frame();
        QTest::qWait(100);
        const auto* readout = window->statusBar()->findChild<QLabel*>("viewReadout");
        QVERIFY(readout != nullptr);
        QVERIFY(readout->text().contains(QStringLiteral("measured record")));
        const QRect shown = readout->geometry();
        // No other label of the bar drawn over it (the bar lets its widgets overlap when they do
        // not fit).
        for (const QLabel* other : window->statusBar()->findChildren<QLabel*>()) {
            if (other != readout && other->isVisible() && other->width() > 0) {
                QVERIFY2(!other->geometry().intersects(shown),
                         qPrintable(other->text() + " covers the readout " + readout->text()));
            }
        }
        QVERIFY2(shown.width() >= readout->sizeHint().width() &&
                     shown.right() <= window->statusBar()->width(),
                 qPrintable(QString("readout %1 px of %2 wanted, bar %3 px: %4")
                                .arg(shown.width())
                                .arg(readout->sizeHint().width())
                                .arg(window->statusBar()->width())
                                .arg(readout->text())));
    }
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("SeaStateTests");
    QApplication::setApplicationName("seastate-dock-layout-tests");
    const QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    DockLayoutTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "DockLayoutTest.moc"
