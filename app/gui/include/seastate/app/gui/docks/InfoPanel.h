// The info dock: the current sea's class, band, discretisation, Hs (theory and components),
// peak, grid size and frame cost.
#pragma once

#include <seastate/app/gui/window/SimulationController.h>

#include <QDockWidget>

class QFormLayout;
class QLabel;

namespace seastate::app {

class InfoPanel : public QDockWidget {
    Q_OBJECT
public:
    explicit InfoPanel(QWidget* parent = nullptr);
    /// Shows the sea and the cost of a frame (ms: simulation + VTK update, render).
    void showInfo(const SeaInfo& info, double simulationMs, double renderMs);
    /// The text shown for a row (for tests), by its key ("class", "hs", ...).
    QString rowText(const QString& key) const;

private:
    QLabel* addRow(const QString& key, const QString& label);

    QFormLayout* m_form = nullptr;
};

} // namespace seastate::app
