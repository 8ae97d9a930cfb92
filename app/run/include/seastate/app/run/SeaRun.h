// A scenario run frame by frame: the session stepped to each frame time, its surface evaluated
// into the vis poly data, and the table rows of each exported frame. Wiring of core into vis data.
#pragma once

#include <seastate/core/session/Scenario.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/vis/datasets/SurfacePolyData.h>
#include <seastate/vis/export/FrameInfo.h>

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace seastate::app {

/// Everything one exported frame holds besides the surface itself.
struct FrameData {
    vis::FrameInfo info;
    std::vector<vis::ComponentRow> components;
    std::vector<vis::SpectrumRow> spectrum;
};

/// The description of a frame at time t (s) of a sea in the state `d`, whose phases come from
/// `seed`: the field data of its surface file.
vis::FrameInfo describeFrame(const core::WindModelDiagnostics& d, double t, std::uint64_t seed);

/// Which frames a run writes: frame numbers first, first + every, ... on the grid t = n / fps (a
/// time window of a long run writes the very frames of the whole run there), each shifted by
/// `offset` (the GUI's export from the time it shows).
struct FrameClock {
    double fps = 10.0;   ///< (1/s), > 0
    long long first = 0; ///< >= 0
    long long every = 1; ///< >= 1
    double offset = 0.0; ///< (s), >= 0
    /// Time of frame i of the run (s).
    double time(long long i) const { return offset + static_cast<double>(first + i * every) / fps; }
};

/// Steps a session of a scenario (with its edits; for the GUI's export, with the GUI's session
/// parameters) to each frame time and evaluates the surface there. The session's state at
/// a time does not depend on the frame times asked for (SeaSession), so `seastate run`, the GUI
/// and the GUI's export show the same sea at the same time.
class SeaRun {
public:
    /// Throws std::invalid_argument (ScenarioValueError) when the scenario does not validate,
    /// std::invalid_argument for a clock out of range.
    SeaRun(const core::Scenario& scenario, const FrameClock& clock,
           const core::SessionParams& params = {});

    /// Asks `stop` between pieces of every long advance (a catch-up to a late first frame, a
    /// long gap between frames): when it returns true, frame() and frameData() throw
    /// vis::StopExport.
    void setStopRequest(std::function<bool()> stop) { m_stop = std::move(stop); }

    /// Holds the viewpoint at (x, z) (m) instead of following the scenario's path.
    void holdViewpoint(double x, double z) { m_session.holdViewpoint(x, z); }

    /// Time of frame i (s).
    double frameTime(long long index) const { return m_clock.time(index); }

    /// Advances to frame `index` (not before the last one), evaluates into `surface` (giving it
    /// the grid when the session rebuilt it) and updates it, and fills `data`.
    void frame(long long index, vis::SurfacePolyData& surface, FrameData& data);
    /// Advances to frame `index` like frame() and fills `data` (the frame's field data and table
    /// rows, equal to frame()'s) without evaluating the surface: for a frame whose surface file
    /// another process of a parallel run writes.
    void frameData(long long index, FrameData& data);

    const core::SeaSession& session() const { return m_session; }
    /// The live components of the last frame, as evaluated.
    const std::vector<core::WaveComponent>& waves() const { return m_session.waves(); }

private:
    void advance(long long index);
    void describe(long long index, FrameData& data) const;

    FrameClock m_clock;
    core::SeaSession m_session;
    std::function<bool()> m_stop;
    /// Which grid generation each surface was last given (a run alternates between a few).
    std::vector<std::pair<const vis::SurfacePolyData*, unsigned long long>> m_surfaceGrids;
};

} // namespace seastate::app
