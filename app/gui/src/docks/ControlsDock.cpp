// The controls dock's widgets and their wiring to its signals.
#include <seastate/app/gui/docks/Beaufort.h>
#include <seastate/app/gui/docks/ControlsDock.h>
#include <seastate/app/gui/docks/NameCombo.h>
#include <seastate/core/common/Compass.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/spectra/Dispersion.h>
#include <seastate/core/spectra/SeaStateTable.h>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDial>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>
#include <climits>

#include <cmath>
#include <initializer_list>

namespace seastate::app {
namespace {

// A form whose fields go under their labels when the dock is too narrow for both on one line, so
// that the side docks can take their share of a small window (DockLayout).
QFormLayout* narrowForm(QWidget* group) {
    auto* form = new QFormLayout(group);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    return form;
}

// The speed slider works in tenths of m/s up to 40 m/s (the spin box goes to the wind limit).
constexpr int kSliderSteps = 400;
constexpr double kSliderMax = 40.0;
constexpr int kMaxInteractiveCells = 1024;
constexpr int kMaxInteractiveLevels = 8;
constexpr double kMaxInteractiveSpacing = 100.0; // (m)

namespace limits = core::limits;

// A wrapping QDial puts its minimum at the bottom and grows clockwise (QDial::valueFromPoint).
// SeaState's directions are seen from above with +x (east) right and +z (south) down
// (docs/directions.md): theta = 0 points right and 90 deg down. So the dial's value is theta turned
// by 270 deg.
int dialValue(int directionDeg) {
    return (directionDeg % 360 + 270) % 360;
}
int dialDirection(int value) {
    return (value % 360 + 90) % 360;
}

QDoubleSpinBox* doubleBox(double lo, double hi, double step, int decimals, const QString& suffix) {
    auto* box = new QDoubleSpinBox;
    box->setRange(lo, hi);
    box->setSingleStep(step);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false);
    return box;
}

QSpinBox* intBox(int lo, int hi, int step) {
    auto* box = new QSpinBox;
    box->setRange(lo, hi);
    box->setSingleStep(step);
    box->setKeyboardTracking(false);
    return box;
}

} // namespace

ControlsDock::ControlsDock(QWidget* parent) : QDockWidget(tr("Controls"), parent) {
    setObjectName("controlsDock");
    auto* content = new QWidget;
    auto* layout = new QVBoxLayout(content);
    layout->addWidget(buildWind());
    layout->addWidget(buildPlayback());
    layout->addWidget(buildColoring());
    layout->addWidget(buildSea());
    layout->addStretch(1);
    addToolTips();
    auto* scroll = new QScrollArea;
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    // Scrolled up and down only: the dock is never narrower than its content, so no control is
    // cut off at the right (its width otherwise follows the window's layout).
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setMinimumWidth(content->minimumSizeHint().width() +
                    scroll->verticalScrollBar()->sizeHint().width());
    setWidget(scroll);
    // Keys belong to the 3D view; the dock's widgets take focus only when clicked.
    for (QWidget* child : content->findChildren<QWidget*>()) {
        child->setFocusPolicy(child->focusPolicy() == Qt::NoFocus ? Qt::NoFocus : Qt::ClickFocus);
    }
}

