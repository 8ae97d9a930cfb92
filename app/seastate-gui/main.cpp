// seastate-gui: the analysis window. Parses the command line, sets up the OpenGL format VTK needs,
// and opens MainWindow (or takes a screenshot / runs a benchmark and exits).
#include <seastate/app/gui/docks/ChartsDock.h>
#include <seastate/app/gui/docks/DirectionsDock.h>
#include <seastate/app/gui/docks/GaugeDock.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/HeapSettings.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/MainWindowParts.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/vis/scene/Colormaps.h>

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <QGuiApplication>
#include <QScreen>
#include <QSettings>
#include <QSize>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <QtGlobal>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <dlfcn.h>
#include <exception>
#include <optional>
#include <utility>
#include <vector>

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

/// --benchmark-frames: each rate with the charts on is compared with rendering alone of the same
/// scene, measured next to it (the scene's cost changes with the sea). The Charts dock stays open
/// throughout, so the 3D view keeps its size; "off" empties it, and its window is rendered (and
/// timed, as part of render) whenever its charts changed.
void runBenchmark(seastate::app::MainWindow& w, int frames) {
    const seastate::app::MainWindowParts parts = w.parts();
    std::printf(
        "benchmark: %d frames each, %zu vertices, %d components, view %dx%d, charts %dx%d\n",
        frames, w.controller().info().vertices, w.controller().info().components,
        parts.view->width(), parts.view->height(), parts.charts->view()->width(),
        parts.charts->view()->height());
    const auto showOverlays = [&w](bool spectrum, bool amplitudes) {
        w.scene().overlays().setSpectrumVisible(spectrum);
        w.scene().overlays().setAmplitudesVisible(amplitudes);
        w.refreshOverlays();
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
    // One gauge open: placed at the viewpoint, its dock raised over the charts; it records as the
    // session steps and redraws its charts on its own timer, which the frames' event processing
    // runs.
    w.gauges()->addGauge(controller.viewX(), controller.viewZ());
    const auto gauge = w.benchmark(frames, true);
    const auto gaugeRenderOnly = w.benchmark(frames, false);

    printBenchmark("frames, overlays off:", plain);
    printBenchmark("render only, no overlays:", renderOnly);
    printBenchmark("frames, overlays on:", overlays);
    printBenchmark("render only, overlays on:", overlaysRenderOnly);
    printBenchmark("render only, spectrum chart:", spectrumOnly);
    printBenchmark("render only, amplitude charts:", amplitudesOnly);
    printBenchmark("frames, overlays on, wind change:", transition);
    printBenchmark("render only, after the change:", transitionRenderOnly);
    printBenchmark("frames, one gauge open:", gauge);
    printBenchmark("render only, one gauge open:", gaugeRenderOnly);
    std::printf("simulation + VTK update per frame: %.3f ms (overlays on)\n",
                overlays.simulationMs + overlays.vtkUpdateMs);
    std::printf("overlays-on frame rate / render-only rate: %.1f %% (steady sea), %.1f %% "
                "(wind change)\n",
                100.0 * overlays.fps / renderOnly.fps,
                100.0 * transition.fps / transitionRenderOnly.fps);
    std::printf("one-gauge frame rate / render-only rate: %.1f %%\n",
                100.0 * gauge.fps / gaugeRenderOnly.fps);
}

/// The options of seastate-gui, shared by the help-only parser and the real one.
struct GuiOptions {
    QCommandLineOption scenario{"scenario", "Scenario JSON file to open.", "FILE"};
    QCommandLineOption screenshot{
        "screenshot", "Save a PNG of the window after --after seconds, then exit.", "FILE"};
    QCommandLineOption after{"after", "Seconds before the screenshot (default 2).", "SECONDS", "2"};
    QCommandLineOption at{"at",
                          "Start paused at time T (s, at most 3600) of the scenario, the session "
                          "replayed to it (space plays on).",
                          "T"};
    QCommandLineOption benchmark{"benchmark-frames",
                                 "Measure N frames (render only, overlays off, overlays on), "
                                 "print ms per frame and fps, then exit.",
                                 "N"};
    QCommandLineOption field{
        "field", "Colour field: height, horizontal-displacement, jacobian, slope, shaded.", "NAME"};
    QCommandLineOption colormap{"colormap", "Colormap: viridis, balance, folding.", "NAME"};
    QCommandLineOption threads{"threads", "Evaluator threads (default 0 = one per core).", "N",
                               "0"};
    QCommandLineOption gauge{
        "gauge", "Place a wave gauge at X,Z (m) from the start; may be repeated.", "X,Z"};
    QCommandLineOption tab{
        "tab", "The tab in front under the view: charts (default) or directions.", "NAME"};
    QCommandLineOption view{
        "view", "Camera preset at start: top, oblique (default), downwind, across.", "NAME"};
    QCommandLineOption resetSettings{
        "reset-settings", "Forget the saved window layout, colouring and folders, then start."};
    QCommandLineOption size{"size",
                            "Window size in pixels (default 1280x800, or the screen's available "
                            "size when it is smaller).",
                            "WxH"};

    void describe(QCommandLineParser& parser) const {
        parser.setApplicationDescription("SeaState: watch a wind-driven sea, its spectrum and its "
                                         "components (keyboard: Help > Keyboard).");
        parser.addHelpOption();
        parser.addVersionOption();
        parser.addOptions({scenario, screenshot, after, at, benchmark, field, colormap, gauge, tab,
                           view, size, threads, resetSettings});
    }
};

void nameApplication() {
    QCoreApplication::setOrganizationName("SeaState");
    QCoreApplication::setApplicationName("seastate-gui");
    QCoreApplication::setApplicationVersion(SEASTATE_VERSION);
}

/// Writes `text` to standard output and flushes it; false when that failed (a full disk,
/// /dev/full, a closed pipe), with a message on stderr.
bool writeStdout(const QString& text) {
    const QByteArray bytes = text.toLocal8Bit();
    errno = 0;
    const bool ok = std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()),
                                stdout) == static_cast<std::size_t>(bytes.size()) &&
                    std::fflush(stdout) == 0 && std::ferror(stdout) == 0;
    if (!ok) {
        const int error = errno;
        std::fprintf(stderr, "seastate-gui: error: cannot write standard output: %s\n",
                     error != 0 ? std::strerror(error) : "a write failed");
    }
    return ok;
}

