// The Gauges dock's widgets, charts and files.
#include <seastate/app/gui/docks/GaugeDock.h>
#include <seastate/app/gui/files/ChartSaving.h>
#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/core/common/Limits.h>

#include <QAction>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSaveFile>
#include <QToolButton>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cmath>
#include <exception>

namespace seastate::app {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr int kRefreshMs = 250; // the charts of FramePresenter refresh at 4 Hz too

QDoubleSpinBox* positionBox(const QString& prefix, const QString& tip) {
    auto* box = new QDoubleSpinBox;
    box->setToolTip(tip);
    box->setRange(-1.0e6, 1.0e6);
    box->setDecimals(1);
    box->setPrefix(prefix);
    box->setSuffix(QStringLiteral(" m"));
    return box;
}

/// A position (m) rounded as shown, to 0.1 m, so that -0.04 reads 0.0 and not -0.0.
double metres(double value) {
    return std::round(value * 10.0) / 10.0 + 0.0;
}

} // namespace

GaugeDock::GaugeDock(SimulationController& controller, QWidget* parent)
    : ChartDock(tr("Gauges"), parent), m_controller(controller) {
    setObjectName(QStringLiteral("gaugesDock"));
    auto* content = new QWidget;
    auto* layout = new QVBoxLayout(content);
    auto* row = new QHBoxLayout;
    m_place = new QAction(tr("Place a gauge by a click"), this);
    m_place->setCheckable(true);
    m_place->setToolTip(tr("Then click on the sea: a wave gauge records the elevation there"));
    auto* placeButton = new QToolButton;
    placeButton->setDefaultAction(m_place);
    row->addWidget(placeButton);
    m_x = positionBox(QStringLiteral("x "), tr("x of the next gauge that Add at places (m, east)"));
    m_z =
        positionBox(QStringLiteral("z "), tr("z of the next gauge that Add at places (m, south)"));
    auto* add = new QPushButton(tr("Add at"));
    add->setToolTip(tr("Place a wave gauge at the fixed position x, z"));
    auto* remove = new QPushButton(tr("Remove last"));
    remove->setToolTip(tr("Remove the gauge placed last, with its record"));
    auto* save = new QPushButton(tr("Save CSV..."));
    save->setToolTip(tr("Save every gauge's record (time, elevation, displacement) as CSV"));
    add->setObjectName(QStringLiteral("addGauge"));
    row->addWidget(add);
    row->addWidget(m_x);
    row->addWidget(m_z);
    row->addWidget(remove);
    row->addWidget(save);
    row->addStretch(1);
    layout->addLayout(row);
    m_statistics = new QLabel(tr("No gauge yet."));
    m_statistics->setTextFormat(Qt::RichText);
    m_statistics->setWordWrap(true);
    layout->addWidget(m_statistics);

    const ContextChartView view = makeContextChartView(content);
    m_view = view.widget;
    m_window = view.window;
    m_context = view.context;
    m_charts.addTo(m_context->GetScene());
    m_view->setMinimumHeight(160);
    layout->addWidget(m_view, 1);
    setWidget(content);

    connect(add, &QPushButton::clicked, this, [this] { addGauge(m_x->value(), m_z->value()); });
    connect(remove, &QPushButton::clicked, this, &GaugeDock::removeLastGauge);
    connect(save, &QPushButton::clicked, this, &GaugeDock::saveDialog);
    // Refreshed while on screen, and at once when it comes on screen (cameOnScreen).
    connect(&m_timer, &QTimer::timeout, this, [this] {
        if (onScreen() && !m_controller.gauges().empty()) {
            refresh();
        }
    });
    m_timer.start(kRefreshMs);
}

GaugeDock::~GaugeDock() = default;

void GaugeDock::cameOnScreen() {
    refresh();
}

bool GaugeDock::addGauge(double x, double z) {
    try {
        m_controller.addGauge(x, z);
    } catch (const std::exception& error) {
        emit failed(tr("Gauge"), QString::fromStdString(error.what()));
        return false;
    }
    m_place->setChecked(false);
    show();
    raise();
    emit gaugesChanged();
    refresh();
    return true;
}

void GaugeDock::removeLastGauge() {
    const std::size_t n = m_controller.gauges().gauges().size();
    if (n > 0) {
        m_controller.removeGauge(n - 1);
        emit gaugesChanged();
        refresh();
    }
}

