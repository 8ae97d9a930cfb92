// A saved session keeps what was watched: File > Save session writes the scenario with the user's
// timed edits, and `seastate run` on that file writes, frame for frame, the surface the view
// showed, bit for bit.
#include "GuiTestMain.h"
#include "PvdEntries.h"
#include "ReplayScenario.h"

#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/vis/datasets/SurfaceArrays.h>
#include <seastate/vis/datasets/SurfacePolyData.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMap>
#include <QProcess>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <QXmlStreamReader>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <vector>

using namespace seastate;

namespace {

/// The points and point arrays of the first `count` vertices of a surface, in order.
std::vector<double> firstVertices(vtkPolyData* surface, vtkIdType count) {
    std::vector<double> values;
    for (vtkIdType i = 0; i < count; ++i) {
        double p[3];
        surface->GetPoint(i, p);
        values.insert(values.end(), p, p + 3);
    }
    vtkPointData* data = surface->GetPointData();
    for (const char* name : {"Height", "Normals", "Jacobian", "Displacement"}) {
        vtkDataArray* a = data->GetArray(name);
        if (a == nullptr) {
            values.push_back(std::nan("")); // never equal: a missing array fails the comparison
            continue;
        }
        for (vtkIdType i = 0; i < count; ++i) {
            for (int c = 0; c < a->GetNumberOfComponents(); ++c) {
                values.push_back(a->GetComponent(i, c));
            }
        }
    }
    return values;
}

} // namespace

class SavedSessionTest : public QObject {
    Q_OBJECT
private slots:
    void seastateRunOnASavedSessionWritesWhatTheViewShowed() {
        const core::Scenario scenario = test::replayScenario();
        app::MainWindow window(scenario);
        app::SimulationController& controller = window.controller();
        controller.setSurfaceArrays(vis::kAllSurfaceArrays);
        // Frames 5..30 at 10 per second, with edits between them: a drag of the wind (one run),
        // a viewpoint move, and a second wind change later.
        const vtkIdType same =
            vtkIdType{17} * 17; // level 0 of M = 16: the view's horizon levels come after
        std::vector<std::vector<double>> shown;
        const std::vector<int> frames{5, 10, 15, 20, 25, 30};
        for (const int n : frames) {
            controller.seek(n / 10.0);
            controller.updateSurface();
            shown.push_back(firstVertices(controller.surface().polyData(), same));
            // Edits after the frame, at irregular times: a drag of the wind (one run of edits),
            // a viewpoint move, a second wind change.
            if (n == 10) {
                for (int i = 1; i <= 4; ++i) {
                    controller.advance(0.013 * i);
                    controller.setWind(11.0 + 0.3 * i, 0.3 + 0.05 * i);
                }
            } else if (n == 15) {
                controller.advance(0.021);
                controller.moveViewpoint(23.0, -9.5);
            } else if (n == 20) {
                controller.advance(0.03);
                controller.setWind(7.0, -0.4);
            }
        }
        QCOMPARE(controller.session().edits().size(), std::size_t{5});
        QCOMPARE(controller.session().viewpointEdits().size(), std::size_t{1});

        QTemporaryDir dir;
        const QString saved = dir.filePath("session.json");
        QVERIFY(window.saveSession(saved));
        QProcess run;
        run.start(SEASTATE_EXECUTABLE, {"run", "--scenario", saved, "--out", dir.filePath("series"),
                                        "--fps", "10", "--to", "3.4", "--compression", "none"});
        QVERIFY(run.waitForFinished(120000));
        QVERIFY2(run.exitCode() == 0, run.readAllStandardError().constData());

        const QDir series(dir.filePath("series"));
        const auto written = test::readPvd(series.filePath("surface.pvd"));
        QCOMPARE(written.size(), 35); // frames 0 .. 34, in order
        for (std::size_t k = 0; k < frames.size(); ++k) {
            const auto& [time, name] = written.at(frames[k]);
            QCOMPARE(time, frames[k] / 10.0);
            const QString file = series.filePath(name);
            QVERIFY2(QFile::exists(file), qPrintable(file));
            auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
            reader->SetFileName(file.toUtf8());
            reader->Update();
            const std::vector<double> values = firstVertices(reader->GetOutput(), same);
            QCOMPARE(values.size(), shown[k].size());
            for (std::size_t i = 0; i < values.size(); ++i) {
                if (values[i] != shown[k][i]) {
                    QFAIL(qPrintable(QString("frame %1, value %2: %3 written, %4 shown")
                                         .arg(frames[k])
                                         .arg(i)
                                         .arg(values[i], 0, 'g', 17)
                                         .arg(shown[k][i], 0, 'g', 17)));
                }
            }
        }
    }

    void aSavedSessionOpensAsTheSessionThatWasWatched() {
        core::Scenario scenario;
        scenario.grid.cells = 16;
        scenario.grid.levels = 1;
        app::MainWindow window(scenario);
        app::SimulationController& controller = window.controller();
        controller.seek(1.0);
        controller.setWind(14.0, 0.5);
        controller.seek(2.0);
        controller.setViewpoint(40.0, 12.0);
        controller.seek(3.0);
        const double hs = controller.session().diagnostics().hs;
        QTemporaryDir dir;
        const QString saved = dir.filePath("session.json");
        QVERIFY(window.saveSession(saved));
        QVERIFY(window.loadScenario(saved));
        QCOMPARE(controller.time(), 0.0);
        QCOMPARE(controller.session().edits().size(), std::size_t{1});
        controller.seek(3.0);
        QCOMPARE(controller.session().diagnostics().hs, hs);
        QCOMPARE(controller.viewX(), 40.0);
        QCOMPARE(controller.viewZ(), 12.0);
        // Save scenario still writes a sea to start again from, without the edits.
        const QString plain = dir.filePath("scenario.json");
        QVERIFY(window.saveScenario(plain));
        QFile file(plain);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(!file.readAll().contains("\"edits\""));
    }
};

int main(int argc, char** argv) {
    return seastate::test::runGuiTests<SavedSessionTest>(argc, argv,
                                                         "seastate-saved-session-tests");
}

#include "SavedSessionTest.moc"
