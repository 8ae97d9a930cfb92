// The export dialog's fields and their checks.
#include <seastate/app/gui/docks/NameCombo.h>
#include <seastate/app/gui/files/ExportDialog.h>
#include <seastate/core/common/Limits.h>
#include <seastate/vis/datasets/SurfaceArrays.h>
#include <seastate/vis/export/ExportEstimate.h>
#include <seastate/vis/export/ParallelExport.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>

#include <algorithm>
#include <exception>

namespace seastate::app {
namespace {
constexpr int kMaxFrames = core::limits::kMaxGuiExportFrames;
} // namespace

ExportDialog::ExportDialog(const core::Scenario& scenario, const QString& folder, double shownTime,
                           QWidget* parent)
    : QDialog(parent), m_scenario(scenario) {
    setWindowTitle(tr("Export time series"));
    auto* form = new QFormLayout(this);
    m_grid = new QComboBox;
    m_grid->addItem(tr("t = n / fps, as seastate run"), 0.0);
    if (shownTime > 0.0) {
        m_grid->addItem(tr("t = %1 s + n / fps, from the time shown").arg(shownTime, 0, 'f', 2),
                        shownTime);
    }
    form->addRow(tr("Frame times"), m_grid);
    const auto timeBox = [](double value) {
        auto* box = new QDoubleSpinBox;
        box->setRange(0.0, core::limits::kWindTime.hi);
        box->setDecimals(2);
        box->setSuffix(tr(" s"));
        box->setValue(value);
        return box;
    };
    m_from = timeBox(0.0);
    m_to = timeBox(scenario.output.duration);
    auto* window = new QHBoxLayout;
    window->addWidget(new QLabel(tr("from")));
    window->addWidget(m_from, 1);
    window->addWidget(new QLabel(tr("to")));
    window->addWidget(m_to, 1);
    form->addRow(tr("Simulated time"), window);
    m_fps = new QDoubleSpinBox;
    m_fps->setRange(0.0, core::limits::kFps.hi);
    m_fps->setDecimals(2);
    m_fps->setSuffix(tr(" frames/s"));
    m_fps->setValue(scenario.output.fps);
    form->addRow(tr("Frame rate"), m_fps);
    m_every = new QSpinBox;
    m_every->setRange(1, kMaxFrames);
    m_every->setPrefix(tr("every "));
    m_every->setSuffix(tr(" frame(s)"));
    form->addRow(tr("Write"), m_every);
    m_frames = new QLabel;
    m_frames->setTextFormat(Qt::RichText);
    m_frames->setWordWrap(true);
    form->addRow(tr("Frames"), m_frames);

    auto* arrays = new QGridLayout;
    int column = 0;
    for (const unsigned flag :
         {vis::kArrayDisplacement, vis::kArrayHeight, vis::kArrayHorizontalDisplacement,
          vis::kArrayJacobian, vis::kArrayNormals, vis::kArrayRestPosition}) {
        const std::string name = vis::surfaceArrayName(static_cast<vis::SurfaceArray>(flag));
        auto* box = new QCheckBox(QString::fromStdString(name));
        bool wanted = false;
        for (const std::string& chosen : scenario.output.arrays) {
            wanted = wanted || chosen == name;
        }
        box->setChecked(wanted);
        arrays->addWidget(box, column / 3, column % 3);
        m_arrays.emplace_back(flag, box);
        ++column;
    }
    form->addRow(tr("Point arrays"), arrays);

    m_compression = nameCombo<vis::Compression>();
    showName(m_compression, scenario.output.compression);
    form->addRow(tr("Compression"), m_compression);

    m_cells = new QSpinBox;
    m_cells->setRange(core::limits::kGridCells.lo, core::limits::kGridCells.hi);
    m_cells->setSingleStep(2);
    m_cells->setValue(scenario.grid.cells);
    m_levels = new QSpinBox;
    m_levels->setRange(core::limits::kGridLevels.lo, core::limits::kGridLevels.hi);
    m_levels->setValue(scenario.grid.levels);
    m_spacing = new QDoubleSpinBox;
    m_spacing->setRange(0.0, core::limits::kGridSpacing.hi);
    m_spacing->setDecimals(3);
    m_spacing->setSuffix(tr(" m"));
    m_spacing->setSpecialValueText(tr("automatic"));
    m_spacing->setValue(scenario.grid.spacing);
    auto* grid = new QHBoxLayout;
    grid->addWidget(new QLabel(tr("cells")));
    grid->addWidget(m_cells, 1);
    grid->addWidget(new QLabel(tr("levels")));
    grid->addWidget(m_levels, 1);
    grid->addWidget(new QLabel(tr("spacing")));
    grid->addWidget(m_spacing, 1);
    form->addRow(tr("Grid"), grid);
    m_fixedGrid = new QCheckBox(tr("Fixed analysis grid (stays where the view shows it)"));
    m_fixedGrid->setToolTip(tr("The grid does not follow the viewpoint path and keeps one spacing "
                               "instead of following the sea, so that ParaView's probes stay in "
                               "place"));
    form->addRow(m_fixedGrid);

    m_directory = new QLineEdit(folder);
    auto* browse = new QPushButton(tr("Browse..."));
    auto* row = new QHBoxLayout;
    row->addWidget(m_directory, 1);
    row->addWidget(browse);
    form->addRow(tr("Folder"), row);
    m_force = new QCheckBox(tr("Replace the series in a folder that is not empty"));
    form->addRow(m_force);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
    connect(m_grid, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        const double origin = m_grid->currentData().toDouble();
        m_from->setValue(std::max(m_from->value(), origin));
        if (m_to->value() < m_from->value()) {
            m_to->setValue(m_from->value() + m_scenario.output.duration);
        }
        showFrames();
    });
    for (QDoubleSpinBox* box : {m_from, m_to, m_fps}) {
        connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                &ExportDialog::showFrames);
    }
    for (QSpinBox* box : {m_every, m_cells, m_levels}) {
        connect(box, qOverload<int>(&QSpinBox::valueChanged), this, &ExportDialog::showFrames);
    }
    connect(m_spacing, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            &ExportDialog::showFrames);
    connect(m_compression, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &ExportDialog::showFrames);
    for (const auto& [flag, box] : m_arrays) {
        connect(box, &QCheckBox::toggled, this, &ExportDialog::showFrames);
    }
    connect(m_fixedGrid, &QCheckBox::toggled, this, &ExportDialog::showFrames);
    showFrames();
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString chosen =
            QFileDialog::getExistingDirectory(this, tr("Export folder"), m_directory->text());
        if (!chosen.isEmpty()) {
            m_directory->setText(chosen);
        }
    });
}

