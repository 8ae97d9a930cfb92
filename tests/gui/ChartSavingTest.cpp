// Saving charts: every chart as a PNG of what it shows and a CSV of its data, from File > Save
// chart and a right click; the spectrum chart on w, f and T.
#include "ShownWindow.h"

#include <seastate/app/gui/docks/ChartsDock.h>
#include <seastate/app/gui/docks/GaugeDock.h>
#include <seastate/app/gui/files/ChartSaving.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/MainWindowParts.h>
#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/vis/charts/ChartOverlays.h>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QFile>
#include <QImage>
#include <QMenu>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkStringArray.h>

#include <cmath>
#include <memory>

using namespace seastate;

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

core::Scenario smallScenario() {
    core::Scenario scenario;
    scenario.grid.cells = 16;
    scenario.grid.levels = 2;
    scenario.wind = {{0.0, 8.0, 0.0, core::WindChange::Step}};
    return scenario;
}

/// The lines of a CSV file: the comments, the header and the rows split into numbers.
struct Csv {
    QStringList comments;
    QStringList header;
    std::vector<std::vector<double>> rows;
};

Csv readCsv(const QString& path) {
    Csv csv;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return csv;
    }
    for (const QByteArray& line : file.readAll().split('\n')) {
        if (line.isEmpty()) {
            continue;
        }
        if (line.startsWith('#')) {
            csv.comments << QString::fromUtf8(line);
        } else if (csv.header.isEmpty()) {
            csv.header = QString::fromUtf8(line).split(',');
        } else {
            std::vector<double> row;
            for (const QByteArray& cell : line.split(',')) {
                row.push_back(cell == "nan" ? std::nan("") : cell.toDouble());
            }
            csv.rows.push_back(row);
        }
    }
    return csv;
}

/// The index of the chart titled `title` in File > Save chart.
int chartIndex(const app::ChartSaving& saving, const QString& title) {
    for (std::size_t i = 0; i < saving.charts().size(); ++i) {
        if (saving.charts()[i].title == title) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

/// Pixels of `image` darker than mid grey: the curves, ticks and labels drawn on the white chart.
int darkPixels(const QImage& image) {
    int dark = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            dark += qGray(image.pixel(x, y)) < 100 ? 1 : 0;
        }
    }
    return dark;
}

void chooseSpectrumAxis(app::MainWindow& window, const QString& name) {
    for (QAction* action : window.actions()->spectrumAxes()->actions()) {
        if (action->data().toString() == name) {
            action->trigger();
        }
    }
}

void runFrames(app::MainWindow& window, int frames) {
    for (int i = 0; i < frames; ++i) {
        window.frame();
        QTest::qWait(5);
    }
    window.refreshOverlays();
}

/// A window on smallScenario(), shown at 1280x800, after `frames` more frames; null if it never
/// showed.
std::unique_ptr<app::MainWindow> shownWindow(int frames) {
    auto window = test::shownWindow(smallScenario());
    if (window) {
        runFrames(*window, frames);
    }
    return window;
}

} // namespace

class ChartSavingTest : public QObject {
    Q_OBJECT

private slots:
    void everyChartIsInTheSaveChartMenu() {
        app::MainWindow window(smallScenario());
        QStringList titles;
        for (const app::SavableChart& chart : window.parts().chartSaving->charts()) {
            titles << chart.title;
        }
        QCOMPARE(titles, (QStringList{"Spectrum", "Component amplitudes", "Hs history",
                                      "Gauge elevation", "Gauge spectra", "Directions"}));
        QCOMPARE(window.parts().chartSaving->menu()->actions().size(), titles.size());
    }