QWidget* ControlsDock::buildWind() {
    auto* group = new QGroupBox(tr("Wind"));
    auto* form = narrowForm(group);
    m_speedSlider = new QSlider(Qt::Horizontal);
    m_speedSlider->setRange(0, kSliderSteps);
    m_speedSlider->setMinimumWidth(90); // beside the box, not squeezed to a knob
    m_speedBox = doubleBox(limits::kWindSpeed.lo, limits::kWindSpeed.hi, 0.5, 1, tr(" m/s"));
    m_speedBox->setObjectName("windSpeed");
    auto* speedRow = new QHBoxLayout;
    speedRow->addWidget(m_speedSlider, 1);
    speedRow->addWidget(m_speedBox);
    form->addRow(tr("Speed (19.5 m)"), speedRow);
    m_beaufort = new QLabel;
    m_beaufort->setObjectName("beaufort");
    m_seaClass = new QLabel;
    m_seaClass->setObjectName("seaClass");
    form->addRow(tr("Beaufort"), m_beaufort);
    form->addRow(tr("Sea state"), m_seaClass);
    m_directionDial = new QDial;
    m_directionDial->setRange(0, 360); // 360 is 0 again: one degree per degree of arc
    m_directionDial->setWrapping(true);
    m_directionDial->setNotchesVisible(true);
    m_directionDial->setFixedSize(72, 72);
    m_directionDial->setObjectName("windDial");
    m_directionDial->setToolTip(
        tr("Seen from above, north up: 0 deg toward +x (east) on the right, "
           "90 deg toward +z (south) at the bottom"));
    m_directionBox = intBox(0, 359, 5);
    m_directionBox->setWrapping(true);
    m_directionBox->setSuffix(tr(" deg"));
    m_directionBox->setObjectName("windDirection");
    auto* directionRow = new QHBoxLayout;
    directionRow->addWidget(m_directionDial);
    directionRow->addWidget(m_directionBox);
    directionRow->addStretch(1);
    // On two lines: on one it alone made the side docks 480 px wide.
    form->addRow(tr("Toward (deg,\nclockwise from\n+x = east)"), directionRow);
    m_windSource = new QLabel;
    m_windSource->setObjectName("windSource");
    m_windSource->setWordWrap(true);
    m_windSource->hide();
    form->addRow(m_windSource);

    connect(m_speedSlider, &QSlider::valueChanged, this, [this](int value) {
        const double speed = kSliderMax * value / kSliderSteps;
        {
            const QSignalBlocker blocker(m_speedBox);
            m_speedBox->setValue(speed);
        }
        updateWindLabels();
        emit windSpeedEdited(speed);
    });
    connect(m_speedBox, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this](double speed) {
                {
                    const QSignalBlocker blocker(m_speedSlider);
                    m_speedSlider->setValue(static_cast<int>(
                        std::lround(std::min(speed, kSliderMax) / kSliderMax * kSliderSteps)));
                }
                updateWindLabels();
                emit windSpeedEdited(speed);
            });
    connect(m_directionDial, &QDial::valueChanged, this, [this](int value) {
        const int degrees = dialDirection(value);
        {
            const QSignalBlocker blocker(m_directionBox);
            m_directionBox->setValue(degrees);
        }
        emit windDirectionEdited(degrees);
    });
    connect(m_directionBox, qOverload<int>(&QSpinBox::valueChanged), this, [this](int value) {
        {
            const QSignalBlocker blocker(m_directionDial);
            m_directionDial->setValue(dialValue(value));
        }
        emit windDirectionEdited(value);
    });
    return group;
}

QWidget* ControlsDock::buildPlayback() {
    auto* group = new QGroupBox(tr("Playback"));
    auto* form = narrowForm(group);
    m_play = new QPushButton(tr("Pause"));
    m_play->setObjectName("playButton");
    m_play->setCheckable(true);
    m_play->setChecked(true);
    m_reset = new QPushButton(tr("Reset"));
    auto* row = new QHBoxLayout;
    row->addWidget(m_play);
    row->addWidget(m_reset);
    form->addRow(row);
    m_timeScale = doubleBox(limits::kTimeScale.lo, limits::kTimeScale.hi, 0.25, 2, tr(" x"));
    form->addRow(tr("Time scale"), m_timeScale);
    m_choppiness = doubleBox(0.0, 10.0, 0.1, 2, QString());
    form->addRow(tr("Choppiness lambda"), m_choppiness);
    connect(m_play, &QPushButton::toggled, this, [this](bool playing) {
        m_play->setText(playing ? tr("Pause") : tr("Play"));
        emit playToggled(playing);
    });
    connect(m_reset, &QPushButton::clicked, this, &ControlsDock::resetClicked);
    connect(m_timeScale, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            &ControlsDock::timeScaleEdited);
    connect(m_choppiness, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            &ControlsDock::choppinessEdited);
    return group;
}

