// GUI tests (QTest): the window opens; keys change wind and viewpoint; the amplitude overlay shows
// the model's live amplitudes; a malformed scenario changes nothing; the export writes a valid
// series and cancelling it leaves one; the menus tick the current colouring, and pause and the
// overlays are one state each for the menu, the button and the key; the Charts dock leaves the sea
// visible and renders only when its charts change; Reset layout, the spectrum's log scale, the
// previous wind of a ramp, the gapless effective spectrum and the fixed colour range.
#include "GuiTestMain.h"
#include "PvdEntries.h"
#include "ReplayScenario.h"
#include "ShownWindow.h"

#include <seastate/app/gui/docks/ChartsDock.h>
#include <seastate/app/gui/docks/ControlsDock.h>
#include <seastate/app/gui/docks/DirectionsDock.h>
#include <seastate/app/gui/docks/GaugeDock.h>
#include <seastate/app/gui/docks/InfoPanel.h>
#include <seastate/app/gui/files/ExportDialog.h>
#include <seastate/app/gui/files/ExportJob.h>
#include <seastate/app/gui/files/FileActions.h>
#include <seastate/app/gui/view/CameraMath.h>
#include <seastate/app/gui/view/FramePresenter.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/MainWindowParts.h>
#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/spectra/Dispersion.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/vis/charts/ChartMath.h>
#include <seastate/vis/datasets/SurfaceArrays.h>
#include <seastate/vis/export/ParallelExport.h>

#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>
#include <QXmlStreamReader>
#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkPlot.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>

using namespace seastate;
using test::readPvd;

namespace {

// Every frame of a surface series reads back with points and a Height array.
void checkSeries(const QString& directory, int expectedFrames) {
    const auto entries = readPvd(QDir(directory).filePath("surface.pvd"));
    if (expectedFrames >= 0) {
        QCOMPARE(entries.size(), expectedFrames);
    }
    QVERIFY(!entries.isEmpty());
    for (const auto& [time, name] : entries) {
        const QString path = QDir(directory).filePath(name);
        QVERIFY2(QFile::exists(path), qPrintable(path));
        auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
        reader->SetFileName(path.toStdString().c_str());
        reader->Update();
        QVERIFY(reader->GetOutput()->GetNumberOfPoints() > 0);
        QVERIFY(reader->GetOutput()->GetPointData()->GetArray("Height") != nullptr);
        QVERIFY(time >= 0.0);
    }
    const QStringList leftovers = QDir(directory).entryList({"*.tmp"}, QDir::Files);
    QVERIFY2(leftovers.isEmpty(), qPrintable(leftovers.join(' ')));
}

// The data of the checked entries of a menu (the names of the ticked choices).
QStringList ticked(const QMenu* menu) {
    QStringList names;
    for (const QAction* action : menu->actions()) {
        if (action->isChecked()) {
            names << action->data().toString();
        }
    }
    return names;
}

QString name(vis::ColorField field) {
    return QString::fromStdString(vis::toString(field));
}

QString name(vis::Colormap colormap) {
    return QString::fromStdString(vis::toString(colormap));
}

} // namespace

class MainWindowTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        m_window = test::shownWindow(core::Scenario{}, QSize(1024, 700));
        QVERIFY(m_window);
    }
    void cleanup() { m_window.reset(); }

    void controllerStepsTheSession() {
        // A schedule change between two frames lands at its time, as in a session advanced
        // straight there; a wind edit keeps the viewpoint on its path; the info panel shows the
        // session's diagnostics.
        core::Scenario scenario;
        scenario.grid.cells = 16;
        scenario.grid.levels = 1;
        scenario.wind = {{0.0, 8.0, 0.0, core::WindChange::Step},
                         {1.03, 12.0, 0.0, core::WindChange::Step}};
        scenario.viewpoint.path = {{10.0, 50.0, 0.0}};
        app::SimulationController controller(scenario);
        for (int i = 0; i < 31; ++i) {
            controller.advance(1.0 / 30.0);
        }
        QCOMPARE(controller.windSpeed(), 12.0);
        core::SeaSession reference(scenario);
        reference.advanceTo(controller.time());
        QCOMPARE(controller.model().diagnostics().hs, reference.diagnostics().hs);
        QCOMPARE(controller.model().components().size(), reference.model().components().size());

        controller.setWind(9.0, 0.0);
        for (int i = 0; i < 30; ++i) {
            controller.advance(1.0 / 30.0);
        }
        QVERIFY(!controller.followingSchedule());
        QCOMPARE(controller.windSpeed(), 9.0);
        QCOMPARE(controller.viewX(), scenario.viewpoint.at(controller.time()).x);
        QVERIFY(controller.viewX() > 0.0);
        const core::SeaDiagnostics d = controller.session().seaDiagnostics();
        QCOMPARE(controller.info().hsFull, d.hsFull);
        QCOMPARE(controller.info().tp, d.tp);
        QCOMPARE(controller.info().hsComponents, controller.session().diagnostics().hs);
    }

    void wheelOverTheDocksChangesNothing() {
        // Scrolling over the docks to reach a section must not edit what passes under the
        // pointer, and it scrolls the dock; a control that has focus still takes the wheel.
        const auto wheel = [](QWidget* widget, int notches) {
            const QPointF centre(widget->width() / 2.0, widget->height() / 2.0);
            QWheelEvent event(centre, QPointF(widget->mapToGlobal(centre.toPoint())), QPoint(),
                              QPoint(0, 120 * notches), Qt::NoButton, Qt::NoModifier,
                              Qt::NoScrollPhase, false);
            QApplication::sendEvent(widget, &event);
        };
        const auto state = [](QWidget* widget) -> QString {
            if (auto* box = qobject_cast<QAbstractSpinBox*>(widget)) {
                return box->text();
            }
            if (auto* slider = qobject_cast<QAbstractSlider*>(widget)) {
                return QString::number(slider->value());
            }
            if (auto* combo = qobject_cast<QComboBox*>(widget)) {
                return QString::number(combo->currentIndex());
            }
            return {};
        };
        int controls = 0;
        for (QDockWidget* dock : m_window->findChildren<QDockWidget*>()) {
            for (QWidget* widget : dock->findChildren<QWidget*>()) {
                const QString before = state(widget);
                if (before.isNull() || !widget->isEnabled() ||
                    qobject_cast<QScrollBar*>(widget) != nullptr) {
                    continue;
                }
                ++controls;
                wheel(widget, -3);
                wheel(widget, 2);
                QCOMPARE(state(widget), before);
            }
        }
        QVERIFY(controls >= 8);
        QCOMPARE(m_window->controller().windSpeed(), 10.0);
        // Over the wind speed's box, the wheel scrolls the Controls dock down and back.
        auto* scroll = m_window->parts().controls->findChild<QScrollArea*>();
        QVERIFY(scroll != nullptr);
        QScrollBar* bar = scroll->verticalScrollBar();
        QVERIFY2(bar->maximum() > 0, "the Controls dock has nothing to scroll at this size");
        bar->setValue(0);
        auto* box = m_window->parts().controls->findChild<QDoubleSpinBox*>("windSpeed");
        QVERIFY(box != nullptr);
        const QString speedBefore = state(box);
        wheel(box, -3);
        QVERIFY2(bar->value() > 0, "the wheel did not scroll the Controls dock");
        QCOMPARE(state(box), speedBefore);
        bar->setValue(0);

        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        auto* speed = m_window->parts().controls->findChild<QDoubleSpinBox*>("windSpeed");
        QVERIFY(speed != nullptr);
        speed->setFocus();
        QVERIFY(speed->hasFocus());
        const QString before = state(speed);
        wheel(speed, 1);
        QVERIFY(state(speed) != before);
    }

    void everyControlHasATooltip() {
        // Every button, box, slider, dial and combo box of the docks and the timeline says what it
        // does when the pointer rests on it.
        QStringList missing;
        QList<QWidget*> roots;
        for (QDockWidget* dock : m_window->findChildren<QDockWidget*>()) {
            roots.append(dock);
        }
        for (QToolBar* bar : m_window->findChildren<QToolBar*>()) {
            roots.append(bar);
        }
        int controls = 0;
        for (QWidget* root : roots) {
            for (QWidget* widget : root->findChildren<QWidget*>()) {
                const bool control = qobject_cast<QAbstractButton*>(widget) != nullptr ||
                                     qobject_cast<QAbstractSpinBox*>(widget) != nullptr ||
                                     (qobject_cast<QAbstractSlider*>(widget) != nullptr &&
                                      qobject_cast<QScrollBar*>(widget) == nullptr) ||
                                     qobject_cast<QComboBox*>(widget) != nullptr;
                // The docks' own float and close buttons are Qt's.
                if (!control || widget->objectName().startsWith("qt_")) {
                    continue;
                }
                ++controls;
                if (widget->toolTip().trimmed().isEmpty()) {
                    QString name = widget->objectName();
                    if (auto* button = qobject_cast<QAbstractButton*>(widget)) {
                        name += " '" + button->text() + "'";
                    }
                    missing << QString("%1 %2 in %3")
                                   .arg(widget->metaObject()->className(), name,
                                        root->windowTitle());
                }
            }
        }
        QVERIFY(controls >= 20);
        QVERIFY2(missing.isEmpty(), qPrintable(missing.join("; ")));
    }

    void timelineAndAboutFollowQtConventions() {
        // The play button says what a click does; the step buttons show steps (|< >|), not
        // fast-forward; About names the versions of SeaState, Qt, VTK and OpenGL, and the licence.
        auto* timeline = m_window->findChild<QToolBar*>("timeline");
        QVERIFY(timeline != nullptr);
        QToolButton* play = nullptr;
        QToolButton* back = nullptr;
        QToolButton* forward = nullptr;
        for (QToolButton* button : timeline->findChildren<QToolButton*>()) {
            QAction* action = button->defaultAction();
            if (action == nullptr) {
                continue;
            }
            if (action->text() == tr("&Pause")) {
                play = button;
            } else if (action->text() == tr("Step &back")) {
                back = button;
            } else if (action->text() == tr("Step &forward")) {
                forward = button;
            }
        }
        QVERIFY(play != nullptr && back != nullptr && forward != nullptr);
        QCOMPARE(play->text(), QString("Pause"));
        play->defaultAction()->trigger();
        QCOMPARE(play->text(), QString("Play"));
        play->defaultAction()->trigger();
        QCOMPARE(play->text(), QString("Pause"));
        const auto looksLike = [this](QToolButton* button, QStyle::StandardPixmap pixmap) {
            return button->icon().pixmap(16).toImage() ==
                   m_window->style()->standardIcon(pixmap).pixmap(16).toImage();
        };
        QVERIFY(looksLike(back, QStyle::SP_MediaSkipBackward));
        QVERIFY(looksLike(forward, QStyle::SP_MediaSkipForward));
        QVERIFY(!looksLike(forward, QStyle::SP_MediaSeekForward));
        const QString about = m_window->aboutText();
        for (const QString& part : {QString("SeaState"), QString("Qt ") + qVersion(),
                                    QString("VTK 9."), QString("OpenGL 4."), QString("Licence")}) {
            QVERIFY2(about.contains(part), qPrintable(part + " missing from: " + about));
        }
    }

    void directionsChartIsSquareAndLargeAt1280x800() {
        m_window.reset();
        auto window = test::shownWindow(core::Scenario{}, QSize(1280, 800));
        QVERIFY(window);
        window->directions()->show();
        window->directions()->raise();
        QTest::qWait(300);
        window->frame();
        QTest::qWait(100);
        const vtkRectf plot = window->directions()->chart().chart()->GetSize();
        QVERIFY2(plot.GetWidth() == plot.GetHeight() && plot.GetWidth() >= 250.0F,
                 qPrintable(QString("plot %1 x %2 px").arg(plot.GetWidth()).arg(plot.GetHeight())));
        // Back to the Charts tab, the 3D view gets its height back.
        const int view = window->parts().view->height();
        window->parts().charts->raise();
        QTest::qWait(300);
        QVERIFY(window->parts().view->height() > view);
    }

    void openedScenariosAreInTheRecentMenu() {
        const QString moderate = QString(SEASTATE_SOURCE_DIR) + "/data/scenarios/gale-drops.json";
        const QString calm = QString(SEASTATE_SOURCE_DIR) + "/data/scenarios/calm-to-gale.json";
        QVERIFY(m_window->loadScenario(moderate));
        QVERIFY(m_window->windowTitle().contains("gale-drops.json"));
        QVERIFY(m_window->loadScenario(calm));
        QVERIFY(m_window->loadScenario(moderate)); // once only, first again
        const QStringList recent = app::FileActions::recentScenarios();
        QVERIFY(recent.size() >= 2);
        QCOMPARE(QFileInfo(recent[0]).fileName(), QString("gale-drops.json"));
        QCOMPARE(QFileInfo(recent[1]).fileName(), QString("calm-to-gale.json"));
        QCOMPARE(recent.count(recent[0]), 1);
        auto* menu = m_window->findChild<QMenu*>("recentScenarios");
        QVERIFY(menu != nullptr);
        emit menu->aboutToShow();
        QVERIFY(menu->actions().size() >= 2);
        QVERIFY(menu->actions()[1]->text().contains("calm-to-gale.json"));
        menu->actions()[1]->trigger();
        QVERIFY(m_window->windowTitle().contains("calm-to-gale.json"));
    }

    void windowOpens() {
        QVERIFY(m_window->isVisible());
        QVERIFY(m_window->controller().grid().vertexCount() > 1000);
        QCOMPARE(m_window->parts().controls->windSpeed(), 10.0);
    }

    void keysChangeWindSpeedAndDirection() {
        QTest::keyClick(m_window->parts().view, Qt::Key_Plus);
        QTest::keyClick(m_window->parts().view, Qt::Key_Plus);
        QCOMPARE(m_window->controller().windSpeed(), 12.0);
        QCOMPARE(m_window->parts().controls->windSpeed(), 12.0);
        QTest::keyClick(m_window->parts().view, Qt::Key_Minus);
        QCOMPARE(m_window->controller().windSpeed(), 11.0);
        QCOMPARE(m_window->parts().controls->windSpeed(), 11.0);
        QTest::keyClick(m_window->parts().view, Qt::Key_BracketRight);
        // 15 degrees in radians; the model stores what it was given, wrapped to (-pi, pi].
        QVERIFY(std::abs(m_window->controller().windDirection() - core::degToRad(15.0)) < 1e-12);
        QCOMPARE(m_window->parts().controls->windDirectionDeg(), 15.0);
        QTest::keyClick(m_window->parts().view, Qt::Key_BracketLeft);
        QTest::keyClick(m_window->parts().view, Qt::Key_BracketLeft);
        QVERIFY(std::abs(m_window->controller().windDirection() - core::degToRad(-15.0)) < 1e-12);
        QCOMPARE(m_window->parts().controls->windDirectionDeg(), 345.0);
        QVERIFY(!m_window->controller().followingSchedule());
    }

    void viewpointMovesGridBySnappedSteps() {
        const core::ViewGrid before = m_window->controller().grid();
        const double x0 = m_window->controller().viewX();
        const double z0 = m_window->controller().viewZ();
        for (int i = 0; i < 5; ++i) {
            QTest::keyClick(m_window->parts().view, Qt::Key_W);
        }
        QTest::keyClick(m_window->parts().view, Qt::Key_D);
        const core::ViewGrid& after = m_window->controller().grid();
        const double moved =
            std::hypot(m_window->controller().viewX() - x0, m_window->controller().viewZ() - z0);
        QVERIFY(moved > 4.0 * m_window->viewpointStep());
        QCOMPARE(after.vertexCount(), before.vertexCount());
        // Every level's lattice stays in the world: its vertices' rest positions, and the shift of
        // its lower corner, are whole multiples of the level's snap step 2 d 2^i (to rounding of
        // coordinates of a few hundred metres, 1e-9 m).
        bool shifted = false;
        for (int level = 0; level < after.params().levels; ++level) {
            const double snap = 2.0 * after.levelSpacing(level);
            double minBefore = 1e300;
            double minAfter = 1e300;
            for (std::size_t v = 0; v < after.vertexCount(); ++v) {
                if (after.vertexLevel()[v] == level) {
                    minAfter = std::min(minAfter, after.restX()[v]);
                    const double cells = after.restX()[v] / after.levelSpacing(level);
                    QVERIFY(std::abs(cells - std::round(cells)) < 1e-9);
                }
                if (before.vertexLevel()[v] == level) {
                    minBefore = std::min(minBefore, before.restX()[v]);
                }
            }
            const double steps = (minAfter - minBefore) / snap;
            QVERIFY2(std::abs(steps - std::round(steps)) < 1e-9,
                     qPrintable(QString::number(steps)));
            shifted = shifted || std::round(steps) != 0.0;
        }
        QVERIFY(shifted);
    }

    void amplitudeOverlayFollowsModel() {
        m_window->setAmplitudeOverlay(true);
        for (int i = 0; i < 5; ++i) {
            QTest::keyClick(m_window->parts().view, Qt::Key_Plus); // 10 -> 15 m/s
        }
        for (int i = 0; i < 3; ++i) {
            m_window->frame();
        }
        m_window->refreshOverlays(); // frames refresh the charts only a few times a second
        const auto& components = m_window->controller().model().components();
        const std::vector<double> plotted = m_window->scene().overlays().plottedAmplitudes();
        QCOMPARE(plotted.size(), components.size());
        int growing = 0;
        for (std::size_t c = 0; c < components.size(); ++c) {
            // The chart holds the model's doubles unchanged.
            QCOMPARE(plotted[c], components[c].wave.amplitude);
            QCOMPARE(m_window->scene().overlays().amplitudes().target[c], components[c].target);
            growing += components[c].wave.amplitude < components[c].target ? 1 : 0;
        }
        QVERIFY(growing > 0); // 15 m/s feeds longer waves that start at 0
    }

    void malformedScenarioChangesNothing() {
        QTemporaryDir dir;
        const QString path = dir.filePath("bad.json");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"seed": 3, "wind": [{"time": 0, "speed": "fast"}]})");
        file.close();
        const core::Scenario before = m_window->controller().scenario();
        const std::size_t components = m_window->controller().model().components().size();
        const double speed = m_window->controller().windSpeed();
        QVERIFY(!m_window->loadScenario(path));
        QVERIFY(m_window->lastError().contains("speed"));
        auto* box = m_window->findChild<QMessageBox*>("errorMessage");
        QVERIFY(box != nullptr);
        QVERIFY(box->isVisible());
        box->close();
        QCOMPARE(m_window->controller().scenario().sea.seed, before.sea.seed);
        QCOMPARE(m_window->controller().windSpeed(), speed);
        QCOMPARE(m_window->controller().model().components().size(), components);
        QVERIFY(!m_window->loadScenario(dir.filePath("missing.json")));
        QCOMPARE(m_window->controller().windSpeed(), speed);
    }

    void buoySpectrumBecomesTheSea() {
        const QString buoy = QStringLiteral(SEASTATE_SOURCE_DIR "/data/ndbc/41010.data_spec");
        QVERIFY(m_window->loadBuoySpectrum(buoy, QStringLiteral("2020-06-08 03:50")));
        const core::Scenario& scenario = m_window->controller().scenario();
        QVERIFY(scenario.sea.spectrum == core::SpectrumModel::Measured);
        QCOMPARE(QString::fromStdString(scenario.wind.front().record),
                 QStringLiteral("2020-06-08 03:50"));
        // 46 bins over the full circle of 2 x 16 directions, less the cells of the bins without
        // energy (1152 for this record, as `seastate summary --spectrum-file` reports).
        QCOMPARE(m_window->controller().model().components().size(), std::size_t{1152});
        QVERIFY(m_window->windowTitle().contains(QStringLiteral("41010.data_spec")));
        // A file that is not a buoy spectrum changes nothing and says why.
        QTemporaryDir dir;
        QFile text(dir.filePath("notes.txt"));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.write("not a spectrum\n");
        text.close();
        QVERIFY(!m_window->loadBuoySpectrum(text.fileName(), QString()));
        QVERIFY(m_window->lastError().contains(QStringLiteral("NDBC")));
        if (auto* box = m_window->findChild<QMessageBox*>("errorMessage")) {
            box->close();
        }
        QCOMPARE(m_window->controller().model().components().size(), std::size_t{1152});
    }

    void theGridFollowsTheSeaOnTheTimeline() {
        QVERIFY(m_window->loadScenario(
            QStringLiteral(SEASTATE_SOURCE_DIR "/data/scenarios/calm-to-gale.json")));
        const double calm = m_window->controller().grid().spacing();
        // The timeline's seek: forward by stepping, then back by replaying, the same grid.
        m_window->controller().seek(80.0);
        m_window->frame();
        const double gale = m_window->controller().grid().spacing();
        const app::SeaInfo info = m_window->controller().info();
        QVERIFY2(
            info.gridSide >= 2.0 * info.peakWavelength,
            qPrintable(QString("%1 m, peak %2 m").arg(info.gridSide).arg(info.peakWavelength)));
        QVERIFY(gale > 4.0 * calm);
        const QString row = m_window->parts().infoPanel->rowText("grid");
        QVERIFY2(row.contains("peak wavelengths") && !row.contains("less than"), qPrintable(row));
        m_window->controller().seek(20.0);
        m_window->controller().seek(80.0);
        QCOMPARE(m_window->controller().grid().spacing(), gale);
        // A spacing given by hand is kept, and a grid too small for the sea is warned about.
        core::Scenario fixed = m_window->controller().scenario();
        fixed.grid.spacing = 0.2;
        m_window->controller().load(fixed);
        m_window->controller().seek(80.0);
        m_window->parts().infoPanel->showInfo(m_window->controller().info(), 0.0, 0.0);
        QCOMPARE(m_window->controller().grid().spacing(), 0.2);
        QVERIFY2(
            m_window->parts().infoPanel->rowText("grid").contains("less than two peak wavelengths"),
            qPrintable(m_window->parts().infoPanel->rowText("grid")));
    }

    void aMeasuredSeaShowsTheRecordNotAWind() {
        const QString buoy = QStringLiteral(SEASTATE_SOURCE_DIR "/data/ndbc/41010.data_spec");
        QVERIFY(m_window->loadBuoySpectrum(buoy, QStringLiteral("2020-06-08 03:50")));
        m_window->frame();
        // The wind controls say the sea comes from a record, and are off.
        auto* speed = m_window->parts().controls->findChild<QDoubleSpinBox*>("windSpeed");
        QVERIFY(speed != nullptr && !speed->isEnabled());
        auto* source = m_window->parts().controls->findChild<QLabel*>("windSource");
        QVERIFY(source != nullptr && source->isVisible());
        QVERIFY2(source->text().contains("buoy record"), qPrintable(source->text()));
        QVERIFY2(source->text().contains("from 159 deg true (SSE)"), qPrintable(source->text()));
        auto* beaufort = m_window->parts().controls->findChild<QLabel*>("beaufort");
        QVERIFY2(!beaufort->text().contains(QStringLiteral("5")), qPrintable(beaufort->text()));
        // The status bar, the Sea dock and the spectrum's band come from the record.
        auto* readout = m_window->findChild<QLabel*>("viewReadout");
        QVERIFY2(readout->text().contains("measured record 2020-06-08 03:50: Hs 1.12 m"),
                 qPrintable(readout->text()));
        QVERIFY2(!readout->text().contains("m/s"), qPrintable(readout->text()));
        const QString direction = m_window->parts().infoPanel->rowText("direction");
        QVERIFY2(direction.contains("from 159 deg true (SSE)"), qPrintable(direction));
        const auto& record = *m_window->controller().model().currentSea().measured;
        QCOMPARE(m_window->controller().spectrumChart().bandMin, record.bins.front().wLow);
        QCOMPARE(m_window->controller().spectrumChart().bandMax, record.bins.back().wHigh);
        // The arrow points along the record's mean direction and names its bearing.
        double arrow[3];
        double length = 0.0;
        QVERIFY(m_window->scene().windArrow(arrow, length));
        const double mean = record.meanDirection();
        QVERIFY(std::abs(arrow[0] - std::cos(mean)) < 1e-9);
        QVERIFY(std::abs(arrow[2] - std::sin(mean)) < 1e-9);
        QCOMPARE(QString::fromStdString(m_window->scene().arrowLabel()),
                 QStringLiteral("mean waves from 159 deg true (SSE)"));
        // The disabled direction box shows where the mean waves go.
        auto* toward = m_window->parts().controls->findChild<QSpinBox*>("windDirection");
        QCOMPARE(toward->value(),
                 static_cast<int>(std::lround(std::fmod(core::radToDeg(mean) + 360.0, 360.0))));
        // A wind key changes nothing and says why.
        const double before = m_window->controller().windSpeed();
        QTest::keyClick(m_window->parts().view, Qt::Key_Plus);
        QCOMPARE(m_window->controller().windSpeed(), before);
        QVERIFY(m_window->controller().followingSchedule());
        QVERIFY2(m_window->statusBar()->currentMessage().contains("measured record"),
                 qPrintable(m_window->statusBar()->currentMessage()));
        // A file without directional data says what was assumed, in the Sea dock and the arrow.
        QVERIFY(m_window->loadBuoySpectrum(
            QStringLiteral(SEASTATE_SOURCE_DIR "/data/ndbc/44004w2000.txt"), QString()));
        m_window->frame();
        m_window->parts().infoPanel->showInfo(m_window->controller().info(), 0.0, 0.0);
        const QString assumed = m_window->parts().infoPanel->rowText("direction");
        QVERIFY2(assumed.contains("44004w2000.txt has no directional data: ITTC cos^2 spreading "
                                  "assumed around toward 0 deg, from 270 deg true (W)"),
                 qPrintable(assumed));
        QVERIFY2(m_window->scene().arrowLabel().rfind("waves (assumed) from 270 deg true", 0) == 0,
                 m_window->scene().arrowLabel().c_str());
        // Back to a wind sea, the controls are on again.
        core::Scenario wind;
        m_window->controller().load(wind);
        m_window->frame();
        m_window->refreshOverlays();
        QTest::keyClick(m_window->parts().view, Qt::Key_Plus);
        QCOMPARE(m_window->controller().windSpeed(), 11.0);
        QVERIFY(speed->isEnabled());
        QVERIFY(!source->isVisible());
    }

    void exportDialogWarnsOfAGridSmallerThanTheSea() {
        // A gale (25 m/s: a peak wavelength of about 370 m) on a 16-cell, 2-level grid.
        core::Scenario gale;
        gale.wind = {{0.0, 25.0, 0.0, core::WindChange::Step}};
        gale.grid = core::GridSettings{16, 2, 0.0};
        QTemporaryDir dir;
        app::ExportDialog dialog(gale, dir.filePath("out"));
        QVERIFY(dialog.framesText().contains(QStringLiteral("less than two peak wavelengths")));
        dialog.setGrid(512, 6, 0.0);
        QVERIFY(!dialog.framesText().contains(QStringLiteral("peak wavelengths")));
        QVERIFY(dialog.framesText().contains(QStringLiteral("MB on disk")));
        // A calm that becomes a gale: the grid that follows the sea is large enough, a fixed one
        // (one spacing, made for the calm) is not.
        core::Scenario rising;
        rising.wind = {{0.0, 3.0, 0.0, core::WindChange::Step},
                       {60.0, 20.0, 0.0, core::WindChange::Ramp}};
        app::ExportDialog growing(rising, dir.filePath("out2"));
        growing.setWindow(0.0, 100.0);
        QVERIFY2(!growing.framesText().contains(QStringLiteral("peak wavelengths")),
                 qPrintable(growing.framesText()));
        growing.setFixedGrid(true);
        QVERIFY2(growing.framesText().contains(QStringLiteral("less than two peak wavelengths")),
                 qPrintable(growing.framesText()));
    }

    void seaSettingsReachTheModel() {
        // Spectrum, fetch, spreading and its s, depth, gravity and seed typed into the dock
        // become the sea when Apply is pressed; a TMA sea in deep water is refused with a
        // message and the sea is kept.
        core::Scenario wanted = m_window->controller().scenario();
        wanted.sea.spectrum = core::SpectrumModel::Tma;
        wanted.sea.fetch = 40000.0;
        wanted.sea.spreading.model = core::SpreadingModel::Cos2s;
        wanted.sea.spreading.s = 25.0;
        wanted.sea.depth = 30.0;
        wanted.sea.gravity = 9.81;
        wanted.sea.seed = 42;
        app::ControlsDock* dock = m_window->parts().controls;
        dock->showSeaSettings(wanted);
        auto* apply = dock->findChild<QPushButton*>("applySea");
        QVERIFY(apply != nullptr);
        apply->click();
        QVERIFY2(m_window->lastError().isEmpty(), qPrintable(m_window->lastError()));
        const core::SeaParams& sea = m_window->controller().session().scenario().sea;
        QVERIFY(sea.spectrum == core::SpectrumModel::Tma);
        QCOMPARE(sea.fetch, 40000.0);
        QVERIFY(sea.spreading.model == core::SpreadingModel::Cos2s);
        QCOMPARE(sea.spreading.s, 25.0);
        QCOMPARE(sea.depth, 30.0);
        QCOMPARE(sea.gravity, 9.81);
        QCOMPARE(sea.seed, std::uint64_t{42});
        QCOMPARE(m_window->controller().model().currentSea().depth, 30.0);

        wanted.sea.depth = core::kDeepWater; // shown as "deep water"
        dock->showSeaSettings(wanted);
        QVERIFY(std::isinf(dock->seaSettings(wanted).sea.depth));
        apply->click();
        QVERIFY(m_window->lastError().contains(QStringLiteral("depth")));
        if (auto* box = m_window->findChild<QMessageBox*>("errorMessage")) {
            box->close();
        }
        QCOMPARE(m_window->controller().session().scenario().sea.depth, 30.0);
    }

    void exportDialogRefusesBadValues() {
        QTemporaryDir dir;
        app::ExportDialog dialog(core::Scenario{}, dir.filePath("out"));
        QVERIFY(dialog.validationError().isEmpty());
        dialog.setWindow(2.05, 2.09); // no frame at 10 frames/s
        QVERIFY(dialog.validationError().contains(QStringLiteral("No frame")));
        dialog.setWindow(0.0, 2.0);
        QCOMPARE(app::exportFrames(dialog.request()).frames, 21.0);
        dialog.setEvery(4); // t = 0, 0.4, ..., 2.0
        QCOMPARE(app::exportFrames(dialog.request()).frames, 6.0);
        QVERIFY(dialog.framesText().contains(QStringLiteral("MB on disk")));
        QVERIFY(!dialog.framesText().contains(QStringLiteral("peak wavelengths")));
        dialog.setFps(0.0);
        QVERIFY(!dialog.validationError().isEmpty());
        dialog.setFps(10.0);
        dialog.setGrid(9, 2, 0.0); // an odd cell count
        QVERIFY(dialog.validationError().contains(QStringLiteral("grid.cells")));
        dialog.setGrid(32, 2, 0.5);
        QVERIFY(dialog.validationError().isEmpty());
        QCOMPARE(dialog.request().grid->cells, 32);
        QCOMPARE(dialog.request().grid->spacing, 0.5);
        QFile blocker(dir.filePath("full/file.txt"));
        QDir().mkpath(dir.filePath("full"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        dialog.setDirectory(dir.filePath("full"));
        QVERIFY(!dialog.validationError().isEmpty()); // not empty and no "replace"
        dialog.setForce(true);
        QVERIFY(dialog.validationError().isEmpty());
    }

    void viewpointKeysStepByTheGridsStep() {
        // The move itself is CameraMath's viewpointMove (CameraMathTest).
        QCOMPARE(m_window->viewpointStep(), app::viewpointStep(m_window->controller().grid()));
    }

    void colourMenusTickTheCurrentChoice() {
        const auto* fields = m_window->findChild<QMenu*>("colourFieldMenu");
        const auto* maps = m_window->findChild<QMenu*>("colourmapMenu");
        QVERIFY(fields != nullptr && maps != nullptr);
        const vis::ColoringOptions shown = m_window->scene().coloring();
        QCOMPARE(ticked(fields), QStringList{name(shown.field)});
        QCOMPARE(ticked(maps), QStringList{name(shown.colormap)});
        // A menu choice: that field, its default colormap, both ticked alone.
        for (QAction* action : fields->actions()) {
            if (action->data().toString() == name(vis::ColorField::Jacobian)) {
                action->trigger();
            }
        }
        QVERIFY(m_window->scene().coloring().field == vis::ColorField::Jacobian);
        QCOMPARE(ticked(fields), QStringList{name(vis::ColorField::Jacobian)});
        QCOMPARE(ticked(maps), QStringList{name(vis::defaultColormap(vis::ColorField::Jacobian))});
        // A choice made elsewhere (the controls dock applies its combo boxes so) moves the ticks.
        vis::ColoringOptions options = m_window->scene().coloring();
        options.field = vis::ColorField::Slope;
        options.colormap = vis::Colormap::Viridis;
        m_window->applyColoring(options);
        QCOMPARE(ticked(fields), QStringList{name(vis::ColorField::Slope)});
        QCOMPARE(ticked(maps), QStringList{name(vis::Colormap::Viridis)});
    }

    void pauseActionButtonAndKeyAreOneState() {
        QAction* pause = m_window->actions()->pause();
        auto* button = m_window->parts().controls->findChild<QPushButton*>("playButton");
        const auto* simulation = m_window->findChild<QMenu*>("simulationMenu");
        QVERIFY(button != nullptr && simulation != nullptr);
        QVERIFY(simulation->actions().contains(pause)); // the menu shows this action's shortcut
        QCOMPARE(pause->shortcut(), QKeySequence(Qt::Key_Space));
        const auto expectPaused = [&](bool paused) {
            QCOMPARE(pause->isChecked(), paused);
            QCOMPARE(m_window->controller().paused(), paused);
            QCOMPARE(button->isChecked(), !paused);
            QCOMPARE(button->text(), paused ? QString("Play") : QString("Pause"));
        };
        expectPaused(false);
        QTest::keyClick(m_window->parts().view, Qt::Key_Space); // one toggle, not two
        expectPaused(true);
        QTest::mouseClick(button, Qt::LeftButton);
        expectPaused(false);
        pause->trigger();
        expectPaused(true);
        QTest::mouseClick(button, Qt::LeftButton);
        expectPaused(false);
        // Time moves only while playing.
        const double before = m_window->controller().time();
        QTest::keyClick(m_window->parts().view, Qt::Key_Space);
        QTest::qWait(50);
        m_window->frame();
        QCOMPARE(m_window->controller().time(), before + 0.0);
    }

    void overlaysActionAndKeyAreOneState() {
        QAction* overlays = m_window->actions()->overlays();
        QCOMPARE(overlays->shortcut(), QKeySequence(Qt::Key_F));
        const vis::ChartOverlays& charts = m_window->scene().overlays();
        QVERIFY(overlays->isChecked() && charts.spectrumVisible() && charts.amplitudesVisible());
        QTest::keyClick(m_window->parts().view, Qt::Key_F);
        QVERIFY(!overlays->isChecked() && !charts.spectrumVisible() && !charts.amplitudesVisible());
        QVERIFY(!m_window->actions()->spectrumOverlay()->isChecked());
        m_window->actions()->spectrumOverlay()->trigger(); // one chart back: the overlays show
        QVERIFY(overlays->isChecked() && charts.spectrumVisible() && !charts.amplitudesVisible());
        overlays->trigger();
        QVERIFY(!charts.spectrumVisible() && !charts.amplitudesVisible());
        QTest::keyClick(m_window->parts().view, Qt::Key_F);
        QVERIFY(overlays->isChecked() && charts.spectrumVisible() && charts.amplitudesVisible());
    }

    void chartsDockLeavesTheSeaVisible() {
        app::ChartsDock* dock = m_window->parts().charts;
        QVERIFY(dock != nullptr && dock->isVisible());
        QCOMPARE(m_window->dockWidgetArea(dock), Qt::BottomDockWidgetArea);
        const QRect sea(m_window->parts().view->mapTo(m_window.get(), QPoint(0, 0)),
                        m_window->parts().view->size());
        const QRect charts(dock->mapTo(m_window.get(), QPoint(0, 0)), dock->size());
        QVERIFY2(!sea.intersects(charts), "the charts cover the 3D view");
        QVERIFY(sea.height() > m_window->height() / 2);
        // The 3D view's window holds the sea's renderer (and the orientation triad's), none of
        // the charts': they have their own window.
        vtkRendererCollection* renderers = m_window->parts().view->renderWindow()->GetRenderers();
        QVERIFY(renderers->IsItemPresent(m_window->scene().renderer()) != 0);
        for (vtkRenderer* chart : m_window->scene().overlays().renderers()) {
            QCOMPARE(renderers->IsItemPresent(chart), 0);
        }
        QCOMPARE(dock->renderWindow()->GetNumberOfLayers(), 3);
        // Rendered when the charts change, not in every frame.
        app::FramePresenter& presenter = *m_window->parts().presenter;
        presenter.renderCharts();
        QVERIFY(!presenter.renderCharts());
        m_window->frame();
        QVERIFY(!presenter.renderCharts());
        m_window->controller().setWind(15.0, 0.0);
        m_window->refreshOverlays();
        QVERIFY(presenter.renderCharts());
        QVERIFY(!presenter.renderCharts());
        QTest::keyClick(m_window->parts().view, Qt::Key_F);
        QVERIFY(!dock->isVisible());
        QTest::keyClick(m_window->parts().view, Qt::Key_F);
        QVERIFY(dock->isVisible());
    }

    void resetLayoutRestoresTheDocks() {
        app::ChartsDock* dock = m_window->parts().charts;
        auto* info = m_window->parts().infoPanel;
        m_window->addDockWidget(Qt::TopDockWidgetArea, dock);
        info->setFloating(true);
        info->hide();
        QCoreApplication::processEvents();
        QCOMPARE(m_window->dockWidgetArea(dock), Qt::TopDockWidgetArea);
        QAction* reset = m_window->actions()->resetLayout();
        bool inMenu = false;
        for (QMenu* menu : m_window->menuBar()->findChildren<QMenu*>()) {
            inMenu = inMenu || menu->actions().contains(reset);
        }
        QVERIFY(inMenu);
        reset->trigger();
        QCoreApplication::processEvents();
        QCOMPARE(m_window->dockWidgetArea(dock), Qt::BottomDockWidgetArea);
        QVERIFY(!dock->isFloating() && dock->isVisible());
        QVERIFY(!info->isFloating() && info->isVisible());
        QCOMPARE(m_window->dockWidgetArea(info), Qt::LeftDockWidgetArea);
        QTRY_VERIFY(dock->height() >= m_window->height() / 4 &&
                    dock->height() <= m_window->height() / 2);
    }

    void spectrumLogScaleToggles() {
        QAction* log = m_window->actions()->spectrumLogScale();
        QVERIFY(log->isCheckable() && !log->isChecked());
        vis::ChartOverlays& charts = m_window->scene().overlays();
        log->trigger();
        QVERIFY(charts.spectrumLogScale());
        QVERIFY(charts.spectrumChart()->GetAxis(vtkAxis::LEFT)->GetLogScale());
        m_window->refreshOverlays();
        m_window->frame();
        vtkTable* curves = charts.spectrumChart()->GetPlot(2)->GetInput();
        for (vtkIdType r = 0; r < curves->GetNumberOfRows(); ++r) {
            QVERIFY(curves->GetValue(r, 1).ToDouble() > 0.0); // zeros lifted onto the axis
        }
        log->trigger();
        QVERIFY(!charts.spectrumLogScale());
    }

    void previousWindIsTheWindBeforeTheRamp() {
        // A ramp of 0.1 m/s edits 0.3 s apart (one run): the dashed curve is S(w) of the wind
        // before the ramp, not of one of its edits.
        core::Scenario scenario;
        scenario.grid.cells = 16;
        scenario.grid.levels = 1;
        scenario.wind = {{0.0, 8.0, 0.0, core::WindChange::Step}};
        app::SimulationController controller(scenario);
        for (int i = 0; i < 60; ++i) {
            controller.advance(1.0 / 30.0);
        }
        QVERIFY(controller.spectrumChart().previous.empty()); // settled: no previous wind
        for (int edit = 1; edit <= 12; ++edit) {
            controller.setWind(8.0 + 0.1 * edit, 0.0);
            for (int i = 0; i < 9; ++i) {
                controller.advance(1.0 / 30.0);
            }
        }
        QCOMPARE(controller.windSpeed(), 8.0 + 0.1 * 12);
        const vis::SpectrumChartData data = controller.spectrumChart();
        QCOMPARE(data.previous.size(), data.w.size());
        core::SeaParams before = controller.model().currentSea();
        before.windSpeed = 8.0;
        const auto spectrum = core::makeSpectrum(before.spectrumParams());
        for (std::size_t i = 0; i < data.w.size(); ++i) {
            QCOMPARE(data.previous[i], spectrum->density(data.w[i]));
        }
        // A second run while the sea still answers the first: the change now runs from the wind
        // at this run's first edit (9.2 m/s), not from the last settled one (8 m/s).
        for (int i = 0; i < 60; ++i) {
            controller.advance(1.0 / 30.0);
        }
        QVERIFY(!controller.model().diagnostics().settled);
        for (int edit = 1; edit <= 5; ++edit) {
            controller.setWind(9.2 + 0.1 * edit, 0.0);
            controller.advance(0.2);
        }
        const vis::SpectrumChartData second = controller.spectrumChart();
        QCOMPARE(second.previous.size(), second.w.size());
        before.windSpeed = 9.2;
        const auto fromSpectrum = core::makeSpectrum(before.spectrumParams());
        for (std::size_t i = 0; i < second.w.size(); ++i) {
            QCOMPARE(second.previous[i], fromSpectrum->density(second.w[i]));
        }
    }

    void effectiveSpectrumHasNoGapsDuringAChange() {
        // 10 -> 15 m/s: kept cells of the old grid and new cells of the new one; drawn each with
        // its width, the live spectrum covers the live cells' whole range without gaps.
        for (int i = 0; i < 5; ++i) {
            QTest::keyClick(m_window->parts().view, Qt::Key_Plus);
        }
        for (int i = 0; i < 10; ++i) {
            m_window->frame();
        }
        m_window->refreshOverlays();
        const vis::SpectrumChartData& data = m_window->scene().overlays().spectrum();
        QVERIFY(!data.cells.empty());
        double lo = 1e300;
        double hi = 0.0;
        std::vector<double> widths;
        for (const vis::SpectrumCell& c : data.cells) {
            lo = std::min(lo, c.low);
            hi = std::max(hi, c.high);
            widths.push_back(c.high - c.low);
        }
        const auto [narrow, wide] = std::minmax_element(widths.begin(), widths.end());
        QVERIFY2(*wide > 1.5 * *narrow, "the change should leave cells of two grids");
        vtkTable* steps = m_window->scene().overlays().spectrumChart()->GetPlot(0)->GetInput();
        QVERIFY(steps->GetNumberOfRows() >= 4);
        int zeros = 0;
        for (vtkIdType r = 1; r + 2 < steps->GetNumberOfRows(); ++r) {
            const double x = steps->GetValue(r, 0).ToDouble();
            if (x > lo + 1e-9 && x < hi - 1e-9 && steps->GetValue(r, 2).ToDouble() == 0.0 &&
                steps->GetValue(r + 1, 2).ToDouble() == 0.0) {
                ++zeros; // a flat run at 0 inside the live range: a gap
            }
        }
        QCOMPARE(zeros, 0);
    }

    void fixedColourRangeFreezesTheRange() {
        QAction* fixed = m_window->actions()->fixedColourRange();
        QVERIFY(fixed->isCheckable() && !fixed->isChecked());
        m_window->frame();
        double lo = 0.0;
        double hi = 0.0;
        m_window->scene().currentRange(lo, hi);
        fixed->trigger();
        QVERIFY(!m_window->scene().coloring().automaticRange);
        QCOMPARE(m_window->scene().coloring().rangeMin, lo);
        QCOMPARE(m_window->scene().coloring().rangeMax, hi);
        m_window->controller().setWind(25.0, 0.0); // higher waves
        for (int i = 0; i < 20; ++i) {
            m_window->controller().advance(0.25);
            m_window->frame();
        }
        double lo2 = 0.0;
        double hi2 = 0.0;
        m_window->scene().currentRange(lo2, hi2);
        QCOMPARE(lo2, lo);
        QCOMPARE(hi2, hi);
        fixed->trigger();
        QVERIFY(m_window->scene().coloring().automaticRange);
        m_window->frame();
        m_window->scene().currentRange(lo2, hi2);
        QVERIFY(hi2 != hi);
    }

    void exportWritesValidSeries() {
        QTemporaryDir dir;
        app::ExportRequest request;
        request.scenario = core::Scenario{};
        request.scenario.grid.cells = 32; // small frames keep the test short
        request.directory = dir.filePath("series");
        request.to = 1.0;
        request.fps = 4.0;
        request.arrays = vis::kAllSurfaceArrays;
        app::ExportJob* job = m_window->startExport(request);
        QVERIFY(job != nullptr);
        QSignalSpy finished(job, &app::ExportJob::finished);
        // The view stays live while the worker writes.
        while (finished.isEmpty()) {
            m_window->frame();
            QTest::qWait(20);
        }
        QVERIFY2(finished.front().at(0).toBool(), qPrintable(finished.front().at(1).toString()));
        checkSeries(request.directory, static_cast<int>(vis::exportFrameCount(1.0, 4.0)));
    }

    void exportTimeWindowWritesTheWholeExportsFrames() {
        // From 0.3 s to 0.9 s, every third frame at 10 frames/s: the frames at 0.3, 0.6 and 0.9 s
        // of the whole export, byte for byte (the sea is still replayed from t = 0).
        QTemporaryDir dir;
        app::ExportRequest whole;
        whole.scenario.grid.cells = 16;
        whole.scenario.grid.levels = 2;
        whole.scenario.wind = {{0.0, 8.0, 0.0, core::WindChange::Step},
                               {0.4, 12.0, 0.5, core::WindChange::Ramp}};
        whole.directory = dir.filePath("whole");
        whole.to = 1.0;
        whole.arrays = vis::kAllSurfaceArrays;
        app::ExportRequest window = whole;
        window.directory = dir.filePath("window");
        window.from = 0.3;
        window.to = 0.9;
        window.every = 3;
        QCOMPARE(app::exportFrames(window).frames, 3.0);
        for (const app::ExportRequest* request : {&whole, &window}) {
            app::ExportJob job(*request);
            QSignalSpy finished(&job, &app::ExportJob::finished);
            job.run();
            QCOMPARE(finished.size(), 1);
            QVERIFY2(finished.front().at(0).toBool(),
                     qPrintable(finished.front().at(1).toString()));
        }
        const auto all = readPvd(QDir(whole.directory).filePath("surface.pvd"));
        const auto part = readPvd(QDir(window.directory).filePath("surface.pvd"));
        QCOMPARE(all.size(), 11);
        QCOMPARE(part.size(), 3);
        const auto bytes = [](const QString& path) {
            QFile file(path);
            return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
        };
        for (int i = 0; i < 3; ++i) {
            const auto& expected = all[3 + 3 * i];
            QCOMPARE(part[i].first, expected.first);
            const QByteArray a = bytes(QDir(whole.directory).filePath(expected.second));
            QVERIFY(!a.isEmpty());
            QVERIFY(a == bytes(QDir(window.directory).filePath(part[i].second)));
        }
    }

    void exportFixedGridStaysInPlace() {
        // The viewpoint path moves 40 m in the second; a fixed analysis grid stays where the view
        // shows it, so every frame has the first frame's rest positions; the moving grid does not.
        core::Scenario scenario;
        scenario.viewpoint.path = {{1.0, 40.0, 0.0}};
        app::SimulationController controller(scenario);
        QTemporaryDir dir;
        const auto restPositions = [&](bool fixed) {
            app::ExportRequest request;
            request.directory = dir.filePath(fixed ? "fixed" : "moving");
            request.to = 1.0;
            request.fps = 4.0;
            request.arrays = vis::kArrayRestPosition;
            request.grid = core::GridSettings{16, 2, 0.0};
            request.fixedGrid = fixed;
            app::ExportJob job(app::exportOfSession(request, controller.session()));
            job.run();
            std::vector<std::vector<double>> frames;
            for (const auto& [time, file] :
                 readPvd(QDir(request.directory).filePath("surface.pvd"))) {
                auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
                reader->SetFileName(QDir(request.directory).filePath(file).toUtf8());
                reader->Update();
                vtkDataArray* rest = reader->GetOutput()->GetPointData()->GetArray("RestPosition");
                frames.emplace_back();
                for (vtkIdType i = 0; rest != nullptr && i < rest->GetNumberOfValues(); ++i) {
                    frames.back().push_back(rest->GetComponent(i / 3, static_cast<int>(i % 3)));
                }
            }
            return frames;
        };
        const auto fixed = restPositions(true);
        QCOMPARE(fixed.size(), std::size_t{5});
        for (const auto& frame : fixed) {
            QVERIFY(!frame.empty());
            QVERIFY(frame == fixed.front());
        }
        const auto moving = restPositions(false);
        QCOMPARE(moving.size(), std::size_t{5});
        QVERIFY(moving.back() != moving.front());
    }

    void exportWritesWhatTheViewShows() {
        // A frame exported from the time shown equals, bit for bit, the surface the view
        // evaluated there: the same session (schedule, a run of wind edits, a viewpoint moved by
        // hand) replayed with the GUI's step and edit window.
        const core::Scenario scenario = test::replayScenario();
        app::SimulationController controller(scenario);
        controller.setSurfaceArrays(vis::kAllSurfaceArrays);
        for (int i = 0; i < 40; ++i) {
            controller.advance(0.013 + 0.011 * (i % 3)); // irregular frames
            if (i >= 25 && i < 30) {
                controller.setWind(11.0 + 0.2 * (i - 24), 0.3); // a drag: one run of edits
            }
        }
        controller.moveViewpoint(7.5, -3.0);
        controller.setChoppiness(0.8);
        controller.advance(0.021);
        controller.updateSurface();
        vtkPolyData* shown = controller.surface().polyData();

        QTemporaryDir dir;
        app::ExportRequest request;
        request.directory = dir.filePath("series");
        request.origin = controller.time();
        request.from = request.origin;
        request.to = request.origin + 0.1;
        request.fps = 10.0;
        request.arrays = vis::kAllSurfaceArrays;
        app::ExportJob job(app::exportOfSession(request, controller.session()));
        QSignalSpy finished(&job, &app::ExportJob::finished);
        job.run();
        QCOMPARE(finished.size(), 1);
        QVERIFY2(finished.front().at(0).toBool(), qPrintable(finished.front().at(1).toString()));
        const auto entries = readPvd(QDir(request.directory).filePath("surface.pvd"));
        QCOMPARE(entries.size(), 2);
        QCOMPARE(entries.front().first, controller.time());

        auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
        reader->SetFileName(QDir(request.directory).filePath(entries.front().second).toUtf8());
        reader->Update();
        vtkPolyData* exported = reader->GetOutput();
        // The export holds the scenario's grid: the view's horizon levels are left out, and the
        // vertices of the scenario's levels come first in the view's grid, in the same order.
        // Those of all but the last level are bit for bit the same; the last one's outer band
        // differs, since in the view it fades the waves the horizon levels drop.
        const core::ViewGridParams params{16, 2, controller.grid().spacing(), 0.0, 0.0};
        const core::ViewGrid scenarioGrid(params, 1.0, 9.8);
        QCOMPARE(exported->GetNumberOfPoints(), static_cast<vtkIdType>(scenarioGrid.vertexCount()));
        QVERIFY(shown->GetNumberOfPoints() > exported->GetNumberOfPoints());
        const vtkIdType same = 17 * 17; // level 0 of M = 16
        QVERIFY(shown->GetPointData()->GetNumberOfArrays() >= 3);
        for (int k = 0; k < shown->GetPointData()->GetNumberOfArrays(); ++k) {
            vtkDataArray* a = shown->GetPointData()->GetArray(k);
            vtkDataArray* b = exported->GetPointData()->GetArray(a->GetName());
            QVERIFY2(b != nullptr, a->GetName());
            QCOMPARE(b->GetNumberOfComponents(), a->GetNumberOfComponents());
            for (vtkIdType i = 0; i < same; ++i) {
                for (int c = 0; c < a->GetNumberOfComponents(); ++c) {
                    QCOMPARE(b->GetComponent(i, c), a->GetComponent(i, c));
                }
            }
        }
        for (vtkIdType i = 0; i < same; ++i) {
            double p[3];
            double q[3];
            shown->GetPoint(i, p);
            exported->GetPoint(i, q);
            QCOMPARE(q[0], p[0]);
            QCOMPARE(q[1], p[1]);
            QCOMPARE(q[2], p[2]);
        }
    }

    void exportCancelLeavesValidSeries() {
        QTemporaryDir dir;
        app::ExportRequest request;
        request.scenario = core::Scenario{};
        request.scenario.grid.cells = 32;
        request.directory = dir.filePath("series");
        request.to = 1000.0;
        request.fps = 10.0;
        request.arrays = vis::kArrayHeight | vis::kArrayNormals;
        app::ExportJob* job = m_window->startExport(request);
        QVERIFY(job != nullptr);
        QSignalSpy progress(job, &app::ExportJob::progress);
        QSignalSpy finished(job, &app::ExportJob::finished);
        QVERIFY(progress.wait(30000));
        while (progress.size() < 3) {
            QVERIFY(progress.wait(30000));
        }
        job->cancel();
        QVERIFY(finished.wait(30000));
        QVERIFY(finished.front().at(0).toBool());
        const auto entries = readPvd(QDir(request.directory).filePath("surface.pvd"));
        QVERIFY(entries.size() >= 3);
        QVERIFY(entries.size() < vis::exportFrameCount(1000.0, 10.0));
        checkSeries(request.directory, -1);
    }

private:
    std::unique_ptr<app::MainWindow> m_window;
};

int main(int argc, char** argv) {
    return seastate::test::runGuiTests<MainWindowTest>(argc, argv, "seastate-gui-tests");
}

#include "MainWindowTest.moc"