ExportRequest ExportDialog::request() const {
    ExportRequest r;
    r.scenario = m_scenario;
    r.directory = m_directory->text().trimmed();
    r.origin = m_grid->currentData().toDouble();
    r.from = m_from->value();
    r.to = m_to->value();
    r.fps = m_fps->value();
    r.every = m_every->value();
    for (const auto& [flag, box] : m_arrays) {
        r.arrays |= box->isChecked() ? flag : 0U;
    }
    r.compression = shownName<vis::Compression>(m_compression);
    r.grid = core::GridSettings{m_cells->value(), m_levels->value(), m_spacing->value()};
    r.fixedGrid = m_fixedGrid->isChecked();
    r.force = m_force->isChecked();
    return r;
}

QString ExportDialog::validationError() const {
    const ExportRequest r = request();
    if (!(r.fps > 0.0)) {
        return tr("The frame rate must be more than 0 frames/s.");
    }
    const double frames = exportFrames(r).frames;
    if (frames < 1.0) {
        return tr("No frame lies between %1 s and %2 s; widen the window.")
            .arg(r.from, 0, 'f', 2)
            .arg(r.to, 0, 'f', 2);
    }
    if (frames > kMaxFrames) {
        return tr("%1 frames is more than the %2 an export may write; shorten the window, write "
                  "fewer of its frames or lower the frame rate.")
            .arg(frames, 0, 'f', 0)
            .arg(kMaxFrames);
    }
    core::Scenario scenario = r.scenario;
    scenario.grid = *r.grid;
    try {
        scenario.validate();
    } catch (const std::exception& error) {
        return QString::fromStdString(error.what());
    }
    if (r.directory.isEmpty()) {
        return tr("Choose a folder to export to.");
    }
    const QFileInfo info(r.directory);
    if (info.exists() && !info.isDir()) {
        return tr("%1 is a file, not a folder.").arg(r.directory);
    }
    if (info.isDir() && !QDir(r.directory).isEmpty() && !r.force) {
        return tr("%1 is not empty; tick \"Replace\" to overwrite its series.").arg(r.directory);
    }
    return {};
}

