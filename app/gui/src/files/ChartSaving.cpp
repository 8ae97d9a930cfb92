// Saving charts as PNG, SVG, PDF, EPS or CSV, and the menus that offer it.
#include <seastate/app/gui/files/ChartSaving.h>
#include <seastate/vis/charts/ChartFiles.h>

#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QSaveFile>
#include <QWidget>
#include <vtkImageData.h>

#include <exception>
#include <optional>
#include <string>
#include <utility>

namespace seastate::app {

QImage cropChart(const QImage& framebuffer, float x, float y, float width, float height) {
    const QRect rect(qRound(x), framebuffer.height() - qRound(y + height), qRound(width),
                     qRound(height));
    const QRect inside = rect.intersected(framebuffer.rect());
    return inside.width() > 1 && inside.height() > 1 ? framebuffer.copy(inside) : QImage();
}

QImage toQImage(vtkImageData* image) {
    if (image == nullptr) {
        return {};
    }
    int dims[3] = {0, 0, 0};
    image->GetDimensions(dims);
    const int components = image->GetNumberOfScalarComponents();
    if (dims[0] < 1 || dims[1] < 1 || components < 3) {
        return {};
    }
    QImage out(dims[0], dims[1], QImage::Format_RGB888);
    const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
    for (int y = 0; y < dims[1]; ++y) {
        // VTK's rows go bottom up.
        const unsigned char* row =
            pixels + static_cast<std::ptrdiff_t>(dims[1] - 1 - y) * dims[0] * components;
        uchar* line = out.scanLine(y);
        for (int x = 0; x < dims[0]; ++x) {
            for (int c = 0; c < 3; ++c) {
                line[3 * x + c] = row[components * x + c];
            }
        }
    }
    return out;
}

QSize parseChartSize(const QString& text, const QSize& onScreen) {
    const QString compact = text.toLower().remove(' ');
    const auto inRange = [](const QSize& size) {
        return size.width() >= vis::kChartPageMin && size.width() <= vis::kChartPageMax &&
                       size.height() >= vis::kChartPageMin && size.height() <= vis::kChartPageMax
                   ? size
                   : QSize();
    };
    if (compact.endsWith('x') || compact.startsWith('x')) {
        bool ok = false;
        const double scale = QString(compact).remove('x').toDouble(&ok);
        if (!ok || !(scale >= 0.25 && scale <= 16.0) || !onScreen.isValid()) {
            return {};
        }
        return inRange(QSize(qRound(onScreen.width() * scale), qRound(onScreen.height() * scale)));
    }
    const QStringList parts = compact.split('x');
    bool okWidth = false;
    bool okHeight = false;
    const int width = parts.size() == 2 ? parts[0].toInt(&okWidth) : 0;
    const int height = parts.size() == 2 ? parts[1].toInt(&okHeight) : 0;
    return okWidth && okHeight ? inRange(QSize(width, height)) : QSize();
}

QString saveChart(const SavableChart& chart, const QString& path, const QSize& size) {
    const std::optional<vis::ChartFileFormat> format = vis::chartFileFormat(path.toStdString());
    const bool vector = format && vis::isVectorFormat(*format);
    if (!format || (vector && !chart.vector)) {
        return QObject::tr("%1: the name must end in .png (a picture), %2.csv (a table)")
            .arg(path,
                 chart.vector ? QObject::tr(".svg, .pdf or .eps (a drawing) or ") : QString());
    }
    if (vector) {
        try {
            chart.vector(size.isValid() ? size : kDefaultChartPage, path);
        } catch (const std::exception& error) {
            return QObject::tr("%1 could not be written: %2")
                .arg(path, QString::fromStdString(error.what()));
        }
        return {};
    }
    const bool png = *format == vis::ChartFileFormat::Png;
    QImage picture;
    std::string csv;
    if (png) {
        if (chart.render && size.isValid()) {
            picture = chart.render(size);
        } else {
            picture = chart.picture();
            if (picture.isNull() && chart.render) {
                picture = chart.render(kDefaultChartPage); // on a hidden tab or dock
            }
        }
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
    const std::optional<vis::ChartFileFormat> format = vis::chartFileFormat(path.toStdString());
    if (format && vis::isVectorFormat(*format)) {
        const QSize page = size.isValid() ? size : kDefaultChartPage;
        emit saved(tr("Saved the %1 chart to %2 (%3, a page of %4 x %5 pixels)")
                       .arg(chart.title, path, QFileInfo(path).suffix().toUpper())
                       .arg(page.width())
                       .arg(page.height()));
    } else if (path.endsWith(".png", Qt::CaseInsensitive)) {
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
    const QString title = tr("Save the %1 chart").arg(chart.title);
    const QString png = tr("PNG picture (*.png)");
    const QString svg = tr("SVG drawing (*.svg)");
    const QString pdf = tr("PDF drawing (*.pdf)");
    const QString eps = tr("EPS drawing (*.eps)");
    const QString csv = tr("CSV table of the data (*.csv)");
    // Say before asking for a name when only the data can be saved now.
    const bool picture = pictureAvailable(index);
    if (!picture) {
        emit failed(title, tr("The %1 chart is on a hidden tab or dock: only its data (CSV) can "
                              "be saved until it is shown")
                               .arg(chart.title));
    }
    QStringList filters;
    if (picture) {
        filters << png;
    }
    if (chart.vector) {
        filters << svg << pdf << eps;
    }
    filters << csv;
    QString filter = filters.front();
    const QString suggested = chart.title.toLower().replace(' ', '-') + (picture ? ".png" : ".csv");
    QString path =
        QFileDialog::getSaveFileName(m_window, title, suggested, filters.join(";;"), &filter);
    if (path.isEmpty()) {
        return;
    }
    if (!vis::chartFileFormat(path.toStdString())) {
        // The extension of the filter chosen: "PNG picture (*.png)" gives ".png".
        path += filter.section("(*", 1).chopped(1);
    }
    const std::optional<vis::ChartFileFormat> format = vis::chartFileFormat(path.toStdString());
    const bool drawing = format && vis::isVectorFormat(*format);
    QSize size;
    if ((chart.render && format == vis::ChartFileFormat::Png) || (chart.vector && drawing)) {
        const QImage shown = chart.picture();
        bool ok = false;
        const QString text = QInputDialog::getText(
            m_window, title,
            tr("Size in pixels (width x height, 16 to 8192), or a scale of the chart on screen "
               "(2x):"),
            QLineEdit::Normal, QStringLiteral("1200x800"), &ok);
        if (!ok) {
            return;
        }
        size = parseChartSize(text, shown.size());
        if (!size.isValid()) {
            emit failed(title, tr("%1: expected a size like 1200x800 (each 16 to 8192 pixels) or "
                                  "a scale like 2x of a chart on screen")
                                   .arg(text));
            return;
        }
    }
    save(index, path, size);
}

} // namespace seastate::app
