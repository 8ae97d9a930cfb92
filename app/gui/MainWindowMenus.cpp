// The main window's menus, About box and status bar, and the charts File > Save chart offers.
#include "ChartSaving.h"
#include "ChartsDock.h"
#include "ControlsDock.h"
#include "DirectionsDock.h"
#include "FileActions.h"
#include "GaugeDock.h"
#include "GuiDialogs.h"
#include "InfoPanel.h"
#include "MainWindow.h"
#include "SectionPresenter.h"
#include "Timeline.h"
#include "ViewActions.h"

#include <QAction>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkVersion.h>

#include <array>
#include <vector>

namespace seastate::app {

void MainWindow::addSavableCharts() {
    vis::ChartOverlays& overlays = m_scene->overlays();
    for (int chart = 0; chart < 3; ++chart) {
        m_chartSaving->add({QString::fromStdString(vis::ChartOverlays::chartTitle(chart)),
                            [this, chart] { return m_charts->chartImage(chart); },
                            [&overlays, chart] { return overlays.shownTable(chart); }});
    }
    m_chartSaving->offerOnRightClick(m_charts->view(), [this](const QPoint& at) {
        return m_charts->chartsAt(at); // charts 0 to 2 were added first
    });
    const int firstGaugeChart = static_cast<int>(m_chartSaving->charts().size());
    const std::array<QString, 2> gaugeTitles{tr("Gauge elevation"), tr("Gauge spectra")};
    for (int chart = 0; chart < 2; ++chart) {
        m_chartSaving->add(
            {gaugeTitles.at(static_cast<std::size_t>(chart)),
             [this, chart] { return m_gauges->chartImage(chart); },
             [this, chart] { return m_gauges->charts().shownTable(chart); },
             [this, chart](const QSize& size) { return m_gauges->renderChart(chart, size); }});
    }
    m_chartSaving->offerOnRightClick(m_gauges->view(), [this, firstGaugeChart](const QPoint& at) {
        std::vector<int> charts = m_gauges->chartsAt(at);
        for (int& chart : charts) {
            chart += firstGaugeChart;
        }
        return charts;
    });
    const int directionsChart = static_cast<int>(m_chartSaving->charts().size());
    m_chartSaving->add({tr("Directions"), [this] { return m_directions->chartImage(); },
                        [this] { return m_directions->chart().shownTable(); }});
    m_chartSaving->offerOnRightClick(m_directions->view(), [directionsChart](const QPoint&) {
        return std::vector<int>{directionsChart};
    });
    connect(m_chartSaving, &ChartSaving::failed, this, &MainWindow::showError);
    connect(m_chartSaving, &ChartSaving::saved, this,
            [this](const QString& message) { statusBar()->showMessage(message, 10000); });
}

void MainWindow::buildMenus() {
    m_files->fillFileMenu(menuBar()->addMenu(tr("&File")), m_chartSaving->menu());

    QMenu* view = menuBar()->addMenu(tr("&View"));
    m_actions->fillViewMenu(view);
    view->addSeparator();
    m_section->fillMenu(view);
    view->addSeparator();
    view->addAction(m_controls->toggleViewAction());
    view->addAction(m_info->toggleViewAction());
    view->addAction(m_gauges->toggleViewAction());
    view->addAction(m_directions->toggleViewAction());
    QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
    m_actions->fillSimulationMenu(simulation);
    simulation->addSeparator();
    m_timeline->fillSimulationMenu(simulation);
    simulation->addSeparator();
    simulation->addAction(m_gauges->placeByClick());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(
        tr("&Keyboard..."), this, [this] { showKeyboardHelp(this); }, QKeySequence::HelpContents);
    help->addAction(tr("&About SeaState"), this,
                    [this] { QMessageBox::about(this, tr("About SeaState"), aboutText()); });
}

QString MainWindow::aboutText() const {
    // The OpenGL version as the driver reports it, e.g. "4.5 (Core Profile) Mesa 22.3.6".
    QString openGl = tr("unknown");
    const QStringList report = QString::fromUtf8(m_renderWindow->ReportCapabilities()).split('\n');
    for (const QString& line : report) {
        if (line.contains("OpenGL version string:")) {
            openGl = line.section(':', 1).trimmed();
        }
    }
    return tr("<b>SeaState</b> %1<br>Wind-driven ocean waves as a sum of spectrum-based Gerstner "
              "waves (Liu, Zou, Zhou and Zhu 2006).<br><br>Qt %2, VTK %3, OpenGL %4<br>Licence: "
              "%5")
        .arg(QStringLiteral(SEASTATE_VERSION), QString::fromLatin1(qVersion()),
             QString::fromLatin1(vtkVersion::GetVTKVersion()), openGl.toHtmlEscaped(),
             tr("not stated in this source tree"));
}

void MainWindow::buildStatusBar() {
    m_timeLabel = new QLabel;
    m_fpsLabel = new QLabel;
    m_costLabel = new QLabel;
    statusBar()->addWidget(m_timeLabel);
    statusBar()->addWidget(m_fpsLabel);
    m_viewLabel = new QLabel;
    m_viewLabel->setObjectName("viewReadout");
    statusBar()->addWidget(m_viewLabel);
    statusBar()->addPermanentWidget(m_costLabel);
}

} // namespace seastate::app