/// Whether the X display that DISPLAY names accepts a connection. Qt's xcb platform aborts the
/// program when it does not; libX11 (loaded here, VTK's GLX needs it anyway) just says no.
/// True when libX11 cannot be loaded (Qt then reports for itself).
bool displayAcceptsConnections() {
    void* x11 = ::dlopen("libX11.so.6", RTLD_NOW | RTLD_LOCAL);
    if (x11 == nullptr) {
        return true;
    }
    using OpenDisplay = void* (*)(const char*);
    using CloseDisplay = int (*)(void*);
    const auto open = reinterpret_cast<OpenDisplay>(::dlsym(x11, "XOpenDisplay"));
    const auto close = reinterpret_cast<CloseDisplay>(::dlsym(x11, "XCloseDisplay"));
    bool accepts = true;
    if (open != nullptr && close != nullptr) {
        void* display = open(nullptr);
        accepts = display != nullptr;
        if (display != nullptr) {
            close(display);
        }
    }
    ::dlclose(x11);
    return accepts;
}

/// The arguments as QCommandLineParser takes them, before any QCoreApplication exists.
QStringList argumentList(int argc, char** argv) {
    QStringList list;
    for (int i = 0; i < argc; ++i) {
        list << QString::fromLocal8Bit(argv[i]);
    }
    return list;
}

