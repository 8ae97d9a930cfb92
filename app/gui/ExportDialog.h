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
    /// Starts with the scenario's output settings and `folder`.
    ExportDialog(const core::Scenario& scenario, const QString& folder, QWidget* parent = nullptr);

    /// The request the fields describe (scenario as given to the constructor).
    ExportRequest request() const;
    /// Why the fields cannot be exported, or an empty string when they can.
    QString validationError() const;

    void setDirectory(const QString& directory);
    void setDuration(double seconds);
    void setFps(double fps);
    void setForce(bool force);

    /// Refuses bad values with a message instead of closing.
    void accept() override;

private:
    core::Scenario m_scenario;
    QDoubleSpinBox* m_duration = nullptr;
    QDoubleSpinBox* m_fps = nullptr;
    std::vector<std::pair<unsigned, QCheckBox*>> m_arrays;
    QComboBox* m_compression = nullptr;
    QLineEdit* m_directory = nullptr;
    QCheckBox* m_force = nullptr;
};

} // namespace seastate::app
