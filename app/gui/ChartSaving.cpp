// Saving charts as PNG or CSV, and the menus that offer it.
#include "ChartSaving.h"

#include <QFileDialog>
#include <QImage>
#include <QInputDialog>
#include <QLineEdit>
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

QString saveChart(const SavableChart& chart, const QString& path, const QSize& size) {
    const bool png = path.endsWith(".png", Qt::CaseInsensitive);
    if (!png && !path.endsWith(".csv", Qt::CaseInsensitive)) {
        return QObject::tr("%1: the name must end in .png (a picture) or .csv (a table)").arg(path);
    }
    QImage picture;
    std::string csv;
    if (png) {
        picture = chart.render && size.isValid() ? chart.render(size) : chart.picture();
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

bool ChartSaving::pictureAvailable(int index) const {
    const SavableChart& chart = m_charts.at(static_cast<std::size_t>(index));
    return chart.render != nullptr || !chart.picture().isNull();
}

bool ChartSaving::save(int index, const QString& path, const QSize& size) {
    const SavableChart& chart = m_charts.at(static_cast<std::size_t>(index));
    const QString error = saveChart(chart, path, size);
    if (!error.isEmpty()) {
        emit failed(tr("Save the %1 chart").arg(chart.title), error);
        return false;
    }
    if (path.endsWith(".png", Qt::CaseInsensitive)) {
        const QImage written(path);
        emit saved(tr("Saved the %1 chart to %2 (%3 x %4 pixels)")
                       .arg(chart.title, path)
                       .arg(written.width())
                       .arg(written.height()));
    } else {
        emit saved(tr("Saved the %1 chart's data to %2").arg(chart.title, path));
    }
    return true;
}

void ChartSaving::saveDialog(int index) {
    const SavableChart& chart = m_charts.at(static_cast<std::size_t>(index));
    const QString png = tr("PNG picture (*.png)");
    const QString csv = tr("CSV table of the data (*.csv)");
    // Say before asking for a name when only the data can be saved now.
    const bool picture = pictureAvailable(index);
    if (!picture) {
        emit failed(tr("Save the %1 chart").arg(chart.title),
                    tr("The %1 chart is on a hidden tab or dock: only its data (CSV) can be saved "
                       "until it is shown")
                        .arg(chart.title));
    }
    QString filter = picture ? png : csv;
    const QString suggested = chart.title.toLower().replace(' ', '-') + (picture ? ".png" : ".csv");
    QString path =
        QFileDialog::getSaveFileName(m_window, tr("Save the %1 chart").arg(chart.title), suggested,
                                     picture ? png + ";;" + csv : csv, &filter);
    if (path.isEmpty()) {
        return;
    }
    if (!path.endsWith(".png", Qt::CaseInsensitive) &&
        !path.endsWith(".csv", Qt::CaseInsensitive)) {
        path += filter == csv ? ".csv" : ".png";
    }
    QSize size;
    if (chart.render && path.endsWith(".png", Qt::CaseInsensitive)) {
        bool ok = false;
        const QString text =
            QInputDialog::getText(m_window, tr("Save the %1 chart").arg(chart.title),
                                  tr("Picture size in pixels (width x height, 16 to 8192):"),
                                  QLineEdit::Normal, QStringLiteral("1200x800"), &ok);
        if (!ok) {
            return;
        }
        const QStringList parts = text.toLower().remove(' ').split('x');
        const int width = parts.size() == 2 ? parts[0].toInt() : 0;
        const int height = parts.size() == 2 ? parts[1].toInt() : 0;
        if (width < 16 || width > 8192 || height < 16 || height > 8192) {
            emit failed(tr("Save the %1 chart").arg(chart.title),
                        tr("%1: expected a size like 1200x800, each 16 to 8192 pixels").arg(text));
            return;
        }
        size = QSize(width, height);
    }
    save(index, path, size);
}

} // namespace seastate::app