    void spectrumSavesAsThePictureAndTheNumbersItShows() {
        const auto window = shownWindow(5);
        QVERIFY(window);
        app::ChartSaving& saving = *window->parts().chartSaving;
        const int spectrum = chartIndex(saving, "Spectrum");
        QTemporaryDir dir;

        QVERIFY(saving.save(spectrum, dir.filePath("spectrum.png")));
        const QImage picture(dir.filePath("spectrum.png"));
        const vtkRectf panel = window->scene().overlays().panel(0);
        QCOMPARE(picture.width(), qRound(panel.GetWidth())); // the panel is in device pixels
        QCOMPARE(picture.height(), qRound(panel.GetHeight()));
        QVERIFY2(darkPixels(picture) > 500, "the picture shows the chart's curves and labels");

        QVERIFY(saving.save(spectrum, dir.filePath("spectrum.csv")));
        const Csv csv = readCsv(dir.filePath("spectrum.csv"));
        QCOMPARE(csv.comments.value(0), QStringLiteral("# SeaState chart: Spectrum"));
        QCOMPARE(csv.header.value(0), QStringLiteral("w (rad/s)"));
        QCOMPARE(csv.header.value(1), QStringLiteral("target S (m^2 s/rad)"));
        QCOMPARE(csv.header.last(), QStringLiteral("live S (m^2 s/rad)"));
        const vis::SpectrumChartData& shown = window->scene().overlays().spectrum();
        QCOMPARE(csv.rows.size(), shown.w.size());
        double m0Target = 0.0;
        double m0Live = 0.0;
        for (std::size_t i = 0; i < csv.rows.size(); ++i) {
            // 12 significant digits are written.
            QVERIFY(std::abs(csv.rows[i][0] - shown.w[i]) <= 1e-11 * std::abs(shown.w[i]));
            QVERIFY(std::abs(csv.rows[i][1] - shown.target[i]) <= 1e-11 * shown.target[i]);
            if (i > 0) {
                const double dw = csv.rows[i][0] - csv.rows[i - 1][0];
                m0Target += 0.5 * dw * (csv.rows[i][1] + csv.rows[i - 1][1]);
                m0Live += 0.5 * dw * (csv.rows[i].back() + csv.rows[i - 1].back());
            }
        }
        // The live column is the components' cells: a settled sea carries the target's energy
        // inside the simulated band, which holds (Hs band / Hs full)^2 = (1.338 / 1.367)^2 = 95.8 %
        // of m0 at 8 m/s; the cells' steps sampled at the curve's samples add or lose under 1 %
        // (measured: 98.5 %).
        const double ratio = m0Live / m0Target;
        QVERIFY2(ratio > 0.95 && ratio < 1.01,
                 qPrintable(QString("m0 live %1, target %2").arg(m0Live).arg(m0Target)));
    }