QWidget* ControlsDock::buildColoring() {
    auto* group = new QGroupBox(tr("Colour"));
    auto* form = narrowForm(group);
    m_field = new QComboBox;
    for (const vis::ColorField field : vis::allColorFields()) {
        m_field->addItem(QString::fromStdString(vis::fieldTitle(field)),
                         QString::fromStdString(vis::toString(field)));
    }
    m_colormap = new QComboBox;
    for (const vis::Colormap colormap : vis::allColormaps()) {
        m_colormap->addItem(QString::fromStdString(vis::toString(colormap)),
                            QString::fromStdString(vis::toString(colormap)));
    }
    m_autoRange = new QCheckBox(tr("automatic"));
    m_rangeMin = doubleBox(-1e4, 1e4, 0.1, 3, QString());
    m_rangeMax = doubleBox(-1e4, 1e4, 0.1, 3, QString());
    // The bounds on a row of their own: beside the check box they made the dock 440 px wide.
    auto* range = new QHBoxLayout;
    range->addWidget(m_rangeMin);
    range->addWidget(m_rangeMax);
    form->addRow(tr("Field"), m_field);
    form->addRow(tr("Colormap"), m_colormap);
    form->addRow(tr("Range"), m_autoRange);
    form->addRow(tr("from, to"), range);
    connect(m_field, qOverload<int>(&QComboBox::activated), this, [this] {
        // A new field gets the map that suits it; the user may change it afterwards.
        const auto field = vis::parseColorField(m_field->currentData().toString().toStdString());
        m_colormap->setCurrentIndex(m_colormap->findData(
            QString::fromStdString(vis::toString(vis::defaultColormap(field)))));
        m_autoRange->setChecked(true);
        emit coloringEdited();
    });
    connect(m_colormap, qOverload<int>(&QComboBox::activated), this, &ControlsDock::coloringEdited);
    connect(m_autoRange, &QCheckBox::toggled, this, [this](bool automatic) {
        m_rangeMin->setEnabled(!automatic);
        m_rangeMax->setEnabled(!automatic);
        emit coloringEdited();
    });
    connect(m_rangeMin, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            &ControlsDock::coloringEdited);
    connect(m_rangeMax, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            &ControlsDock::coloringEdited);
    return group;
}

QWidget* ControlsDock::buildSea() {
    auto* group = new QGroupBox(tr("Sea model (Apply restarts at t = 0)"));
    auto* form = narrowForm(group);
    m_transitionMode = nameCombo<core::TransitionMode>();
    m_transitionRate = doubleBox(1e-5, 1.0, 1e-4, 5, tr(" (m/s)/(m/s)"));
    // A measured sea needs a file: File > Open buoy spectrum makes one.
    m_spectrum = nameCombo<core::SpectrumModel>({core::SpectrumModel::Measured});
    m_spectrum->setToolTip(tr("tma is JONSWAP on finite depth: it needs a depth"));
    m_fetch = doubleBox(limits::kFetch.lo, limits::kFetch.hi, 10000.0, 0, tr(" m"));
    m_fetch->setToolTip(tr("JONSWAP and TMA fetch"));
    m_spreading = nameCombo<core::SpreadingModel>();
    m_spreadingS = doubleBox(0.01, limits::kSpreadingS.hi, 1.0, 2, QString());
    m_spreadingS->setToolTip(tr("cos-2s spreading parameter s"));
    m_directions = intBox(limits::kDirections.lo, limits::kDirections.hi, 1);
    m_depth = doubleBox(0.0, limits::kDepth.hi, 10.0, 2, tr(" m"));
    m_depth->setSpecialValueText(tr("deep water"));
    m_gravity = doubleBox(0.01, limits::kGravity.hi, 0.01, 3, tr(" m/s^2"));
    m_seed = intBox(0, INT_MAX, 1);
    // Grids the GUI can draw at an interactive rate (the limits allow larger for export).
    m_cells = intBox(limits::kGridCells.lo, kMaxInteractiveCells, limits::kGridCells.lo);
    m_levels = intBox(limits::kGridLevels.lo, kMaxInteractiveLevels, 1);
    m_spacing = doubleBox(0.0, kMaxInteractiveSpacing, 0.1, 3, tr(" m"));
    m_spacing->setSpecialValueText(tr("automatic"));
    m_apply = new QPushButton(tr("Apply"));
    m_apply->setObjectName("applySea");
    form->addRow(tr("Transition"), m_transitionMode);
    form->addRow(tr("Rate da0"), m_transitionRate);
    form->addRow(tr("Spectrum"), m_spectrum);
    form->addRow(tr("Fetch"), m_fetch);
    form->addRow(tr("Spreading"), m_spreading);
    form->addRow(tr("Spreading s"), m_spreadingS);
    form->addRow(tr("Directions m"), m_directions);
    form->addRow(tr("Depth"), m_depth);
    form->addRow(tr("Gravity g"), m_gravity);
    form->addRow(tr("Seed"), m_seed);
    form->addRow(tr("Grid cells M"), m_cells);
    form->addRow(tr("Grid levels L"), m_levels);
    form->addRow(tr("Finest spacing"), m_spacing);
    form->addRow(m_apply);
    connect(m_apply, &QPushButton::clicked, this, &ControlsDock::seaSettingsApplied);
    return group;
}

