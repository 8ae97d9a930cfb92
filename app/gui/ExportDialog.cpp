// The export dialog's fields and their checks.
#include "ExportDialog.h"

#include "NameCombo.h"

#include <seastate/core/Limits.h>
#include <seastate/vis/ParallelExport.h>
#include <seastate/vis/SurfaceArrays.h>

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
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>

namespace seastate::app {
namespace {
constexpr int kMaxFrames = core::limits::kMaxGuiExportFrames;
} // namespace

ExportDialog::ExportDialog(const core::Scenario& scenario, const QString& folder, double shownTime,
                           QWidget* parent)
    : QDialog(parent), m_scenario(scenario) {
    setWindowTitle(tr("Export time series"));
    auto* form = new QFormLayout(this);
    m_start = new QComboBox;
    m_start->addItem(tr("t = 0 s (replay from the start)"), 0.0);
    if (shownTime > 0.0) {
        m_start->addItem(tr("t = %1 s (the time shown)").arg(shownTime, 0, 'f', 2), shownTime);
    }
    form->addRow(tr("Start"), m_start);
    m_duration = new QDoubleSpinBox;
    m_duration->setRange(0.0, 1e6);
    m_duration->setDecimals(2);
    m_duration->setSuffix(tr(" s"));
    m_duration->setValue(scenario.output.duration);
    m_fps = new QDoubleSpinBox;
    m_fps->setRange(0.0, core::limits::kFps.hi);
    m_fps->setDecimals(2);
    m_fps->setSuffix(tr(" frames/s"));
    m_fps->setValue(scenario.output.fps);
    form->addRow(tr("Duration (simulated)"), m_duration);
    form->addRow(tr("Frame rate"), m_fps);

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
    r.start = m_start->currentData().toDouble();
    r.duration = m_duration->value();
    r.fps = m_fps->value();
    for (const auto& [flag, box] : m_arrays) {
        r.arrays |= box->isChecked() ? flag : 0U;
    }
    r.compression = shownName<vis::Compression>(m_compression);
    r.force = m_force->isChecked();
    return r;
}

QString ExportDialog::validationError() const {
    const ExportRequest r = request();
    if (!(r.duration > 0.0)) {
        return tr("The duration must be more than 0 s.");
    }
    if (!(r.fps > 0.0)) {
        return tr("The frame rate must be more than 0 frames/s.");
    }
    const double frames = vis::exportFrameCount(r.duration, r.fps);
    if (frames > kMaxFrames) {
        return tr("%1 frames is more than the %2 an export may write; shorten the duration or "
                  "lower the frame rate.")
            .arg(frames, 0, 'f', 0)
            .arg(kMaxFrames);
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

void ExportDialog::setDirectory(const QString& directory) {
    m_directory->setText(directory);
}
void ExportDialog::setDuration(double seconds) {
    m_duration->setValue(seconds);
}
void ExportDialog::setFps(double fps) {
    m_fps->setValue(fps);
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
    m_start->setCurrentIndex(shown && m_start->count() > 1 ? 1 : 0);
}

} // namespace seastate::app
