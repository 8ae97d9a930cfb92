// Soak of the GUI: the main window under Xvfb for SEASTATE_GUI_SOAK_SECONDS (default 60 s) of
// frames with random keys of the keyboard table and random wind changes from the controls. It
// must not crash, the wind must stay in range, and the resident memory must grow by less than
// kRssGrowthBound after a warm-up. Writes its figures to SEASTATE_REPORT_DIR/soak-gui.txt.
#include <seastate/app/gui/docks/ControlsDock.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/MainWindowParts.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

using namespace seastate;

namespace {

/// Resident set size (bytes), from /proc/self/statm.
double residentBytes() {
    std::ifstream statm("/proc/self/statm");
    double pages = 0.0;
    double resident = 0.0;
    statm >> pages >> resident;
    return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

double soakSeconds() {
    const char* value = std::getenv("SEASTATE_GUI_SOAK_SECONDS");
    return value != nullptr ? std::atof(value) : 60.0;
}

} // namespace

class GuiSoakTest : public QObject {
    Q_OBJECT

private slots:
    void randomKeysAndWindChanges() {
        // Growth allowed after the warm-up: VTK and Mesa keep caches, but a leak per frame or per
        // key (about 1e4 frames and 2e4 keys here) would exceed it.
        constexpr double kRssGrowthBound = 64.0e6; // (bytes)
        constexpr double kWarmUpSeconds = 10.0;
        // Keys of the keyboard table (Help > Keyboard) that do not open dialogs.
        const std::array<Qt::Key, 11> keys{Qt::Key_W,
                                           Qt::Key_A,
                                           Qt::Key_S,
                                           Qt::Key_D,
                                           Qt::Key_Plus,
                                           Qt::Key_Minus,
                                           Qt::Key_BracketLeft,
                                           Qt::Key_BracketRight,
                                           Qt::Key_Space,
                                           Qt::Key_R,
                                           Qt::Key_F};
        app::MainWindow window(core::Scenario{});
        window.resize(1024, 700);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));

        std::mt19937_64 random(20261213);
        const double seconds = soakSeconds();
        QElapsedTimer clock;
        clock.start();
        double rssAfterWarmUp = -1.0;
        long frames = 0;
        long keyPresses = 0;
        long windChanges = 0;
        while (static_cast<double>(clock.elapsed()) < seconds * 1000.0) {
            const auto draw = random() % 8;
            if (draw < 2) {
                QTest::keyClick(window.parts().view, keys[random() % keys.size()]);
                ++keyPresses;
            } else if (draw == 2) {
                const double speed = static_cast<double>(random() % 3001) / 100.0; // 0..30 m/s
                const auto direction = static_cast<double>(random() % 360);
                emit window.parts().controls->windSpeedEdited(speed);
                emit window.parts().controls->windDirectionEdited(direction);
                ++windChanges;
            }
            window.frame();
            QApplication::processEvents();
            ++frames;
            const double speed = window.controller().windSpeed();
            QVERIFY2(std::isfinite(speed) && speed >= 0.0 && speed <= 100.0,
                     qPrintable(QString::number(speed)));
            if (rssAfterWarmUp < 0.0 &&
                static_cast<double>(clock.elapsed()) > kWarmUpSeconds * 1000.0) {
                rssAfterWarmUp = residentBytes();
            }
        }
        QVERIFY(rssAfterWarmUp > 0.0);
        const double growth = residentBytes() - rssAfterWarmUp;
        std::ofstream(std::string(SEASTATE_REPORT_DIR) + "/soak-gui.txt")
            << "gui soak: " << seconds << " s, " << frames << " frames, " << keyPresses
            << " key presses, " << windChanges << " wind changes, RSS growth " << growth / 1e6
            << " MB (bound " << kRssGrowthBound / 1e6 << ")\n";
        QVERIFY2(growth < kRssGrowthBound, qPrintable(QString::number(growth / 1e6) + " MB"));
    }
};

int main(int argc, char** argv) {
    // VTK's widget needs its OpenGL format before the application exists.
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("SeaStateTests");
    QApplication::setApplicationName("seastate-gui-soak");
    const QTemporaryDir settings; // the user's settings stay untouched
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    GuiSoakTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "GuiSoakTest.moc"