void ControlsDock::addToolTips() {
    const auto tip = [](QWidget* widget, const QString& text) {
        if (widget->toolTip().isEmpty()) {
            widget->setToolTip(text);
        }
    };
    tip(m_speedSlider, tr("Wind speed at 19.5 m above the sea (m/s); [ and ] step it"));
    tip(m_speedBox, tr("Wind speed at 19.5 m above the sea (m/s); [ and ] step it"));
    tip(m_directionDial, tr("The direction the wind blows toward (deg, from +x toward +z)"));
    tip(m_directionBox, tr("The direction the wind blows toward (deg, from +x toward +z)"));
    tip(m_play, tr("Play or pause the simulation (Space)"));
    tip(m_reset, tr("Back to t = 0 with the scenario's wind"));
    tip(m_timeScale, tr("Simulated seconds per second of wall time"));
    tip(m_choppiness,
        tr("Choppiness lambda: scales the waves' horizontal motion (1 = pure Gerstner)"));
    tip(m_field, tr("The field the sea is coloured by"));
    tip(m_colormap, tr("The colours the field is mapped to"));
    tip(m_autoRange, tr("Fit the colour range to the field in view at every frame"));
    tip(m_rangeMin, tr("The field's value at the colormap's first colour"));
    tip(m_rangeMax, tr("The field's value at the colormap's last colour"));
    tip(m_transitionMode, tr("How the components follow a wind change"));
    tip(m_transitionRate, tr("The growth rate da0 of the paper's wind model ((m/s) per m/s)"));
    tip(m_spreading, tr("How the waves' energy spreads over directions around the wind"));
    tip(m_directions, tr("Directions m simulated across the half-plane downwind"));
    tip(m_depth, tr("Water depth (m); 0 is deep water"));
    tip(m_gravity, tr("Gravitational acceleration g (m/s^2)"));
    tip(m_seed, tr("Seed of the components' random phases: the same seed, the same sea"));
    tip(m_cells, tr("Cells M along each side of a grid level"));
    tip(m_levels, tr("Grid levels L around the viewpoint, each twice as coarse (the view adds "
                     "levels to the horizon)"));
    tip(m_spacing, tr("The finest level's spacing (m); automatic follows the shortest wave"));
    tip(m_apply, tr("Restart the sea at t = 0 with these settings"));
}

void ControlsDock::updateWindLabels() {
    const double speed = m_speedBox->value();
    const BeaufortForce force = beaufortForce(speed);
    m_beaufort->setText(tr("%1 (%2)").arg(force.number).arg(QString::fromUtf8(force.name)));
    const core::SeaStateClass& seaClass = core::SeaStateTable::builtin().lookup(speed);
    m_seaClass->setText(
        tr("class %1 (%2)").arg(seaClass.number).arg(QString::fromStdString(seaClass.name)));
}

void ControlsDock::showMeasured(const QString& record, const QString& facts, double directionDeg) {
    m_measured = true;
    {
        const QSignalBlocker b1(m_directionDial);
        const QSignalBlocker b2(m_directionBox);
        const int degrees = static_cast<int>(std::lround(core::wrapDegrees(directionDeg))) % 360;
        m_directionDial->setValue(dialValue(degrees));
        m_directionBox->setValue(degrees);
    }
    for (QWidget* control : std::initializer_list<QWidget*>{m_speedSlider, m_speedBox,
                                                            m_directionDial, m_directionBox}) {
        control->setEnabled(false);
    }
    m_beaufort->setText(tr("- (no wind: a measured sea)"));
    m_seaClass->setText(tr("record %1").arg(record.isEmpty() ? tr("of a table") : record));
    m_windSource->setText(tr("The sea comes from a buoy record (%1), not from a wind: the wind "
                             "controls are off. For a wind sea choose a spectrum under Sea model "
                             "and Apply.")
                              .arg(facts));
    m_windSource->show();
}

void ControlsDock::showWind(double speed, double directionDeg) {
    if (m_measured) {
        m_measured = false;
        for (QWidget* control : std::initializer_list<QWidget*>{m_speedSlider, m_speedBox,
                                                                m_directionDial, m_directionBox}) {
            control->setEnabled(true);
        }
        m_windSource->hide();
    }
    const QSignalBlocker b1(m_speedSlider);
    const QSignalBlocker b2(m_speedBox);
    const QSignalBlocker b3(m_directionDial);
    const QSignalBlocker b4(m_directionBox);
    m_speedBox->setValue(speed);
    m_speedSlider->setValue(
        static_cast<int>(std::lround(std::min(speed, kSliderMax) / kSliderMax * kSliderSteps)));
    const int degrees =
        static_cast<int>(std::lround(std::fmod(std::fmod(directionDeg, 360.0) + 360.0, 360.0))) %
        360;
    m_directionDial->setValue(dialValue(degrees));
    m_directionBox->setValue(degrees);
    updateWindLabels();
}