    void spectrumAxisChoiceChangesTheChartAndItsTable() {
        const auto window = shownWindow(3);
        QVERIFY(window);
        app::ChartSaving& saving = *window->parts().chartSaving;
        const int spectrum = chartIndex(saving, "Spectrum");
        const vis::ChartOverlays& overlays = window->scene().overlays();
        const vis::SpectrumChartData& shown = overlays.spectrum();
        QTemporaryDir dir;

        // On a log scale the decade ticks lie on the axis (VTK places them in log10 units).
        window->actions()->spectrumLogScale()->setChecked(true);
        QVERIFY(!window->parts().charts->chartImage(0).isNull()); // lays the axis out
        vtkAxis* yAxis = overlays.spectrumChart()->GetAxis(vtkAxis::LEFT);
        QCOMPARE(yAxis->GetTickPositions()->GetNumberOfTuples(), vtkIdType{5});
        for (vtkIdType i = 0; i < 5; ++i) {
            const double tick = yAxis->GetTickPositions()->GetValue(i);
            QVERIFY(tick >= yAxis->GetMinimum() - 1e-9 && tick <= yAxis->GetMaximum() + 1e-9);
        }
        QCOMPARE(QString(yAxis->GetTickLabels()->GetValue(4).c_str()).isEmpty(), false);
        window->actions()->spectrumLogScale()->setChecked(false);

        chooseSpectrumAxis(*window, "f");
        QCOMPARE(overlays.spectrumAxis(), vis::SpectrumAxis::Frequency);
        QCOMPARE(QString(overlays.spectrumChart()->GetAxis(vtkAxis::BOTTOM)->GetTitle()),
                 QStringLiteral("f (Hz)"));
        QVERIFY(saving.save(spectrum, dir.filePath("f.csv")));
        const Csv f = readCsv(dir.filePath("f.csv"));
        QCOMPARE(f.header.value(1), QStringLiteral("target S (m^2/Hz)"));
        QCOMPARE(f.rows.size(), shown.w.size());
        for (std::size_t i = 0; i < f.rows.size(); ++i) {
            QVERIFY(std::abs(f.rows[i][0] - shown.w[i] / kTwoPi) <= 1e-11 * shown.w[i]);
            QVERIFY(std::abs(f.rows[i][1] - kTwoPi * shown.target[i]) <= 1e-10 * shown.target[i]);
        }

        chooseSpectrumAxis(*window, "period");
        QCOMPARE(QString(overlays.spectrumChart()->GetAxis(vtkAxis::BOTTOM)->GetTitle()),
                 QStringLiteral("T (s)"));
        QVERIFY(saving.save(spectrum, dir.filePath("t.csv")));
        const Csv t = readCsv(dir.filePath("t.csv"));
        QCOMPARE(t.header.value(0), QStringLiteral("T (s)"));
        QVERIFY(t.rows.size() >= shown.w.size() - 1);
        for (std::size_t i = 1; i < t.rows.size(); ++i) {
            QVERIFY(t.rows[i][0] > t.rows[i - 1][0]);
        }
        QVERIFY(t.comments.join(' ').contains("not m0"));
        // The axis ends past the band's longest period, and the peak period is on it.
        const double top = overlays.spectrumChart()->GetAxis(vtkAxis::BOTTOM)->GetMaximum();
        QVERIFY(top >= kTwoPi / shown.bandMin);
        QVERIFY(kTwoPi / shown.peak < top);
        // Only one axis is ticked in the menu.
        int ticked = 0;
        for (QAction* action : window->actions()->spectrumAxes()->actions()) {
            ticked += action->isChecked() ? 1 : 0;
        }
        QCOMPARE(ticked, 1);
    }

    void badNamesAndHiddenChartsAreRefusedAndWriteNothing() {
        const auto window = shownWindow(3);
        QVERIFY(window);
        app::ChartSaving& saving = *window->parts().chartSaving;
        QStringList errors;
        connect(&saving, &app::ChartSaving::failed, this,
                [&errors](const QString&, const QString& text) { errors << text; });
        QTemporaryDir dir;
        QVERIFY(!saving.save(0, dir.filePath("spectrum.txt")));
        QVERIFY(errors.last().contains(".png"));
        QVERIFY(!QFile::exists(dir.filePath("spectrum.txt")));
        QVERIFY(!saving.save(0, dir.filePath("missing/spectrum.csv")));
        QVERIFY(errors.last().contains("could not be written"));
        // A hidden chart has no picture on screen: it is drawn at the default page, and its
        // numbers save as ever.
        window->actions()->spectrumOverlay()->setChecked(false);
        QVERIFY(saving.save(0, dir.filePath("hidden.png")));
        QCOMPARE(QImage(dir.filePath("hidden.png")).size(), app::kDefaultChartPage);
        QVERIFY(!saving.save(3, dir.filePath("gauge.svgz")));
        QVERIFY(errors.last().contains(".svg, .pdf or .eps"));
        QVERIFY(saving.save(0, dir.filePath("hidden.csv")));
        QVERIFY(!readCsv(dir.filePath("hidden.csv")).rows.empty());
        QVERIFY(saving.save(1, dir.filePath("amplitudes.png"))); // still shown
        QVERIFY(saving.save(1, dir.filePath("amplitudes.csv")));
        const Csv amplitudes = readCsv(dir.filePath("amplitudes.csv"));
        const vis::AmplitudeChartData& live = window->scene().overlays().amplitudes();
        QCOMPARE(amplitudes.header.value(0), QStringLiteral("id"));
        QCOMPARE(amplitudes.rows.size(), live.w.size());
        for (std::size_t c = 0; c < live.w.size(); ++c) {
            QCOMPARE(amplitudes.rows[c][0], static_cast<double>(live.id[c]));
            QVERIFY(std::abs(amplitudes.rows[c][4] - live.amplitude[c]) <=
                    1e-11 * live.amplitude[c] + 1e-300);
        }
    }

