// The GUI's small dialogs and file writes: choosing files to open or save, a buoy file's record,
// the keyboard help, and writing a scenario or a screenshot. MainWindow decides when.
#pragma once

#include <seastate/core/session/Scenario.h>

#include <QString>

#include <optional>

class QWidget;
class vtkRenderWindow;

namespace seastate::app {

/// A file to open, chosen in `folder` among `filter` (Qt's "Name (*.ext)" syntax); empty when
/// cancelled.
QString askOpenPath(QWidget* parent, const QString& title, const QString& folder,
                    const QString& filter);
/// A file to save, with `suffix` (e.g. "json") added when the name has none; empty when
/// cancelled.
QString askSavePath(QWidget* parent, const QString& title, const QString& folder,
                    const QString& filter, const QString& suffix);
/// Which record of a measured-spectrum file to use ("YYYY-MM-DD hh:mm"; empty for a file of one
/// record); nothing when cancelled. Throws std::exception (naming the line) for a bad file.
std::optional<QString> askBuoyRecord(QWidget* parent, const QString& path);
/// The keyboard table (Help > Keyboard).
void showKeyboardHelp(QWidget* parent);

/// Writes `scenario` as JSON to `path`, atomically (QSaveFile). Throws std::runtime_error when
/// it cannot.
void writeScenarioFile(const QString& path, const core::Scenario& scenario);
/// Saves the 3D view (view = true: its exact pixels) or the whole `window` as PNG. Throws
/// std::runtime_error when it cannot.
void writeScreenshot(const QString& path, bool view, QWidget* window,
                     vtkRenderWindow* renderWindow);

} // namespace seastate::app
