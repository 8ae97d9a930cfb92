// The export dialog: frame grid, time window, frame rate and stride, arrays, compression and folder
// of a time-series export.
#pragma once

#include <seastate/app/gui/files/ExportJob.h>

#include <QDialog>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace seastate::app {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    /// Starts with the scenario's output settings and `folder`; the frames lie on the grid of
    /// `seastate run` (t = n / fps) or, when `shownTime` (s) > 0, on one that starts at the time
    /// the view shows.
    ExportDialog(const core::Scenario& scenario, const QString& folder, double shownTime = 0.0,
                 QWidget* parent = nullptr);

    /// The request the fields describe (scenario as given to the constructor).
    ExportRequest request() const;
    /// Why the fields cannot be exported, or an empty string when they can.
    QString validationError() const;

    /// The frames, size on disk and time the fields give (with a warning when the grid is less
    /// than two peak wavelengths of the sea), as the dialog shows them.
    QString framesText() const;

    void setDirectory(const QString& directory);
    /// The time window (s): frames from the first at or after `from` to the last at or before `to`.
    void setWindow(double from, double to);
    void setFps(double fps);
    void setEvery(int every);
    /// The export's grid: cells M, levels L, finest spacing (m, 0 = automatic).
    void setGrid(int cells, int levels, double spacing);
    void setFixedGrid(bool fixed);
    void setForce(bool force);
    /// Puts the frames on a grid from the time shown, and the window's start there (true), or on
    /// the grid of `seastate run` (false).
    void setStartAtShownTime(bool shown);

    /// Refuses bad values with a message instead of closing.
    void accept() override;

private:
    /// The frames the fields give, in words.
    void showFrames();

    core::Scenario m_scenario;
    double m_shownTime = 0.0;
    QComboBox* m_grid = nullptr;
    QDoubleSpinBox* m_from = nullptr;
    QDoubleSpinBox* m_to = nullptr;
    QDoubleSpinBox* m_fps = nullptr;
    QSpinBox* m_every = nullptr;
    QLabel* m_frames = nullptr;
    std::vector<std::pair<unsigned, QCheckBox*>> m_arrays;
    QComboBox* m_compression = nullptr;
    QSpinBox* m_cells = nullptr;
    QSpinBox* m_levels = nullptr;
    QDoubleSpinBox* m_spacing = nullptr;
    QCheckBox* m_fixedGrid = nullptr;
    QLineEdit* m_directory = nullptr;
    QCheckBox* m_force = nullptr;
};

} // namespace seastate::app
