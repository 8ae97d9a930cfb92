// seastate-gui: the analysis window. Parses the command line, sets up the OpenGL format VTK needs,
// and opens MainWindow (or takes a screenshot / runs a benchmark and exits).
#include "MainWindow.h"
#include "scenario/ScenarioJson.h"

#include <seastate/vis/Colormaps.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>
#include <exception>

namespace {

int usageError(const QString& message) {
    std::fprintf(stderr, "seastate-gui: %s\n", qPrintable(message));
    return 2;
}

void printBenchmark(const char* label, const seastate::app::BenchmarkResult& r) {
    std::printf("%-34s simulation %6.3f ms  VTK update %6.3f ms  render %7.2f ms  %6.2f fps", label,
                r.simulationMs, r.vtkUpdateMs, r.renderMs, r.fps);
    if (r.chartDraws > 0) {
        std::printf("  (charts drawn %d times, %.1f ms each)", r.chartDraws, r.chartDrawMs);
    }
    std::printf("\n");
}

/// --benchmark-frames: each rate with the overlays on is compared with rendering alone of the same
/// scene, measured next to it (the scene's cost changes with the sea).
void runBenchmark(seastate::app::MainWindow& w, int frames) {
    std::printf("benchmark: %d frames each, %zu vertices, %d components, view %dx%d\n", frames,
                w.controller().info().vertices, w.controller().info().components, w.view()->width(),
                w.view()->height());
    const auto showOverlays = [&w](bool spectrum, bool amplitudes) {
        w.setSpectrumOverlay(spectrum);
        w.setAmplitudeOverlay(amplitudes);
    };
    showOverlays(false, false);
    w.benchmark(10, true); // warm-up: shaders, buffers
    const auto plain = w.benchmark(frames, true);
    const auto renderOnly = w.benchmark(frames, false);
    showOverlays(true, true);
    w.benchmark(10, true);
    const auto overlays = w.benchmark(frames, true);
    const auto overlaysRenderOnly = w.benchmark(frames, false);
    showOverlays(true, false);
    const auto spectrumOnly = w.benchmark(frames, false);
    showOverlays(false, true);
    const auto amplitudesOnly = w.benchmark(frames, false);
    // The worst case for the charts: a wind change, so every refresh has new amplitudes.
    showOverlays(true, true);
    auto& controller = w.controller();
    controller.setWind(controller.windSpeed() + 6.0, controller.windDirection());
    const auto transition = w.benchmark(frames, true);
    showOverlays(false, false);
    const auto transitionRenderOnly = w.benchmark(frames, false);
    showOverlays(true, true);

    printBenchmark("frames, overlays off:", plain);
    printBenchmark("render only, no overlays:", renderOnly);
    printBenchmark("frames, overlays on:", overlays);
    printBenchmark("render only, overlays on:", overlaysRenderOnly);
    printBenchmark("render only, spectrum chart:", spectrumOnly);
    printBenchmark("render only, amplitude charts:", amplitudesOnly);
    printBenchmark("frames, overlays on, wind change:", transition);
    printBenchmark("render only, after the change:", transitionRenderOnly);
    std::printf("simulation + VTK update per frame: %.3f ms (overlays on)\n",
                overlays.simulationMs + overlays.vtkUpdateMs);
    std::printf("overlays-on frame rate / render-only rate: %.1f %% (steady sea), %.1f %% "
                "(wind change)\n",
                100.0 * overlays.fps / renderOnly.fps,
                100.0 * transition.fps / transitionRenderOnly.fps);
}

} // namespace