QString ExportDialog::framesText() const {
    return m_frames->text();
}

void ExportDialog::setDirectory(const QString& directory) {
    m_directory->setText(directory);
}
void ExportDialog::setWindow(double from, double to) {
    m_from->setValue(from);
    m_to->setValue(to);
}
void ExportDialog::setFps(double fps) {
    m_fps->setValue(fps);
}
void ExportDialog::setEvery(int every) {
    m_every->setValue(every);
}
void ExportDialog::setGrid(int cells, int levels, double spacing) {
    m_cells->setValue(cells);
    m_levels->setValue(levels);
    m_spacing->setValue(spacing);
}
void ExportDialog::setFixedGrid(bool fixed) {
    m_fixedGrid->setChecked(fixed);
}
void ExportDialog::setForce(bool force) {
    m_force->setChecked(force);
}

void ExportDialog::accept() {
    const QString error = validationError();
    if (!error.isEmpty()) {
        QMessageBox::warning(this, tr("Export"), error);
        return;
    }
    QDialog::accept();
}

void ExportDialog::setStartAtShownTime(bool shown) {
    m_grid->setCurrentIndex(shown && m_grid->count() > 1 ? 1 : 0);
}

void ExportDialog::showFrames() {
    const ExportRequest r = request();
    const ExportFrames frames = exportFrames(r);
    if (!(r.fps > 0.0) || frames.frames < 1.0) {
        m_frames->setText(tr("none in this window"));
        return;
    }
    const auto last = static_cast<long long>(frames.frames) - 1;
    QString text = tr("%1, at t = %2 ... %3 s")
                       .arg(frames.frames, 0, 'f', 0)
                       .arg(frames.clock.time(0), 0, 'f', 2)
                       .arg(frames.clock.time(last), 0, 'f', 2);
    // The estimate of `seastate run --dry-run` (vis::estimateExport), for the fields' grid.
    vis::ExportPlan plan;
    plan.frames = static_cast<long long>(std::min(frames.frames, 1.0e15));
    plan.firstTime = frames.clock.time(0);
    plan.lastTime = frames.clock.time(last);
    plan.arrays = vis::surfaceArrayNames(r.arrays);
    plan.compression = r.compression;
    plan.gridFollowsSea = !r.fixedGrid; // a fixed grid keeps one spacing (docs/grid.md)
    try {
        core::Scenario scenario = r.scenario;
        scenario.grid = *r.grid;
        scenario.validate();
        const vis::ExportEstimate estimate = vis::estimateExport(scenario, scenario.grid, plan);
        text += tr("<br>about %1 MB on disk and %2 s to write (on a 2-core machine)")
                    .arg(estimate.diskBytes / 1.0e6, 0, 'f', 1)
                    .arg(estimate.seconds, 0, 'f', 0);
        if (estimate.coverage.tooSmall()) {
            text +=
                tr("<br><font color=\"#b00020\">The grid covers %1 m, less than two peak "
                   "wavelengths (2 x %2 m) of the wind at t = %3 s: add levels or cells.</font>")
                    .arg(estimate.coverage.gridSide, 0, 'f', 0)
                    .arg(estimate.coverage.peakWavelength, 0, 'f', 0)
                    .arg(estimate.coverage.peakWavelengthTime, 0, 'g', 6);
        }
    } catch (const std::exception&) {
        // The grid fields are out of range: validationError() says so.
    }
    m_frames->setText(text);
}

} // namespace seastate::app
