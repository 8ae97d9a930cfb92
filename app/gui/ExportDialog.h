// The export dialog: duration, frame rate, arrays, compression and folder of a time-series export.
#pragma once

#include "ExportJob.h"

#include <QDialog>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;

namespace seastate::app {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    /// Starts with the scenario's output settings and `folder`; the export can start at t = 0 or,
    /// when `shownTime` (s) > 0, at the time the view shows.
    ExportDialog(const core::Scenario& scenario, const QString& folder, double shownTime = 0.0,
                 QWidget* parent = nullptr);

    /// The request the fields describe (scenario as given to the constructor).
    ExportRequest request() const;
    /// Why the fields cannot be exported, or an empty string when they can.
    QString validationError() const;

    void setDirectory(const QString& directory);
    void setDuration(double seconds);
    void setFps(double fps);
    void setForce(bool force);
    /// Starts the export at the time shown (true) or at t = 0 (false).
    void setStartAtShownTime(bool shown);

    /// Refuses bad values with a message instead of closing.
    void accept() override;

private:
    core::Scenario m_scenario;
    QComboBox* m_start = nullptr;
    QDoubleSpinBox* m_duration = nullptr;
    QDoubleSpinBox* m_fps = nullptr;
    std::vector<std::pair<unsigned, QCheckBox*>> m_arrays;
    QComboBox* m_compression = nullptr;
    QLineEdit* m_directory = nullptr;
    QCheckBox* m_force = nullptr;
};

} // namespace seastate::app
