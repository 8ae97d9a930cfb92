// The GUI's shared actions: one QAction each for pause, reset, the overlays and every colour
// choice, used alike by the menus, the controls dock's buttons and the keyboard, so each state
// lives in one place.
#pragma once

#include <seastate/app/gui/view/CameraMath.h>
#include <seastate/vis/charts/SpectrumAxis.h>
#include <seastate/vis/scene/Colormaps.h>
#include <seastate/vis/scene/SeaScene.h>

#include <QObject>

#include <array>

class QAction;
class QActionGroup;
class QMenu;
class QWidget;

namespace seastate::app {

class ViewActions : public QObject {
    Q_OBJECT
public:
    /// Creates the actions as children of `window`, whose shortcuts they are (Space, R, F).
    explicit ViewActions(QWidget* window);

    /// Adds the View menu's entries (overlays, scalar bar, colour field and colormap submenus,
    /// camera reset and the view presets) to `menu`.
    void fillViewMenu(QMenu* menu) const;
    /// Adds pause and reset to `menu`.
    void fillSimulationMenu(QMenu* menu) const;

    /// Ticks the field, the colormap, the scalar bar and the fixed range of `options`, without
    /// emitting.
    void showColoring(const vis::ColoringOptions& options);
    /// Checks the overlay actions, without emitting.
    void showOverlays(bool spectrum, bool amplitudes);
    /// Checks the pause action; the dock's button follows it.
    void showPaused(bool paused);

    QAction* pause() const { return m_pause; }
    QAction* reset() const { return m_reset; }
    /// Both overlays at once (F): checked while either is shown.
    QAction* overlays() const { return m_overlays; }
    QAction* spectrumOverlay() const { return m_spectrum; }
    QAction* amplitudeOverlay() const { return m_amplitudes; }
    QAction* scalarBar() const { return m_scalarBar; }
    /// A logarithmic y axis for the spectrum chart (checkable).
    QAction* spectrumLogScale() const { return m_logScale; }
    /// Checked: the colour range stays what it was when ticked; unchecked: it follows each frame.
    QAction* fixedColourRange() const { return m_fixedRange; }
    /// Puts the docks back where and how large they are by default.
    QAction* resetLayout() const { return m_resetLayout; }
    QAction* resetCamera() const { return m_resetCamera; }
    /// The view presets (keys 1 to 4: top, oblique, downwind, across the wind).
    QAction* viewPreset(ViewPreset preset) const { return m_presets.at(presetIndex(preset)); }
    const std::array<QAction*, 4>& viewPresets() const { return m_presets; }
    /// Exclusive and checkable: the current field and colormap are the checked ones.
    QActionGroup* fields() const { return m_fields; }
    QActionGroup* colormaps() const { return m_colormaps; }
    /// Exclusive and checkable: the spectrum chart's x axis (w, f or T); emits spectrumAxisChosen.
    QActionGroup* spectrumAxes() const { return m_spectrumAxes; }

signals:
    /// The colouring a menu choice asks for: the shown one (showColoring) with the field (and its
    /// default colormap, automatic range), the colormap or the scalar bar changed.
    void coloringChosen(const vis::ColoringOptions& options);
    /// A view preset was chosen (menu or key).
    void viewPresetChosen(seastate::app::ViewPreset preset);
    /// The spectrum chart's x axis was chosen in the menu.
    void spectrumAxisChosen(seastate::vis::SpectrumAxis axis);

private:
    static std::size_t presetIndex(ViewPreset preset) { return static_cast<std::size_t>(preset); }

    QAction* m_pause;
    QAction* m_reset;
    QAction* m_overlays;
    QAction* m_spectrum;
    QAction* m_amplitudes;
    QAction* m_scalarBar;
    QAction* m_resetCamera;
    QAction* m_logScale;
    QAction* m_fixedRange;
    QAction* m_resetLayout;
    QActionGroup* m_fields;
    QActionGroup* m_colormaps;
    QActionGroup* m_spectrumAxes;
    std::array<QAction*, 4> m_presets{};
    vis::ColoringOptions m_coloring; ///< as last shown
};

} // namespace seastate::app