/// Whether the command line asks for the help or the version, which need no display.
bool asksForHelpOrVersion(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const QString arg = QString::fromLocal8Bit(argv[i]);
        if (arg == "-h" || arg == "--help" || arg == "-?" || arg == "--help-all" || arg == "-v" ||
            arg == "--version") {
            return true;
        }
    }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    seastate::app::keepFreedHeapForReuse(); // before anything allocates
    const GuiOptions cli;
    if (asksForHelpOrVersion(argc, argv)) {
        QCoreApplication core(argc, argv); // no display needed
        nameApplication();
        QCommandLineParser parser;
        cli.describe(parser);
        if (!parser.parse(QCoreApplication::arguments())) {
            return usageError(parser.errorText());
        }
        // Printed here rather than by process(), which exits 0 even when the text was not
        // written.
        const bool version = parser.isSet("version") && !parser.isSet("help");
        const QString text = version ? QCoreApplication::applicationName() + " " +
                                           QCoreApplication::applicationVersion() + "\n"
                                     : parser.helpText();
        return writeStdout(text) ? 0 : 1;
    }
    {
        // The command line first, checked without a display: a stray word is bad input.
        QCommandLineParser parser;
        cli.describe(parser);
        if (!parser.parse(argumentList(argc, argv))) {
            return usageError(parser.errorText());
        }
        if (!parser.positionalArguments().isEmpty()) {
            return usageError("unexpected argument \"" + parser.positionalArguments().front() +
                              "\" (a scenario is opened with --scenario FILE)");
        }
    }
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
        qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        // Qt would abort; say what to do instead.
        std::fprintf(stderr, "seastate-gui: no display (DISPLAY is not set); run it on a desktop, "
                             "or headless under xvfb-run -a\n");
        return 1;
    }
    const QString platform = qEnvironmentVariable("QT_QPA_PLATFORM");
    if (!qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
        (platform.isEmpty() || platform == "xcb") && !displayAcceptsConnections()) {
        std::fprintf(
            stderr,
            "seastate-gui: cannot open the display %s (DISPLAY); is an X server "
            "running there? Headless, run it under xvfb-run -a\n",
            seastate::core::quoteToken(qEnvironmentVariable("DISPLAY").toStdString()).c_str());
        return 1;
    }
    // VTK's widget needs its OpenGL format before the application exists.
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    nameApplication();

    QCommandLineParser parser;
    cli.describe(parser);
    if (!parser.parse(QApplication::arguments())) {
        return usageError(parser.errorText());
    }

    seastate::core::Scenario scenario;
    if (parser.isSet(cli.scenario)) {
        try {
            scenario = seastate::app::loadScenarioFile(parser.value(cli.scenario).toStdString());
        } catch (const std::exception& error) {
            return usageError(QString::fromStdString(error.what()));
        }
    }
    bool ok = true;
    const double after = parser.value(cli.after).toDouble(&ok);
    if (!ok || !(after >= 0.0) || after > 3600.0) {
        return usageError("--after must be a number of seconds in [0, 3600]");
    }
    std::optional<double> startAt;
    if (parser.isSet(cli.at)) {
        // Replaying the session to T costs T / kDefaultSessionStep model steps: an hour takes
        // seconds.
        startAt = parser.value(cli.at).toDouble(&ok);
        if (!ok || !(*startAt >= 0.0) || *startAt > 3600.0) {
            return usageError("--at must be a time in [0, 3600] s");
        }
    }
    int benchmarkFrames = 0;
    if (parser.isSet(cli.benchmark)) {
        benchmarkFrames = parser.value(cli.benchmark).toInt(&ok);
        if (!ok || benchmarkFrames < 1 || benchmarkFrames > 100000) {
            return usageError("--benchmark-frames must be an integer in [1, 100000]");
        }
    }
    std::vector<std::pair<double, double>> gauges;
    for (const QString& value : parser.values(cli.gauge)) {
        const QStringList xz = value.split(',');
        bool okX = false;
        bool okZ = false;
        if (xz.size() == 2) {
            gauges.emplace_back(xz[0].toDouble(&okX), xz[1].toDouble(&okZ));
        }
        if (!okX || !okZ) {
            return usageError("--gauge must be X,Z in metres, e.g. --gauge 10,-5 (got \"" + value +
                              "\")");
        }
    }
    const QString tab = parser.isSet(cli.tab) ? parser.value(cli.tab) : QStringLiteral("charts");
    if (tab != "charts" && tab != "directions") {
        return usageError("--tab must be charts or directions");
    }
    std::optional<seastate::app::ViewPreset> view;
    if (parser.isSet(cli.view)) {
        const QString name = parser.value(cli.view);
        const std::pair<const char*, seastate::app::ViewPreset> presets[] = {
            {"top", seastate::app::ViewPreset::Top},
            {"oblique", seastate::app::ViewPreset::Oblique},
            {"downwind", seastate::app::ViewPreset::Downwind},
            {"across", seastate::app::ViewPreset::Across}};
        for (const auto& [key, preset] : presets) {
            if (name == QLatin1String(key)) {
                view = preset;
            }
        }
        if (!view) {
            return usageError("--view must be top, oblique, downwind or across");
        }
    }
    // A scripted run (a screenshot, a benchmark) shows what its command line says, whatever an
    // interactive session left: its settings live in a scratch folder for the run only.
    QTemporaryDir scratchSettings;
    if (parser.isSet(cli.screenshot) || parser.isSet(cli.benchmark)) {
        if (!scratchSettings.isValid()) {
            return usageError("cannot make a scratch folder for the settings of a scripted run");
        }
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, scratchSettings.path());
    } else if (parser.isSet(cli.resetSettings)) {
        QSettings().clear();
    }
    const int threads = parser.value(cli.threads).toInt(&ok);
    if (!ok || threads < 0 || threads > 256) {
        return usageError("--threads must be an integer in [0, 256]");
    }
    // The first window fits the screen, whatever the window manager (without one, Qt would
    // open it at the docks' size and leave the 3D view no width).
    QSize windowSize = QSize(1280, 800).boundedTo(
        QGuiApplication::primaryScreen() != nullptr
            ? QGuiApplication::primaryScreen()->availableGeometry().size()
            : QSize(1280, 800));
    int width = windowSize.width();
    int height = windowSize.height();
    if (parser.isSet(cli.size)) {
        const QStringList parts = parser.value(cli.size).split('x');
        bool okW = false;
        bool okH = false;
        if (parts.size() == 2) {
            width = parts[0].toInt(&okW);
            height = parts[1].toInt(&okH);
        }
        if (!okW || !okH || width < 320 || height < 240 || width > 8192 || height > 8192) {
            return usageError("--size must be WxH with W in [320, 8192] and H in [240, 8192]");
        }
        if (QGuiApplication::primaryScreen() != nullptr) {
            // Never larger than the screen: the rest would be off it.
            const QSize screen = QGuiApplication::primaryScreen()->availableGeometry().size();
            width = std::min(width, screen.width());
            height = std::min(height, screen.height());
        }
    }

    std::unique_ptr<seastate::app::MainWindow> window;
    try {
        window = std::make_unique<seastate::app::MainWindow>(scenario);
        if (parser.isSet(cli.scenario)) {
            window->setWindowTitle(QStringLiteral("SeaState - %1")
                                       .arg(QFileInfo(parser.value(cli.scenario)).fileName()));
        }
        window->controller().setThreads(threads);
        if (parser.isSet(cli.field) || parser.isSet(cli.colormap)) {
            seastate::vis::ColoringOptions options = window->scene().coloring();
            if (parser.isSet(cli.field)) {
                options.field =
                    seastate::vis::parseColorField(parser.value(cli.field).toStdString());
                options.colormap = seastate::vis::defaultColormap(options.field);
            }
            if (parser.isSet(cli.colormap)) {
                options.colormap =
                    seastate::vis::parseColormap(parser.value(cli.colormap).toStdString());
            }
            options.automaticRange = true;
            window->applyColoring(options);
        }
    } catch (const std::invalid_argument& error) {
        return usageError(QString::fromStdString(error.what()));
    }
    window->resize(width, height);
    window->show();
    int status = 0;
    // Once the window's layout is in place: a dock shown before that would stand beside the charts
    // (and widen the window), a tab raised before that would not stay in front.
    QTimer::singleShot(0, window.get(), [&window, &status, gauges, tab, view, startAt] {
        if (view) {
            window->applyViewPreset(*view);
        }
        if (startAt) {
            window->actions()->pause()->setChecked(true);
            window->seek(*startAt);
        }
        for (const auto& [x, z] : gauges) {
            if (!window->gauges()->addGauge(x, z)) {
                std::fprintf(stderr, "seastate-gui: --gauge %g,%g: %s\n", x, z,
                             qPrintable(window->lastError()));
                status = 2;
                QApplication::quit();
                return;
            }
        }
        if (tab == "directions") {
            window->directions()->show();
            window->directions()->raise();
        }
    });
    if (benchmarkFrames > 0) {
        QTimer::singleShot(500, window.get(), [&window, benchmarkFrames] {
            runBenchmark(*window, benchmarkFrames);
            std::fflush(stdout);
            QApplication::quit();
        });
    } else if (parser.isSet(cli.screenshot)) {
        const QString path = parser.value(cli.screenshot);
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
