// The main window's menus, About box and status bar, and the charts File > Save chart offers.
#include <seastate/app/gui/docks/ChartsDock.h>
#include <seastate/app/gui/docks/ControlsDock.h>
#include <seastate/app/gui/docks/DirectionsDock.h>
#include <seastate/app/gui/docks/GaugeDock.h>
#include <seastate/app/gui/docks/InfoPanel.h>
#include <seastate/app/gui/docks/Timeline.h>
#include <seastate/app/gui/files/ChartSaving.h>
#include <seastate/app/gui/files/FileActions.h>
#include <seastate/app/gui/files/SavableCharts.h>
#include <seastate/app/gui/view/SectionPresenter.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/GuiDialogs.h>
#include <seastate/app/gui/window/MainWindow.h>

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
    registerSavableCharts(*m_chartSaving, *m_controller, m_scene->overlays(), *m_charts, *m_gauges,
                          *m_directions);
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
    m_costLabel->setObjectName("costReadout");
    statusBar()->addWidget(m_timeLabel);
    statusBar()->addWidget(m_fpsLabel);
    m_viewLabel = new QLabel;
    m_viewLabel->setObjectName("viewReadout");
    statusBar()->addWidget(m_viewLabel);
    statusBar()->addPermanentWidget(m_costLabel);
}

} // namespace seastate::app
