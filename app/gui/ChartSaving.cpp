// Saving charts as PNG or CSV, and the menus that offer it.
#include "ChartSaving.h"

#include <QFileDialog>
#include <QImage>
#include <QMenu>
#include <QSaveFile>
#include <QWidget>

#include <string>
#include <utility>

namespace seastate::app {

QImage cropChart(const QImage& framebuffer, float x, float y, float width, float height) {
    const QRect rect(qRound(x), framebuffer.height() - qRound(y + height), qRound(width),
                     qRound(height));
    const QRect inside = rect.intersected(framebuffer.rect());
    return inside.width() > 1 && inside.height() > 1 ? framebuffer.copy(inside) : QImage();
}

QString saveChart(const SavableChart& chart, const QString& path) {
    const bool png = path.endsWith(".png", Qt::CaseInsensitive);
    if (!png && !path.endsWith(".csv", Qt::CaseInsensitive)) {
        return QObject::tr("%1: the name must end in .png (a picture) or .csv (a table)").arg(path);
    }
    QImage picture;
    std::string csv;
    if (png) {
        picture = chart.picture();
        if (picture.isNull()) {
            return QObject::tr("The %1 chart is not shown: show it to save its picture")
                .arg(chart.title);
        }
    } else {
        csv = vis::chartTableCsv(chart.table());
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        return QObject::tr("%1 could not be written: %2").arg(path, file.errorString());
    }
    const bool written = png ? picture.save(&file, "PNG")
                             : file.write(csv.data(), static_cast<qint64>(csv.size())) ==
                                   static_cast<qint64>(csv.size());
    if (!written) {
        file.cancelWriting();
        return QObject::tr("%1 could not be written: %2").arg(path, file.errorString());
    }
    if (!file.commit()) {
        return QObject::tr("%1 could not be written: %2").arg(path, file.errorString());
    }
    return {};
}

ChartSaving::ChartSaving(QWidget* window)
    : QObject(window), m_window(window), m_menu(new QMenu(tr("Save c&hart"), window)) {
    m_menu->setObjectName("saveChartMenu");
}

void ChartSaving::add(SavableChart chart) {
    const int index = static_cast<int>(m_charts.size());
    m_menu->addAction(tr("%1...").arg(chart.title), this, [this, index] { saveDialog(index); });
    m_charts.push_back(std::move(chart));
}

void ChartSaving::offerOnRightClick(QWidget* view,
                                    std::function<std::vector<int>(const QPoint&)> chartsAt) {
    view->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(view, &QWidget::customContextMenuRequested, this,
            [this, view, chartsAt = std::move(chartsAt)](const QPoint& at) {
                QMenu menu(view);
                for (const int index : chartsAt(at)) {
                    const QString& title = m_charts.at(static_cast<std::size_t>(index)).title;
                    menu.addAction(tr("Save the %1 chart...").arg(title), this,
                                   [this, index] { saveDialog(index); });
                }
                if (!menu.isEmpty()) {
                    menu.exec(view->mapToGlobal(at));
                }
            });
}

bool ChartSaving::save(int index, const QString& path) {
    const SavableChart& chart = m_charts.at(static_cast<std::size_t>(index));
    const QString error = saveChart(chart, path);
    if (!error.isEmpty()) {
        emit failed(tr("Save the %1 chart").arg(chart.title), error);
        return false;
    }
    return true;
}

void ChartSaving::saveDialog(int index) {
    const SavableChart& chart = m_charts.at(static_cast<std::size_t>(index));
    const QString png = tr("PNG picture (*.png)");
    const QString csv = tr("CSV table of the data (*.csv)");
    QString filter = png;
    const QString suggested = chart.title.toLower().replace(' ', '-') + ".png";
    QString path = QFileDialog::getSaveFileName(m_window, tr("Save the %1 chart").arg(chart.title),
                                                suggested, png + ";;" + csv, &filter);
    if (path.isEmpty()) {
        return;
    }
    if (!path.endsWith(".png", Qt::CaseInsensitive) &&
        !path.endsWith(".csv", Qt::CaseInsensitive)) {
        path += filter == csv ? ".csv" : ".png";
    }
    save(index, path);
}

} // namespace seastate::app