int main(int argc, char** argv) {
    // VTK's widget needs its OpenGL format before the application exists.
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("SeaState");
    QApplication::setApplicationName("seastate-gui");
    QApplication::setApplicationVersion(SEASTATE_VERSION);

    QCommandLineParser parser;
    parser.setApplicationDescription("SeaState: watch a wind-driven sea, its spectrum and its "
                                     "components (keyboard: Help > Keyboard).");
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption scenarioOption("scenario", "Scenario JSON file to open.", "FILE");
    const QCommandLineOption screenshotOption(
        "screenshot", "Save a PNG of the window after --after seconds, then exit.", "FILE");
    const QCommandLineOption afterOption("after", "Seconds before the screenshot (default 2).",
                                         "SECONDS", "2");
    const QCommandLineOption benchmarkOption(
        "benchmark-frames",
        "Measure N frames (render only, overlays off, overlays on), print "
        "ms per frame and fps, then exit.",
        "N");
    const QCommandLineOption fieldOption(
        "field", "Colour field: height, horizontal-displacement, jacobian, slope.", "NAME");
    const QCommandLineOption colormapOption("colormap", "Colormap: viridis, balance, folding.",
                                            "NAME");
    const QCommandLineOption threadsOption(
        "threads", "Evaluator threads (default 0 = one per core).", "N", "0");
    const QCommandLineOption sizeOption("size", "Window size in pixels (default 1280x800).", "WxH");
    parser.addOptions({scenarioOption, screenshotOption, afterOption, benchmarkOption, fieldOption,
                       colormapOption, sizeOption, threadsOption});
    if (!parser.parse(QApplication::arguments())) {
        return usageError(parser.errorText());
    }
    if (parser.isSet("help")) {
        parser.showHelp(0);
    }
    if (parser.isSet("version")) {
        parser.showVersion();
    }

    seastate::core::Scenario scenario;
    if (parser.isSet(scenarioOption)) {
        try {
            scenario = seastate::app::loadScenarioFile(parser.value(scenarioOption).toStdString());
        } catch (const std::exception& error) {
            return usageError(QString::fromStdString(error.what()));
        }
    }
    bool ok = true;
    const double after = parser.value(afterOption).toDouble(&ok);
    if (!ok || !(after >= 0.0) || after > 3600.0) {
        return usageError("--after must be a number of seconds in [0, 3600]");
    }
    int benchmarkFrames = 0;
    if (parser.isSet(benchmarkOption)) {
        benchmarkFrames = parser.value(benchmarkOption).toInt(&ok);
        if (!ok || benchmarkFrames < 1 || benchmarkFrames > 100000) {
            return usageError("--benchmark-frames must be an integer in [1, 100000]");
        }
    }
    const int threads = parser.value(threadsOption).toInt(&ok);
    if (!ok || threads < 0 || threads > 256) {
        return usageError("--threads must be an integer in [0, 256]");
    }
    int width = 1280;
    int height = 800;
    if (parser.isSet(sizeOption)) {
        const QStringList parts = parser.value(sizeOption).split('x');
        bool okW = false;
        bool okH = false;
        if (parts.size() == 2) {
            width = parts[0].toInt(&okW);
            height = parts[1].toInt(&okH);
        }
        if (!okW || !okH || width < 320 || height < 240 || width > 8192 || height > 8192) {
            return usageError("--size must be WxH with W in [320, 8192] and H in [240, 8192]");
        }
    }

    std::unique_ptr<seastate::app::MainWindow> window;
    try {
        window = std::make_unique<seastate::app::MainWindow>(scenario);
        window->controller().setThreads(threads);
        if (parser.isSet(fieldOption) || parser.isSet(colormapOption)) {
            seastate::vis::ColoringOptions options = window->scene().coloring();
            if (parser.isSet(fieldOption)) {
                options.field =
                    seastate::vis::parseColorField(parser.value(fieldOption).toStdString());
                options.colormap = seastate::vis::defaultColormap(options.field);
            }
            if (parser.isSet(colormapOption)) {
                options.colormap =
                    seastate::vis::parseColormap(parser.value(colormapOption).toStdString());
            }
            options.automaticRange = true;
            window->applyColoring(options);
        }
    } catch (const std::invalid_argument& error) {
        return usageError(QString::fromStdString(error.what()));
    }
    if (parser.isSet(sizeOption) || parser.isSet(screenshotOption) || benchmarkFrames > 0) {
        window->resize(width, height);
    }
    window->show();

    int status = 0;
    if (benchmarkFrames > 0) {
        QTimer::singleShot(500, window.get(), [&window, benchmarkFrames] {
            runBenchmark(*window, benchmarkFrames);
            std::fflush(stdout);
            QApplication::quit();
        });
    } else if (parser.isSet(screenshotOption)) {
        const QString path = parser.value(screenshotOption);
        QTimer::singleShot(
            static_cast<int>(after * 1000.0), window.get(), [&window, path, &status] {
                if (!window->saveScreenshot(path, false)) {
                    std::fprintf(stderr, "seastate-gui: %s\n", qPrintable(window->lastError()));
                    status = 1;
                }
                QApplication::quit();
            });
    }
    const int result = QApplication::exec();
    return status != 0 ? status : result;
}
