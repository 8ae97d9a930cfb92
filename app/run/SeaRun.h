// A scenario run frame by frame: the wind simulation, the view grid following the viewpoint, the
// surface evaluation and the table rows of each exported frame. Wiring of core into vis data.
#pragma once

#include <seastate/core/Scenario.h>
#include <seastate/core/Spectrum.h>
#include <seastate/core/SurfaceEvaluator.h>
#include <seastate/core/ViewGrid.h>
#include <seastate/core/WindSimulation.h>
#include <seastate/vis/FrameInfo.h>
#include <seastate/vis/SurfacePolyData.h>

#include <cstdint>
#include <memory>
#include <optional>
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

/// The view grid of a scenario's grid settings, centred on the viewpoint (x, z) (m).
core::ViewGridParams gridParams(const core::Scenario& scenario, double x, double z);

/// Steps a scenario's wind simulation to each frame time and evaluates the surface there. Frame i
/// is at t = i / fps, reached with steps of at most 1 / fps (as `seastate transition --dt 1/fps`).
class SeaRun {
public:
    /// Throws std::invalid_argument (ScenarioValueError) when the scenario does not validate.
    SeaRun(const core::Scenario& scenario, double fps);

    /// Time of frame i (s).
    double frameTime(long long index) const { return static_cast<double>(index) / m_fps; }

    /// Advances to frame `index` (not before the last one), rebuilds the grid if the viewpoint
    /// moved, evaluates into `surface` and updates it, and fills `data`.
    void frame(long long index, vis::SurfacePolyData& surface, FrameData& data);

    /// The grid of the last frame (null before the first).
    const core::ViewGrid* grid() const { return m_grid ? &*m_grid : nullptr; }
    const core::WindSimulation& simulation() const { return m_simulation; }
    /// The live components of the last frame, as evaluated.
    const std::vector<core::WaveComponent>& waves() const { return m_waves; }

private:
    core::Scenario m_scenario;
    double m_fps;
    double m_gridWMax; ///< highest band frequency over the wind schedule (rad/s): fixes the spacing
    core::WindSimulation m_simulation;
    core::SurfaceEvaluator m_evaluator;
    std::optional<core::ViewGrid> m_grid;
    double m_gridViewX = 0.0, m_gridViewZ = 0.0;
    unsigned long long m_gridGeneration = 0;
    /// Which grid generation each surface was last given (a run alternates between a few).
    std::vector<std::pair<const vis::SurfacePolyData*, unsigned long long>> m_surfaceGrids;
    std::vector<core::WaveComponent> m_waves;
    std::unique_ptr<core::Spectrum> m_spectrum; ///< S(w) of the current wind
    double m_spectrumSpeed = -1.0;
    const void* m_spectrumRecord = nullptr; ///< the measured record m_spectrum was made for
};

} // namespace seastate::app
