// The main() of a QTest executable of the GUI: the GL surface format set before QApplication
// (VTK's Qt rule), the tests' own organisation and application names, and settings kept in a
// temporary folder so that no test reads or writes a person's settings.
#pragma once

#include <QApplication>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>

namespace seastate::test {

/// Runs the test functions of `Test` (a QObject with private slots) as QTest::qExec does.
template <typename Test>
int runGuiTests(int argc, char** argv, const char* applicationName) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("SeaStateTests");
    QApplication::setApplicationName(applicationName);
    const QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    Test test;
    return QTest::qExec(&test, argc, argv);
}

} // namespace seastate::test