    void aRightClickOnAChartOffersToSaveThatChart() {
        const auto window = shownWindow(3);
        QVERIFY(window);
        QWidget* view = window->parts().charts->view();
        const vtkRectf panel = window->scene().overlays().panel(1); // amplitudes
        const qreal ratio = view->devicePixelRatioF();
        const QPoint inside(qRound((panel.GetX() + 0.5 * panel.GetWidth()) / ratio),
                            view->height() -
                                qRound((panel.GetY() + 0.5 * panel.GetHeight()) / ratio));
        QStringList offered;
        QTimer::singleShot(200, [&offered] {
            if (auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())) {
                for (QAction* action : menu->actions()) {
                    offered << action->text();
                }
                menu->close();
            }
        });
        emit view->customContextMenuRequested(inside);
        QCOMPARE(offered, QStringList{"Save the Component amplitudes chart..."});
    }

    void gaugeChartsSaveTheirCurves() {
        const auto window = shownWindow(0);
        QVERIFY(window);
        app::GaugeDock* gauges = window->gauges();
        QVERIFY(gauges->addGauge(3.0, -2.0));
        gauges->show();
        gauges->raise();
        for (int i = 0; i < 40; ++i) {
            window->controller().advance(0.1);
            QTest::qWait(2);
        }
        gauges->refresh();
        app::ChartSaving& saving = *window->parts().chartSaving;
        QTemporaryDir dir;
        QVERIFY(saving.save(chartIndex(saving, "Gauge elevation"), dir.filePath("eta.csv")));
        const Csv eta = readCsv(dir.filePath("eta.csv"));
        QCOMPARE(eta.header, (QStringList{"t (s)", "eta_1 (m)"}));
        const core::GaugeRecord& record = window->controller().gauges().gauges().front();
        QCOMPARE(eta.rows.size(), record.t.size());
        for (std::size_t i = 0; i < eta.rows.size(); ++i) {
            QVERIFY(std::abs(eta.rows[i][1] - record.eta[i]) <=
                    1e-11 + 1e-11 * std::abs(record.eta[i]));
        }
        QVERIFY(saving.save(chartIndex(saving, "Gauge elevation"), dir.filePath("eta.png")));
        QVERIFY(darkPixels(QImage(dir.filePath("eta.png"))) > 200);
        QVERIFY(saving.save(chartIndex(saving, "Gauge spectra"), dir.filePath("s.csv")));
        QCOMPARE(readCsv(dir.filePath("s.csv")).header.last(),
                 QStringLiteral("target S (m^2 s/rad)"));
    }

    void gaugeChartsSaveAtAChosenSizeEvenWhenHidden() {
        const auto window = shownWindow(0);
        QVERIFY(window);
        app::GaugeDock* gauges = window->gauges();
        QVERIFY(gauges->addGauge(3.0, -2.0));
        for (int i = 0; i < 80; ++i) {
            window->controller().advance(0.1);
        }
        gauges->hide(); // not on screen: the picture is drawn offscreen all the same
        app::ChartSaving& saving = *window->parts().chartSaving;
        QStringList messages;
        connect(&saving, &app::ChartSaving::saved, this,
                [&messages](const QString& text) { messages << text; });
        const int spectra = chartIndex(saving, "Gauge spectra");
        QVERIFY(saving.pictureAvailable(spectra));
        QTemporaryDir dir;
        QVERIFY(saving.save(spectra, dir.filePath("s.png"), QSize(1200, 800)));
        const QImage big(dir.filePath("s.png"));
        QCOMPARE(big.size(), QSize(1200, 800));
        QVERIFY(darkPixels(big) > 500);
        QVERIFY(messages.last().contains("1200 x 800 pixels"));
        QVERIFY(saving.save(chartIndex(saving, "Gauge elevation"), dir.filePath("e.png"),
                            QSize(400, 300)));
        QCOMPARE(QImage(dir.filePath("e.png")).size(), QSize(400, 300));
        // The main charts draw themselves too, shown or not.
        window->actions()->spectrumOverlay()->setChecked(false);
        QVERIFY(saving.pictureAvailable(0));
    }

    // Every chart, its dock hidden or its tab behind another, saves at a chosen size and as SVG,
    // PDF and EPS drawings holding its own text, and the status bar says so.
    void everyChartSavesAtASizeAndAsADrawingEvenWhenHidden() {
        const auto window = shownWindow(3);
        QVERIFY(window);
        QVERIFY(window->gauges()->addGauge(3.0, -2.0));
        for (int i = 0; i < 60; ++i) {
            window->controller().advance(0.1);
        }
        window->parts().charts->hide(); // the Charts dock hidden, the Directions tab not raised
        window->gauges()->hide();
        QCoreApplication::processEvents();
        app::ChartSaving& saving = *window->parts().chartSaving;
        QStringList messages;
        connect(&saving, &app::ChartSaving::saved, this,
                [&messages](const QString& text) { messages << text; });
        connect(&saving, &app::ChartSaving::failed, this,
                [](const QString&, const QString& text) { qWarning() << text; });
        const std::vector<std::pair<QString, QString>> charts{
            {"Spectrum", "Spectrum"},         {"Component amplitudes", "Component amplitudes"},
            {"Hs history", "Hs (m)"},         {"Gauge elevation", "t (s)"},
            {"Gauge spectra", "target S(w)"}, {"Directions", "Directions"}};
        QCOMPARE(static_cast<std::size_t>(saving.charts().size()), charts.size());
        QTemporaryDir dir;
        for (std::size_t c = 0; c < charts.size(); ++c) {
            const int index = static_cast<int>(c);
            QCOMPARE(saving.charts()[c].title, charts[c].first);
            const QString stem = dir.filePath(QString("chart-%1").arg(index));
            QVERIFY2(saving.save(index, stem + ".png", QSize(640, 480)), qPrintable(stem));
            const QImage picture(stem + ".png");
            QCOMPARE(picture.size(), QSize(640, 480));
            QVERIFY2(darkPixels(picture) > 100, qPrintable(charts[c].first));
            // SVG for every chart; PDF and EPS (slower to write) for the first and the last.
            std::vector<std::pair<QString, QByteArray>> formats{{".svg", "<svg"}};
            if (c == 0 || c + 1 == charts.size()) {
                formats.emplace_back(".pdf", "%PDF-");
                formats.emplace_back(".eps", "%!PS-Adobe");
            }
            for (const auto& [extension, header] : formats) {
                QVERIFY2(saving.save(index, stem + extension, QSize(800, 500)),
                         qPrintable(stem + extension));
                QFile file(stem + extension);
                QVERIFY(file.open(QIODevice::ReadOnly));
                const QByteArray bytes = file.readAll();
                QVERIFY2(bytes.left(400).contains(header), qPrintable(stem + extension));
                QVERIFY(bytes.size() > 2000 && bytes.size() < 20'000'000);
                if (extension != ".pdf") {
                    QVERIFY2(bytes.contains(charts[c].second.toUtf8()),
                             qPrintable(stem + extension + " lacks " + charts[c].second));
                }
                QVERIFY(messages.last().contains(extension.mid(1).toUpper()));
                QVERIFY(messages.last().contains("800 x 500"));
            }
        }
    }
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("SeaStateTests");
    QApplication::setApplicationName("seastate-chart-saving-tests");
    const QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    ChartSavingTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "ChartSavingTest.moc"
