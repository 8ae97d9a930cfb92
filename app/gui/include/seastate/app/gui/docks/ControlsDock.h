// The controls dock: wind, transition, sea model, grid, playback and colouring. It shows values
// and reports edits; MainWindow decides what they do.
#pragma once

#include <seastate/core/session/Scenario.h>
#include <seastate/vis/scene/SeaScene.h>

#include <QDockWidget>

#include <cstdint>

class QAction;
class QCheckBox;
class QComboBox;
class QDial;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;

namespace seastate::app {

class ControlsDock : public QDockWidget {
    Q_OBJECT
public:
    explicit ControlsDock(QWidget* parent = nullptr);

    /// Shows the wind (speed (m/s), direction (deg)) without emitting edits, the wind controls
    /// enabled.
    void showWind(double speed, double directionDeg);
    /// Shows that the sea comes from a measured record (its time and "Hs .. Tp .. from .."), not
    /// from a wind: the wind controls are disabled and a note says how to get a wind sea.
    /// The dial and box show the direction its mean waves travel toward (deg).
    void showMeasured(const QString& record, const QString& facts, double directionDeg);
    /// Whether the wind controls are shown for a measured record (showMeasured).
    bool showingMeasured() const { return m_measured; }
    /// Shows the settings of a scenario that need a restart (transition, spectrum, spreading,
    /// directions, seed, grid) without emitting edits.
    void showSeaSettings(const core::Scenario& scenario);
    void showColoring(const vis::ColoringOptions& options);
    void showPaused(bool paused);
    /// Makes the play/pause button show `pause` (checked = paused) and toggle it when clicked.
    void usePauseAction(QAction* pause);
    void showChoppiness(double lambda);
    void showTimeScale(double scale);

    /// `base` with the restart settings of the dock applied.
    core::Scenario seaSettings(const core::Scenario& base) const;
    vis::ColoringOptions coloring() const;

    double windSpeed() const;
    double windDirectionDeg() const;

signals:
    void windSpeedEdited(double speed);
    void windDirectionEdited(double directionDeg);
    void seaSettingsApplied();
    void choppinessEdited(double lambda);
    void playToggled(bool playing);
    void timeScaleEdited(double scale);
    void resetClicked();
    void coloringEdited();

private:
    QWidget* buildWind();
    QWidget* buildSea();
    QWidget* buildPlayback();
    QWidget* buildColoring();
    /// Says what each control does when the pointer rests on it.
    void addToolTips();
    void updateWindLabels();

    QSlider* m_speedSlider = nullptr;
    QDoubleSpinBox* m_speedBox = nullptr;
    QLabel* m_beaufort = nullptr;
    QLabel* m_seaClass = nullptr;
    QDial* m_directionDial = nullptr;
    QSpinBox* m_directionBox = nullptr;
    QLabel* m_windSource = nullptr; ///< shown for a measured sea
    bool m_measured = false;
    QComboBox* m_transitionMode = nullptr;
    QDoubleSpinBox* m_transitionRate = nullptr;
    QComboBox* m_spectrum = nullptr;
    QDoubleSpinBox* m_fetch = nullptr;
    QComboBox* m_spreading = nullptr;
    QDoubleSpinBox* m_spreadingS = nullptr;
    QSpinBox* m_directions = nullptr;
    QDoubleSpinBox* m_depth = nullptr; // 0 shows "deep water"
    QDoubleSpinBox* m_gravity = nullptr;
    QSpinBox* m_seed = nullptr;
    std::uint64_t m_shownSeed = 1; // kept when the box (limited to int) was not edited
    QSpinBox* m_cells = nullptr;
    QSpinBox* m_levels = nullptr;
    QDoubleSpinBox* m_spacing = nullptr;
    QPushButton* m_apply = nullptr;
    QDoubleSpinBox* m_choppiness = nullptr;
    QPushButton* m_play = nullptr;
    QDoubleSpinBox* m_timeScale = nullptr;
    QPushButton* m_reset = nullptr;
    QComboBox* m_field = nullptr;
    QComboBox* m_colormap = nullptr;
    QCheckBox* m_autoRange = nullptr;
    QDoubleSpinBox* m_rangeMin = nullptr;
    QDoubleSpinBox* m_rangeMax = nullptr;
};

} // namespace seastate::app
