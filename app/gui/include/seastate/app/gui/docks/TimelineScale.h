// The timeline's arithmetic, without widgets: how far the slider reaches for a session, where a
// time stands on it, the time a slider position stands for, and where a step goes. Times in s,
// slider positions in ticks of kTick.
#pragma once

namespace seastate::app {

/// The slider's scale for showing time t (s) of a session that reaches `end` (s). Immutable.
class TimelineScale {
public:
    /// One step (s): the session's step, so each step shows a new state of the wind model.
    static constexpr double kStep = 0.05;
    /// The slider's resolution (s).
    static constexpr double kTick = kStep;
    /// The farthest the slider reaches (s), so that its ticks fit an int (2e8 of them).
    static constexpr double kMaxEnd = 1.0e7;
    /// A quotient t / kTick within this many ticks above a whole number counts as that number: a
    /// tick's own time k * kTick divides back to a few ulps above k (3 * 0.05 / 0.05 =
    /// 3.0000000000000004), which must not add a tick past the end.
    static constexpr double kTickSnap = 1.0e-6;

    /// t and end in s; any values: a t past the end extends the reach, a negative or NaN t shows
    /// at tick 0, a NaN end counts as 0.
    TimelineScale(double t, double end);

    /// How far the timeline reaches (s): max(end, t) clamped to [0, kMaxEnd].
    double end() const { return m_end; }
    /// The slider's last tick: ceil(end() / kTick - kTickSnap), so it reaches at least end().
    int lastTick() const { return m_lastTick; }
    /// The tick t stands at: round(t / kTick) clamped to [0, lastTick()].
    int tick() const { return m_tick; }

    /// The time (s) a slider position stands for: tick * kTick.
    static double timeOf(int tick);
    /// The time (s) a step of `by` (s, negative: back) from `shown` (s) goes to: never before 0,
    /// and not held to the end (a step forward past it simulates ahead).
    static double stepped(double shown, double by);

private:
    double m_end = 0.0;
    int m_lastTick = 0;
    int m_tick = 0;
};

} // namespace seastate::app
