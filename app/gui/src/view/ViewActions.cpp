// The shared actions of the GUI and the menus made of them.
#include <seastate/app/gui/view/KeyTable.h>
#include <seastate/app/gui/view/ViewActions.h>

#include <QAction>
#include <QActionGroup>
#include <QMenu>
#include <QSignalBlocker>
#include <QWidget>

#include <utility>

namespace seastate::app {
namespace {

QAction* checkable(QWidget* window, const QString& text, bool checked,
                   const QKeySequence& shortcut = {}) {
    auto* action = new QAction(text, window);
    action->setCheckable(true);
    action->setChecked(checked);
    action->setShortcut(shortcut);
    window->addAction(action); // its shortcut works wherever the focus is in the window
    return action;
}

void checkData(QActionGroup* group, const QString& value) {
    for (QAction* action : group->actions()) {
        if (action->data().toString() == value) {
            // Not blocked: the group unchecks the others on the action's signals; choices are
            // reported on `triggered`, which setChecked does not emit.
            action->setChecked(true);
        }
    }
}

} // namespace

ViewActions::ViewActions(QWidget* window)
    : QObject(window),
      m_pause(checkable(window, tr("&Pause"), false, QKeySequence(actionKey(KeyAction::Pause)))),
      m_reset(new QAction(tr("&Reset"), window)),
      m_overlays(
          checkable(window, tr("C&harts"), true, QKeySequence(actionKey(KeyAction::Charts)))),
      m_spectrum(checkable(window, tr("&Spectrum chart"), true)),
      m_amplitudes(checkable(window, tr("&Component amplitude charts"), true)),
      m_scalarBar(checkable(window, tr("Scalar &bar"), true)),
      m_resetCamera(new QAction(tr("Reset &camera"), window)),
      m_logScale(checkable(window, tr("Spectrum &log scale"), false)),
      m_fixedRange(checkable(window, tr("Fi&xed colour range"), false)),
      m_resetLayout(new QAction(tr("Reset &layout"), window)), m_fields(new QActionGroup(this)),
      m_colormaps(new QActionGroup(this)), m_spectrumAxes(new QActionGroup(this)) {
    m_reset->setShortcut(QKeySequence(actionKey(KeyAction::Reset)));
    window->addAction(m_reset);
    for (const vis::ColorField field : vis::allColorFields()) {
        QAction* action = m_fields->addAction(QString::fromStdString(vis::fieldTitle(field)));
        action->setCheckable(true);
        action->setData(QString::fromStdString(vis::toString(field)));
        connect(action, &QAction::triggered, this, [this, field] {
            vis::ColoringOptions options = m_coloring;
            options.field = field;
            options.colormap = vis::defaultColormap(field);
            options.automaticRange = true;
            emit coloringChosen(options);
        });
    }
    for (const vis::Colormap colormap : vis::allColormaps()) {
        QAction* action = m_colormaps->addAction(QString::fromStdString(vis::toString(colormap)));
        action->setCheckable(true);
        action->setData(QString::fromStdString(vis::toString(colormap)));
        connect(action, &QAction::triggered, this, [this, colormap] {
            vis::ColoringOptions options = m_coloring;
            options.colormap = colormap;
            emit coloringChosen(options);
        });
    }
    for (const auto& row : core::NameTable<vis::SpectrumAxis>::kTable) {
        QAction* action = m_spectrumAxes->addAction(QString::fromUtf8(row.label));
        action->setCheckable(true);
        action->setChecked(row.value == vis::SpectrumAxis::AngularFrequency);
        action->setData(QString::fromUtf8(row.name));
        connect(action, &QAction::triggered, this,
                [this, axis = row.value] { emit spectrumAxisChosen(axis); });
    }
    m_spectrumAxes->setExclusive(true);
    m_fields->setExclusive(true);
    m_colormaps->setExclusive(true);
    const std::array<std::pair<ViewPreset, QString>, 4> presets{{
        {ViewPreset::Top, tr("&Top view")},
        {ViewPreset::Oblique, tr("&Oblique view")},
        {ViewPreset::Downwind, tr("Looking &downwind")},
        {ViewPreset::Across, tr("&Across the wind")},
    }};
    for (const auto& [preset, text] : presets) {
        auto* action = new QAction(text, window);
        action->setShortcut(QKeySequence(actionKey(static_cast<KeyAction>(
            static_cast<std::size_t>(KeyAction::PresetTop) + presetIndex(preset)))));
        window->addAction(action);
        connect(action, &QAction::triggered, this,
                [this, preset = preset] { emit viewPresetChosen(preset); });
        m_presets.at(presetIndex(preset)) = action;
    }
    connect(m_scalarBar, &QAction::toggled, this, [this](bool visible) {
        vis::ColoringOptions options = m_coloring;
        options.showScalarBar = visible;
        emit coloringChosen(options);
    });
}

void ViewActions::fillViewMenu(QMenu* menu) const {
    menu->addAction(m_overlays);
    menu->addAction(m_spectrum);
    menu->addAction(m_amplitudes);
    menu->addAction(m_logScale);
    QMenu* axes = menu->addMenu(tr("Spectrum &axis"));
    axes->setObjectName("spectrumAxisMenu");
    axes->addActions(m_spectrumAxes->actions());
    menu->addAction(m_scalarBar);
    menu->addAction(m_fixedRange);
    menu->addSeparator();
    QMenu* fields = menu->addMenu(tr("Colour &field"));
    fields->setObjectName("colourFieldMenu");
    fields->addActions(m_fields->actions());
    QMenu* colormaps = menu->addMenu(tr("Colour&map"));
    colormaps->setObjectName("colourmapMenu");
    colormaps->addActions(m_colormaps->actions());
    menu->addAction(m_resetCamera);
    menu->addAction(m_resetLayout);
    QMenu* presets = menu->addMenu(tr("Camera &presets"));
    presets->setObjectName("cameraPresetMenu");
    for (QAction* action : m_presets) {
        presets->addAction(action);
    }
}

void ViewActions::fillSimulationMenu(QMenu* menu) const {
    menu->setObjectName("simulationMenu");
    menu->addAction(m_pause);
    menu->addAction(m_reset);
}

void ViewActions::showColoring(const vis::ColoringOptions& options) {
    m_coloring = options;
    checkData(m_fields, QString::fromStdString(vis::toString(options.field)));
    checkData(m_colormaps, QString::fromStdString(vis::toString(options.colormap)));
    const QSignalBlocker blocker(m_scalarBar);
    m_scalarBar->setChecked(options.showScalarBar);
    const QSignalBlocker rangeBlocker(m_fixedRange);
    m_fixedRange->setChecked(!options.automaticRange);
}

void ViewActions::showOverlays(bool spectrum, bool amplitudes) {
    const QSignalBlocker b1(m_spectrum);
    const QSignalBlocker b2(m_amplitudes);
    const QSignalBlocker b3(m_overlays);
    m_spectrum->setChecked(spectrum);
    m_amplitudes->setChecked(amplitudes);
    m_overlays->setChecked(spectrum || amplitudes);
}

void ViewActions::showPaused(bool paused) {
    m_pause->setChecked(paused); // emits only on a change, which every user of it then follows
}

} // namespace seastate::app
