// A scenario run frame by frame: the session stepped to each frame time, its surface evaluated
// into the vis poly data, and the table rows of each exported frame. Wiring of core into vis data.
#pragma once

#include <seastate/core/Scenario.h>
#include <seastate/core/SeaSession.h>
#include <seastate/vis/FrameInfo.h>
#include <seastate/vis/SurfacePolyData.h>

#include <cstdint>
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

/// Steps a session of a scenario (and, for the GUI's export, the user's wind edits) to each frame
/// time and evaluates the surface there. Frame i is at t = i / fps; the session steps at most
/// 1 / fps (as `seastate transition --dt 1/fps`).
class SeaRun {
public:
    /// Throws std::invalid_argument (ScenarioValueError) when the scenario does not validate,
    /// std::invalid_argument for fps not > 0 or edits the session rejects.
    SeaRun(const core::Scenario& scenario, double fps, std::vector<core::WindEdit> edits = {});

    /// Time of frame i (s).
    double frameTime(long long index) const { return static_cast<double>(index) / m_fps; }

    /// Advances to frame `index` (not before the last one), evaluates into `surface` (giving it
    /// the grid when the session rebuilt it) and updates it, and fills `data`.
    void frame(long long index, vis::SurfacePolyData& surface, FrameData& data);

    const core::SeaSession& session() const { return m_session; }
    /// The live components of the last frame, as evaluated.
    const std::vector<core::WaveComponent>& waves() const { return m_session.waves(); }

private:
    double m_fps;
    core::SeaSession m_session;
    /// Which grid generation each surface was last given (a run alternates between a few).
    std::vector<std::pair<const vis::SurfacePolyData*, unsigned long long>> m_surfaceGrids;
};

} // namespace seastate::app