void ControlsDock::showSeaSettings(const core::Scenario& scenario) {
    const QSignalBlocker b1(m_transitionMode);
    const QSignalBlocker b2(m_transitionRate);
    showName(m_transitionMode, scenario.transition.mode);
    m_transitionRate->setValue(scenario.transition.rate);
    showName(m_spectrum, scenario.sea.spectrum);
    m_fetch->setValue(scenario.sea.fetch);
    showName(m_spreading, scenario.sea.spreading.model);
    m_spreadingS->setValue(scenario.sea.spreading.s);
    m_directions->setValue(scenario.sea.directions);
    m_depth->setValue(std::isfinite(scenario.sea.depth) ? scenario.sea.depth : 0.0);
    m_gravity->setValue(scenario.sea.gravity);
    m_shownSeed = scenario.sea.seed;
    m_seed->setValue(static_cast<int>(std::min<std::uint64_t>(scenario.sea.seed, INT_MAX)));
    m_cells->setValue(scenario.grid.cells);
    m_levels->setValue(scenario.grid.levels);
    m_spacing->setValue(scenario.grid.spacing);
}

core::Scenario ControlsDock::seaSettings(const core::Scenario& base) const {
    core::Scenario s = base;
    s.transition.mode = shownName<core::TransitionMode>(m_transitionMode);
    s.transition.rate = m_transitionRate->value();
    s.sea.spectrum = shownName<core::SpectrumModel>(m_spectrum);
    s.sea.fetch = m_fetch->value();
    s.sea.spreading.model = shownName<core::SpreadingModel>(m_spreading);
    s.sea.spreading.s = m_spreadingS->value();
    s.sea.directions = m_directions->value();
    s.sea.depth = m_depth->value() > 0.0 ? m_depth->value() : core::kDeepWater;
    s.sea.gravity = m_gravity->value();
    const auto shown = static_cast<int>(std::min<std::uint64_t>(m_shownSeed, INT_MAX));
    s.sea.seed =
        m_seed->value() == shown ? m_shownSeed : static_cast<std::uint64_t>(m_seed->value());
    s.grid.cells = m_cells->value();
    s.grid.levels = m_levels->value();
    s.grid.spacing = m_spacing->value();
    return s;
}

void ControlsDock::showColoring(const vis::ColoringOptions& options) {
    const QSignalBlocker b1(m_field);
    const QSignalBlocker b2(m_colormap);
    const QSignalBlocker b3(m_autoRange);
    const QSignalBlocker b4(m_rangeMin);
    const QSignalBlocker b5(m_rangeMax);
    m_field->setCurrentIndex(
        m_field->findData(QString::fromStdString(vis::toString(options.field))));
    m_colormap->setCurrentIndex(
        m_colormap->findData(QString::fromStdString(vis::toString(options.colormap))));
    m_autoRange->setChecked(options.automaticRange);
    m_rangeMin->setValue(options.rangeMin);
    m_rangeMax->setValue(options.rangeMax);
    m_rangeMin->setEnabled(!options.automaticRange);
    m_rangeMax->setEnabled(!options.automaticRange);
}

vis::ColoringOptions ControlsDock::coloring() const {
    vis::ColoringOptions options;
    options.field = vis::parseColorField(m_field->currentData().toString().toStdString());
    options.colormap = vis::parseColormap(m_colormap->currentData().toString().toStdString());
    options.automaticRange = m_autoRange->isChecked();
    options.rangeMin = m_rangeMin->value();
    options.rangeMax = m_rangeMax->value();
    return options;
}

void ControlsDock::showPaused(bool paused) {
    const QSignalBlocker blocker(m_play);
    m_play->setChecked(!paused);
    m_play->setText(paused ? tr("Play") : tr("Pause"));
}

void ControlsDock::usePauseAction(QAction* pause) {
    // One state: the button shows the action, and a click toggles the action.
    connect(pause, &QAction::toggled, this, &ControlsDock::showPaused);
    connect(m_play, &QPushButton::clicked, pause, &QAction::toggle);
    showPaused(pause->isChecked());
}

void ControlsDock::showChoppiness(double lambda) {
    const QSignalBlocker blocker(m_choppiness);
    m_choppiness->setValue(lambda);
}

void ControlsDock::showTimeScale(double scale) {
    const QSignalBlocker blocker(m_timeScale);
    m_timeScale->setValue(scale);
}

double ControlsDock::windSpeed() const {
    return m_speedBox->value();
}

double ControlsDock::windDirectionDeg() const {
    return m_directionBox->value();
}

} // namespace seastate::app