void GaugeDock::refresh() {
    const core::GaugeRecords& records = m_controller.gauges();
    vis::GaugeChartData shown;
    const vis::SpectrumChartData curves = m_controller.spectrumChart();
    shown.w = curves.w;
    shown.target = curves.target;
    shown.now = m_controller.time();
    QString text;
    for (std::size_t g = 0; g < records.gauges().size(); ++g) {
        const core::GaugeRecord& record = records.gauges()[g];
        vis::GaugeChartData::Gauge gauge;
        gauge.label = QStringLiteral("%1 (%2, %3) m")
                          .arg(g + 1)
                          .arg(metres(record.x), 0, 'f', 1)
                          .arg(metres(record.z), 0, 'f', 1)
                          .toStdString();
        gauge.t = record.t;
        gauge.eta = record.eta;
        const core::GaugeRecords::Analysis analysis = records.analyse(g);
        const std::array<unsigned char, 3> colour = vis::gaugeColour(g);
        text += QStringLiteral(
                    "<span style=\"color:rgb(%1,%2,%3)\">&#9632;</span> <b>%4</b> (%5, %6) m: ")
                    .arg(colour[0])
                    .arg(colour[1])
                    .arg(colour[2])
                    .arg(g + 1)
                    .arg(metres(record.x), 0, 'f', 1)
                    .arg(metres(record.z), 0, 'f', 1);
        if (analysis.ok) {
            const core::RecordStatistics& s = analysis.statistics;
            for (std::size_t i = 0; i < s.frequency.size(); ++i) {
                gauge.w.push_back(kTwoPi * s.frequency[i]);
                gauge.density.push_back(s.density[i] / kTwoPi);
                gauge.densityLow.push_back(s.densityLow[i] / kTwoPi);
                gauge.densityHigh.push_back(s.densityHigh[i] / kTwoPi);
            }
            gauge.resolved = s.tpResolved;
            const QString tp = s.tpResolved
                                   ? tr("Tp %1 s").arg(s.tp, 0, 'f', 1)
                                   : tr("Tp and spectrum not yet resolved (under %1 peak periods)")
                                         .arg(core::limits::kResolvedRecordPeakPeriods, 0, 'f', 0);
            text += tr("Hs %1 m (4 sigma), Hm0 %2 m, %3, dw %4 rad/s, mean %5 m over %6 s")
                        .arg(s.hs, 0, 'f', 2)
                        .arg(s.hm0, 0, 'f', 2)
                        .arg(tp)
                        .arg(kTwoPi * s.df, 0, 'g', 2)
                        .arg(s.mean, 0, 'f', 3)
                        .arg(s.duration, 0, 'f', 0);
        } else {
            text += tr("%1 samples (statistics from 64 on)").arg(record.t.size());
        }
        if (record.folded > 0) {
            text += tr(", surface folded over it in %1 samples").arg(record.folded);
        }
        text += QStringLiteral("<br>");
        shown.gauges.push_back(std::move(gauge));
    }
    m_statistics->setText(text.isEmpty() ? tr("No gauge yet.") : text);
    m_charts.setData(shown);
    if (m_view->isVisible()) {
        const qreal ratio = m_view->devicePixelRatioF();
        m_charts.layout(static_cast<int>(m_view->width() * ratio),
                        static_cast<int>(m_view->height() * ratio));
        m_window->Render();
    }
}

bool GaugeDock::saveRecords(const QString& path) {
    QSaveFile file(path);
    const std::string csv = m_controller.gauges().csv();
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(csv.data(), static_cast<qint64>(csv.size())) !=
            static_cast<qint64>(csv.size()) ||
        !file.commit()) {
        emit failed(tr("Save gauge records"),
                    tr("%1 could not be written: %2").arg(path, file.errorString()));
        return false;
    }
    return true;
}

void GaugeDock::saveDialog() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save gauge records"), QString(),
                                                      tr("CSV tables (*.csv)"));
    if (!path.isEmpty()) {
        saveRecords(path);
    }
}

QImage GaugeDock::chartImage(int chart) {
    if (!onScreen() || !m_view->isVisible()) {
        return {};
    }
    refresh(); // lays the charts out for the view and renders them
    const vtkRectf size =
        (chart == 0 ? m_charts.elevationChart() : m_charts.spectrumChart())->GetSize();
    return cropChart(m_view->grabFramebuffer(), size.GetX(), size.GetY(), size.GetWidth(),
                     size.GetHeight());
}

QImage GaugeDock::renderChart(int chart, const QSize& size) {
    refresh(); // the data shown now, also while the dock is hidden
    try {
        return toQImage(m_charts.renderImage(chart, size.width(), size.height()));
    } catch (const std::invalid_argument&) {
        return {};
    }
}

std::vector<int> GaugeDock::chartsAt(const QPoint& at) const {
    const double x = at.x() * m_view->devicePixelRatioF();
    const float split = m_charts.spectrumChart()->GetSize().GetX();
    if (split <= 0.0F) {
        return {0, 1};
    }
    return {x < split ? 0 : 1};
}

} // namespace seastate::app
