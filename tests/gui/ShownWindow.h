// The GUI tests' window: a MainWindow on a scenario, shown at a size and past its first frame.
#pragma once

#include <seastate/app/gui/window/MainWindow.h>

#include <QSize>
#include <QTest>

#include <memory>

namespace seastate::test {

/// Null when the window was never exposed (QVERIFY it).
inline std::unique_ptr<app::MainWindow> shownWindow(const core::Scenario& scenario,
                                                    QSize size = QSize(1280, 800)) {
    auto window = std::make_unique<app::MainWindow>(scenario);
    window->resize(size);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) {
        return nullptr;
    }
    window->frame();
    return window;
}

} // namespace seastate::test
