// The timeline's widgets and actions.
#include <seastate/app/gui/docks/Timeline.h>
#include <seastate/app/gui/view/KeyTable.h>

#include <QAction>
#include <QLabel>
#include <QMenu>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

namespace seastate::app {

Timeline::Timeline(QAction* pause, QWidget* parent) : QToolBar(tr("Timeline"), parent) {
    setObjectName(QStringLiteral("timeline"));
    m_stepBack =
        new QAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), tr("Step &back"), this);
    m_stepBack->setShortcut(QKeySequence(actionKey(KeyAction::StepBack)));
    m_stepBack->setToolTip(tr("Pause and show the sea %1 s earlier (,)").arg(kStep));
    m_stepForward =
        new QAction(style()->standardIcon(QStyle::SP_MediaSkipForward), tr("Step &forward"), this);
    m_stepForward->setShortcut(QKeySequence(actionKey(KeyAction::StepForward)));
    m_stepForward->setToolTip(tr("Pause and show the sea %1 s later (.)").arg(kStep));
    m_exportFrame = new QAction(tr("Export this &frame..."), this);
    m_exportFrame->setToolTip(tr("Export the frame shown, through the export dialog"));
    for (QAction* action : {m_stepBack, m_stepForward}) {
        action->setShortcutContext(Qt::WindowShortcut);
    }
    addAction(m_stepBack);
    addAction(pause);
    addAction(m_stepForward);
    // The button says what a click does: Play while paused, Pause while playing (the menu keeps
    // its checkable "Pause").
    const auto showPlayState = [this, pause](bool paused) {
        pause->setIconText(paused ? tr("Play") : tr("Pause"));
        pause->setIcon(
            style()->standardIcon(paused ? QStyle::SP_MediaPlay : QStyle::SP_MediaPause));
        pause->setToolTip(paused ? tr("Play (Space)") : tr("Pause (Space)"));
    };
    connect(pause, &QAction::toggled, this, showPlayState);
    showPlayState(pause->isChecked());
    if (auto* button = qobject_cast<QToolButton*>(widgetForAction(pause))) {
        button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon); // the word, not only the icon
    }
    m_slider = new QSlider(Qt::Horizontal);
    m_slider->setObjectName(QStringLiteral("timelineSlider"));
    m_slider->setFocusPolicy(Qt::ClickFocus); // the wheel guard and the keys leave it alone
    m_slider->setToolTip(tr("Drag to move through the session's time"));
    addWidget(m_slider);
    m_label = new QLabel;
    m_label->setMinimumWidth(
        fontMetrics().horizontalAdvance(QStringLiteral("000000.00 / 000000.00 s")));
    m_label->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    addWidget(m_label);
    addAction(m_exportFrame);

    connect(m_stepBack, &QAction::triggered, this, [this] { step(-kStep); });
    connect(m_stepForward, &QAction::triggered, this, [this] { step(kStep); });
    connect(m_slider, &QSlider::sliderPressed, this, [this] { emit scrubbing(true); });
    connect(m_slider, &QSlider::sliderReleased, this, [this] { emit scrubbing(false); });
    connect(m_slider, &QSlider::valueChanged, this, [this] { emit seekRequested(sliderTime()); });
    showTime(0.0, 0.0);
}

void Timeline::fillSimulationMenu(QMenu* menu) const {
    menu->addAction(m_stepBack);
    menu->addAction(m_stepForward);
    menu->addAction(m_exportFrame);
}

void Timeline::showTime(double t, double end) {
    const TimelineScale scale(t, end);
    m_shown = t;
    m_end = scale.end();
    const QSignalBlocker blocker(m_slider);
    m_slider->setRange(0, scale.lastTick());
    m_slider->setValue(scale.tick());
    m_label->setText(tr("%1 / %2 s").arg(t, 0, 'f', 2).arg(m_end, 0, 'f', 2));
}

double Timeline::sliderTime() const {
    return TimelineScale::timeOf(m_slider->value());
}

void Timeline::step(double by) {
    emit seekRequested(TimelineScale::stepped(m_shown, by));
}

} // namespace seastate::app
