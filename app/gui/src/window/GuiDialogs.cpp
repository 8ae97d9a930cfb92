// File choosers, the buoy record chooser, the keyboard help and the writes behind Save.
#include <seastate/app/gui/view/KeyTable.h>
#include <seastate/app/gui/window/GuiDialogs.h>
#include <seastate/app/measured/MeasuredFiles.h>
#include <seastate/app/measured/RecordSummary.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/vis/scene/RenderUtils.h>

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMessageBox>
#include <QSaveFile>
#include <QStringList>
#include <QWidget>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>

#include <stdexcept>
#include <string>

namespace seastate::app {

QString askOpenPath(QWidget* parent, const QString& title, const QString& folder,
                    const QString& filter) {
    return QFileDialog::getOpenFileName(parent, title, folder, filter);
}

QString askSavePath(QWidget* parent, const QString& title, const QString& folder,
                    const QString& filter, const QString& suffix) {
    QString path = QFileDialog::getSaveFileName(parent, title, folder, filter);
    if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) {
        path += QStringLiteral(".") + suffix;
    }
    return path;
}

std::optional<QString> askBuoyRecord(QWidget* parent, const QString& path) {
    // Each time with its Hs, Tp and mean direction, so the sea can be chosen, not only the hour.
    const std::vector<RecordChoice> choices = recordChoices(MeasuredSource(path.toStdString()));
    if (choices.size() <= 1) {
        return QString();
    }
    QStringList labels;
    for (const RecordChoice& choice : choices) {
        labels << QString::fromStdString(choice.label);
    }
    bool chosen = false;
    const QString label = QInputDialog::getItem(
        parent, QObject::tr("Open buoy spectrum"),
        QObject::tr("Record (%1 in the file; directions are where the waves come from):")
            .arg(labels.size()),
        labels, 0, false, &chosen);
    const int index = labels.indexOf(label);
    if (!chosen || index < 0) {
        return std::nullopt;
    }
    return QString::fromStdString(choices[static_cast<std::size_t>(index)].time);
}

void showKeyboardHelp(QWidget* parent) {
    QMessageBox box(QMessageBox::Information, QObject::tr("Keyboard"), keyboardHelpHtml(),
                    QMessageBox::Ok, parent);
    box.setTextFormat(Qt::RichText);
    box.exec();
}

void writeScenarioFile(const QString& path, const core::Scenario& scenario) {
    const std::string json = scenarioToJson(scenario);
    // Written beside the target and renamed over it: a failed write leaves the old file whole.
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(json.data(), static_cast<qint64>(json.size())) !=
            static_cast<qint64>(json.size()) ||
        !file.commit()) {
        throw std::runtime_error("cannot write " + path.toStdString() + ": " +
                                 file.errorString().toStdString());
    }
}

void writeScreenshot(const QString& path, bool view, QWidget* window,
                     vtkRenderWindow* renderWindow) {
    if (view) {
        vis::writePng(vis::captureImage(renderWindow), path.toStdString());
        return;
    }
    renderWindow->Render();
    if (!window->grab().save(path, "PNG")) {
        throw std::runtime_error("cannot write " + path.toStdString());
    }
}

} // namespace seastate::app
