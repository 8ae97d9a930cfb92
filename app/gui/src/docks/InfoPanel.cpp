// The info dock's rows.
#include <seastate/app/gui/docks/InfoPanel.h>
#include <seastate/app/measured/RecordSummary.h>

#include <QFormLayout>
#include <QLabel>
#include <QScrollArea>
#include <QWidget>

#include <cmath>

namespace seastate::app {

InfoPanel::InfoPanel(QWidget* parent) : QDockWidget(tr("Sea"), parent) {
    setObjectName("infoDock");
    auto* content = new QWidget;
    m_form = new QFormLayout(content);
    addRow("class", tr("Sea-state class"));
    addRow("band", tr("Band [w_min, w_max)"));
    addRow("dw", tr("Step dw"));
    addRow("nm", tr("n x m"));
    addRow("K", tr("Live components K"));
    addRow("hs", tr("Hs components"));
    addRow("hsTarget", tr("Hs target"));
    addRow("hsTheory", tr("Hs theory band / full"));
    addRow("tp", tr("Tp, w_peak"));
    addRow("direction", tr("Direction"));
    addRow("transition", tr("Transition"));
    addRow("vertices", tr("Vertices, spacing"));
    addRow("grid", tr("Grid side"));
    addRow("ms", tr("ms per frame"));
    // Scrolled when the window is low: its wrapped values then keep their second line, and the
    // dock takes its share of the side column (DockLayout) instead of its rows' height.
    auto* scroll = new QScrollArea;
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setWidget(content);
    setWidget(scroll);
}

QLabel* InfoPanel::addRow(const QString& key, const QString& label) {
    auto* value = new QLabel(QStringLiteral("-"));
    value->setWordWrap(true);
    value->setObjectName(key);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_form->addRow(label, value);
    return value;
}

void InfoPanel::showInfo(const SeaInfo& info, double simulationMs, double renderMs) {
    const auto set = [this](const char* key, const QString& text) {
        if (auto* label = findChild<QLabel*>(QString::fromLatin1(key))) {
            label->setText(text);
        }
    };
    set("class",
        info.seaStateClass > 0
            ? tr("%1 (%2)").arg(info.seaStateClass).arg(QString::fromStdString(info.className))
            : QString::fromStdString(info.className));
    set("band", tr("[%1, %2) rad/s").arg(info.bandMin, 0, 'f', 2).arg(info.bandMax, 0, 'f', 2));
    set("dw", info.dw > 0.0 ? tr("%1 rad/s").arg(info.dw, 0, 'f', 3) : tr("uneven (the file's)"));
    set("nm", tr("%1 x %2 = %3")
                  .arg(info.frequencies)
                  .arg(info.directions)
                  .arg(info.frequencies * info.directions));
    set("K", QString::number(info.components));
    set("hs", tr("%1 m").arg(info.hsComponents, 0, 'f', 3));
    set("hsTarget", tr("%1 m").arg(info.hsTarget, 0, 'f', 3));
    set("hsTheory", tr("%1 / %2 m").arg(info.hsBand, 0, 'f', 3).arg(info.hsFull, 0, 'f', 3));
    if (info.tp > 0.0) {
        set("tp", tr("%1 s, %2 rad/s").arg(info.tp, 0, 'f', 2).arg(info.wPeak, 0, 'f', 3));
    } else {
        set("tp", tr("calm"));
    }
    if (info.measured) {
        set("direction",
            std::isnan(info.meanDirection)
                ? tr("assumed: %1").arg(QString::fromStdString(info.assumedDirections))
                : tr("waves %1").arg(QString::fromStdString(directionText(info.meanDirection))));
    } else {
        set("direction",
            tr("wind %1").arg(QString::fromStdString(directionText(info.arrowDirection))));
    }
    set("transition", info.settled ? tr("settled") : tr("running"));
    set("vertices", tr("%1, %2 m").arg(info.vertices).arg(info.spacing, 0, 'f', 3));
    // The grid must hold two peak wavelengths, or the longest waves repeat across it.
    const bool small = info.gridSide < 2.0 * info.peakWavelength;
    if (auto* grid = findChild<QLabel*>(QStringLiteral("grid"))) {
        grid->setStyleSheet(small ? QStringLiteral("color: #b00000; font-weight: bold")
                                  : QString());
    }
    if (small) {
        set("grid", tr("%1 m: less than two peak wavelengths (2 x %2 m), the longest waves repeat "
                       "across it")
                        .arg(info.gridSide, 0, 'f', 0)
                        .arg(info.peakWavelength, 0, 'f', 0));
    } else if (info.peakWavelength > 0.0) {
        set("grid", tr("%1 m, %2 peak wavelengths")
                        .arg(info.gridSide, 0, 'f', 0)
                        .arg(info.gridSide / info.peakWavelength, 0, 'f', 1));
    } else {
        set("grid", tr("%1 m").arg(info.gridSide, 0, 'f', 0));
    }
    set("ms", tr("sim+VTK %1, render %2").arg(simulationMs, 0, 'f', 2).arg(renderMs, 0, 'f', 1));
}

QString InfoPanel::rowText(const QString& key) const {
    const auto* label = findChild<QLabel*>(key);
    return label != nullptr ? label->text() : QString();
}

} // namespace seastate::app
