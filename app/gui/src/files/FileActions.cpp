// The File menu's commands and their dialogs.
#include <seastate/app/gui/files/ExportDialog.h>
#include <seastate/app/gui/files/ExportRunner.h>
#include <seastate/app/gui/files/FileActions.h>
#include <seastate/app/gui/window/GuiDialogs.h>
#include <seastate/app/measured/MeasuredFiles.h>
#include <seastate/app/scenario/ScenarioJson.h>

#include <QDir>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenu>
#include <QSettings>
#include <QVariant>
#include <QWidget>

#include <exception>
#include <optional>

namespace seastate::app {

FileActions::FileActions(SimulationController& controller, ExportRunner& exporter,
                         vtkRenderWindow* renderWindow, QWidget* window)
    : QObject(window), m_controller(controller), m_exporter(exporter), m_renderWindow(renderWindow),
      m_window(window) {}

void FileActions::fillFileMenu(QMenu* menu, QMenu* saveChart) {
    menu->addAction(tr("&Open scenario..."), this, &FileActions::openScenarioDialog,
                    QKeySequence::Open);
    QMenu* recent = menu->addMenu(tr("Open &recent"));
    recent->setObjectName("recentScenarios");
    connect(recent, &QMenu::aboutToShow, this, [this, recent] { fillRecentMenu(recent); });
    fillRecentMenu(recent);
    menu->addAction(tr("Open &buoy spectrum..."), this, &FileActions::openBuoyDialog,
                    QKeySequence(tr("Ctrl+B")));
    menu->addAction(tr("&Save scenario..."), this, &FileActions::saveScenarioDialog,
                    QKeySequence::Save);
    menu->addAction(tr("Save sessio&n..."), this, &FileActions::saveSessionDialog,
                    QKeySequence(tr("Ctrl+Shift+S")));
    menu->addSeparator();
    menu->addAction(
        tr("&Export time series..."), this, [this] { exportDialog(); }, QKeySequence(tr("Ctrl+E")));
    menu->addAction(
        tr("Save screenshot of the &view..."), this, [this] { screenshotDialog(true); },
        QKeySequence(tr("Ctrl+P")));
    menu->addAction(tr("Save screenshot of the &window..."), this,
                    [this] { screenshotDialog(false); });
    menu->addMenu(saveChart);
    menu->addSeparator();
    menu->addAction(tr("&Quit"), m_window, &QWidget::close, QKeySequence::Quit);
}

bool FileActions::guarded(const QString& title, const std::function<void()>& work) {
    try {
        work();
        return true;
    } catch (const std::exception& error) {
        emit failed(title, QString::fromStdString(error.what()));
        return false;
    }
}

void FileActions::remember(const QString& path) {
    m_lastFolder = QFileInfo(path).absolutePath();
}

bool FileActions::loadScenario(const QString& path) {
    if (!load(tr("Open scenario"), path, [&] { return loadScenarioFile(path.toStdString()); })) {
        return false;
    }
    rememberScenario(path);
    return true;
}

QStringList FileActions::recentScenarios() {
    return QSettings().value("files/recentScenarios").toStringList().mid(0, kMaxRecent);
}

void FileActions::rememberScenario(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList recent = recentScenarios();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    QSettings().setValue("files/recentScenarios", QVariant(recent.mid(0, kMaxRecent)));
}

void FileActions::fillRecentMenu(QMenu* menu) {
    menu->clear();
    const QStringList recent = recentScenarios();
    for (int i = 0; i < recent.size(); ++i) {
        const QString& path = recent[i];
        QAction* action = menu->addAction(tr("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()),
                                          this, [this, path] { loadScenario(path); });
        action->setToolTip(path);
        action->setStatusTip(path);
    }
    menu->setEnabled(!recent.isEmpty());
}

bool FileActions::loadBuoySpectrum(const QString& path, const QString& record) {
    return load(tr("Open buoy spectrum"), path,
                [&] { return measuredScenario(path.toStdString(), record.toStdString()); });
}

bool FileActions::load(const QString& title, const QString& path,
                       const std::function<core::Scenario()>& read) {
    if (!guarded(title, [&] { m_controller.load(read()); })) {
        return false;
    }
    remember(path);
    emit loaded(path);
    return true;
}

bool FileActions::saveScenario(const QString& path) {
    if (!guarded(tr("Save scenario"), [&] { writeScenarioFile(path, m_controller.scenario()); })) {
        return false;
    }
    remember(path);
    return true;
}

bool FileActions::saveSession(const QString& path) {
    if (!guarded(tr("Save session"),
                 [&] { writeScenarioFile(path, m_controller.session().scenario()); })) {
        return false;
    }
    remember(path);
    return true;
}

bool FileActions::saveScreenshot(const QString& path, bool view) {
    if (!guarded(tr("Screenshot"),
                 [&] { writeScreenshot(path, view, m_window, m_renderWindow); })) {
        return false;
    }
    remember(path);
    return true;
}

void FileActions::openScenarioDialog() {
    const QString path = askOpenPath(m_window, tr("Open scenario"), m_lastFolder,
                                     tr("Scenarios (*.json);;All files (*)"));
    if (!path.isEmpty()) {
        loadScenario(path);
    }
}

void FileActions::openBuoyDialog() {
    const QString path = askOpenPath(
        m_window, tr("Open buoy spectrum"), m_lastFolder,
        tr("NDBC spectra (*.data_spec *.txt *.txt.gz *.gz);;CSV tables (*.csv);;All files (*)"));
    if (path.isEmpty()) {
        return;
    }
    std::optional<QString> record;
    if (guarded(tr("Open buoy spectrum"), [&] { record = askBuoyRecord(m_window, path); }) &&
        record) {
        loadBuoySpectrum(path, *record);
    }
}

void FileActions::saveSessionDialog() {
    const QString path = askSavePath(m_window, tr("Save session"), m_lastFolder,
                                     tr("Scenarios (*.json)"), QStringLiteral("json"));
    if (!path.isEmpty()) {
        saveSession(path);
    }
}

void FileActions::saveScenarioDialog() {
    const QString path = askSavePath(m_window, tr("Save scenario"), m_lastFolder,
                                     tr("Scenarios (*.json)"), QStringLiteral("json"));
    if (!path.isEmpty()) {
        saveScenario(path);
    }
}

void FileActions::screenshotDialog(bool view) {
    const QString path = askSavePath(m_window, tr("Save screenshot"), m_lastFolder,
                                     tr("PNG images (*.png)"), QStringLiteral("png"));
    if (!path.isEmpty()) {
        saveScreenshot(path, view);
    }
}

void FileActions::exportFrameDialog() {
    exportDialog(true);
}

void FileActions::exportDialog(bool shownFrame) {
    if (m_exporter.running()) {
        emit failed(tr("Export"), tr("An export is already running."));
        return;
    }
    const core::SeaSession& session = m_controller.session();
    ExportDialog dialog(session.scenario(),
                        QDir(m_lastFolder.isEmpty() ? QDir::homePath() : m_lastFolder)
                            .filePath(QStringLiteral("seastate-export")),
                        session.time(), m_window);
    if (shownFrame) {
        dialog.setStartAtShownTime(true);
        dialog.setWindow(session.time(), session.time());
    }
    if (dialog.exec() == QDialog::Accepted) {
        remember(dialog.request().directory);
        m_exporter.start(exportOfSession(dialog.request(), session));
    }
}

} // namespace seastate::app
