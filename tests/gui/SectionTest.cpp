// The 3D view's vertical section (QTest): off by default, View > Vertical section shows the water
// under the viewpoint along the wind over the sea, coloured by speed or dynamic pressure, and
// follows the frames; unchecked it is gone.
#include "ShownWindow.h"

#include <seastate/app/gui/view/SectionPresenter.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/MainWindowParts.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QImage>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkRenderer.h>

#include <cmath>
#include <cstdlib>

using namespace seastate;

namespace {

/// Share of pixels that differ by more than 24 in a channel.
double differentShare(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) {
        return 1.0;
    }
    long long different = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const QColor p = a.pixelColor(x, y);
            const QColor q = b.pixelColor(x, y);
            different +=
                (std::abs(p.red() - q.red()) > 24 || std::abs(p.green() - q.green()) > 24 ||
                 std::abs(p.blue() - q.blue()) > 24)
                    ? 1
                    : 0;
        }
    }
    return static_cast<double>(different) / (a.width() * a.height());
}

} // namespace

class SectionTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        QSettings().clear();
        m_window = test::shownWindow(core::Scenario{}, QSize(1024, 700));
        QVERIFY(m_window);
    }
    void cleanup() { m_window.reset(); }

    void offByDefaultThenShownFollowsAndHides() {
        app::SectionPresenter* section = m_window->parts().section;
        QVERIFY(section != nullptr);
        QVERIFY(!section->toggle()->isChecked());
        QVERIFY(!section->view().visible());
        QCOMPARE(section->view().renderer()->GetDraw(), 0);
        m_actionsPause();
        // Looking across the wind: the section along it is seen broadside.
        m_window->actions()->viewPreset(app::ViewPreset::Across)->trigger();
        const QImage without = grab();

        section->toggle()->trigger();
        QVERIFY(section->view().visible());
        m_window->frame();
        vtkDataSet* sheet = section->view().sheetActor()->GetMapper()->GetInput();
        QCOMPARE(sheet->GetNumberOfPoints(), vtkIdType{61 * 16});
        double lo = 0.0, hi = 0.0;
        section->view().currentRange(lo, hi);
        QCOMPARE(lo, 0.0);
        QVERIFY(hi > 0.05); // the default 8 to 14 m/s sea moves its water
        // The section lies along the wind (0 deg: +x) through the viewpoint.
        double bounds[6];
        sheet->GetBounds(bounds);
        QVERIFY(bounds[1] - bounds[0] >= 50.0);
        QVERIFY(bounds[5] - bounds[4] < 1e-6);
        QVERIFY(bounds[2] < -5.0 && bounds[3] > -1.0);
        const QImage with = grab();
        saveShot(with, "section-speed.png");
        QVERIFY2(differentShare(without, with) > 0.02, "the section shows over the sea");

        section->byPressure()->trigger();
        m_window->frame();
        section->view().currentRange(lo, hi);
        QCOMPARE(lo, -hi);
        QVERIFY(hi > 50.0);
        const QImage pressure = grab();
        saveShot(pressure, "section-pressure.png");
        QVERIFY(differentShare(with, pressure) > 0.01);

        section->toggle()->trigger();
        QVERIFY(!section->view().visible());
        QCOMPARE(section->view().renderer()->GetDraw(), 0);
        QVERIFY(differentShare(without, grab()) < 0.01);
    }

private:
    /// Pauses the sea so that the screenshots compare the same surface.
    void m_actionsPause() {
        QAction* pause = m_window->actions()->pause();
        if (!pause->isChecked()) {
            pause->trigger();
        }
        m_window->frame();
    }
    QImage grab() {
        m_window->frame();
        return m_window->parts().view->grabFramebuffer();
    }
    static void saveShot(const QImage& image, const char* name) {
        const char* dir = std::getenv("SEASTATE_SCREENSHOT_DIR");
        if (dir != nullptr) {
            image.save(QDir(dir).filePath(name));
        }
    }

    std::unique_ptr<app::MainWindow> m_window;
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("SeaStateTests");
    QApplication::setApplicationName("seastate-section-tests");
    const QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    SectionTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "SectionTest.moc"
