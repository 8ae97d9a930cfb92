// Frame-by-frame wiring of the wind simulation, view grid and evaluator into export data.
#include "run/SeaRun.h"

#include <seastate/core/Angles.h>
#include <seastate/core/ComponentSet.h>
#include <seastate/core/Diagnostics.h>
#include <seastate/core/EffectiveSpectrum.h>
#include <seastate/core/MeasuredSpectrum.h>
#include <seastate/core/SeaStateTable.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seastate::app {
namespace {

/// The highest frequency any wind of the schedule simulates, so that the automatic grid spacing
/// (a fraction of the shortest wavelength) stays the same for the whole run.
double highestBandFrequency(const core::Scenario& scenario) {
    double wMax = 0.0;
    if (scenario.sea.spectrum == core::SpectrumModel::Measured) {
        for (const auto& record : scenario.measured.records) {
            wMax = std::max(wMax, record->bins.back().wHigh);
        }
        return wMax;
    }
    for (const core::WindPoint& point : scenario.wind) {
        const core::SeaParams sea = scenario.seaParams(point.speed, 0.0);
        wMax = std::max(wMax, core::simulatedBand(sea).wMax); // a JONSWAP band may follow its peak
    }
    return wMax;
}

} // namespace

core::ViewGridParams gridParams(const core::Scenario& scenario, double x, double z) {
    core::ViewGridParams params;
    params.cellsPerLevel = scenario.grid.cells;
    params.levels = scenario.grid.levels;
    params.spacing = scenario.grid.spacing;
    params.viewX = x;
    params.viewZ = z;
    return params;
}

vis::FrameInfo describeFrame(const core::WindModelDiagnostics& d, double t, std::uint64_t seed) {
    vis::FrameInfo info;
    info.time = t;
    info.windSpeed = d.windSpeed;
    info.windDirectionDeg = core::radToDeg(d.direction);
    info.seaStateClass = core::SeaStateTable::builtin().lookup(d.windSpeed).number;
    info.hsNow = d.hs;
    info.hsTarget = d.hsTarget;
    info.seed = seed;
    info.componentCount = d.componentCount;
    info.version = SEASTATE_VERSION;
    return info;
}

SeaRun::SeaRun(const core::Scenario& scenario, double fps)
    : m_scenario(scenario), m_fps(fps), m_gridWMax(highestBandFrequency(scenario)),
      m_simulation(scenario) {
    if (!std::isfinite(fps) || !(fps > 0.0)) {
        throw std::invalid_argument("fps: expected a frame rate > 0 (1/s)");
    }
}

void SeaRun::frame(long long index, vis::SurfacePolyData& surface, FrameData& data) {
    const double t = frameTime(index);
    if (t > m_simulation.time()) {
        m_simulation.advanceTo(t, 1.0 / m_fps);
    }
    const core::ViewpointSettings::Position view = m_scenario.viewpoint.at(t);
    if (!m_grid || view.x != m_gridViewX || view.z != m_gridViewZ) {
        // The grid snaps its levels to multiples of twice their spacing, so rest points stay
        // where they are as the viewer moves; SurfacePolyData keeps its buffers for the same size.
        m_grid.emplace(gridParams(m_scenario, view.x, view.z), m_gridWMax, m_scenario.sea.gravity);
        m_gridViewX = view.x;
        m_gridViewZ = view.z;
        ++m_gridGeneration;
    }
    auto known = std::find_if(m_surfaceGrids.begin(), m_surfaceGrids.end(),
                              [&](const auto& entry) { return entry.first == &surface; });
    if (known == m_surfaceGrids.end()) {
        known = m_surfaceGrids.insert(m_surfaceGrids.end(), {&surface, 0});
    }
    if (known->second != m_gridGeneration) {
        surface.setGrid(*m_grid);
        known->second = m_gridGeneration;
    }

    const core::WindModel& model = m_simulation.model();
    m_waves = model.waves();
    m_evaluator.evaluateGrid(m_waves, *m_grid, t, surface.evaluatorFields(), surface.output());

    const core::WindModelDiagnostics d = model.diagnostics();
    const core::SeaParams sea = model.currentSea();
    if (!m_spectrum || d.windSpeed != m_spectrumSpeed || sea.measured.get() != m_spectrumRecord) {
        m_spectrum = core::makeSpectrum(sea.spectrumParams());
        m_spectrumSpeed = d.windSpeed;
        m_spectrumRecord = sea.measured.get(); // a measured sea changes with its record
    }
    data.info = describeFrame(d, t, m_scenario.sea.seed);
    if (m_scenario.sea.depth != core::kDeepWater) {
        const core::DepthLimitation limit = core::depthLimitation(
            d.hs, m_spectrum->peakFrequency(), m_scenario.sea.depth, m_scenario.sea.gravity);
        data.info.finiteDepth = true;
        data.info.depthLimited = limit.limited;
        data.info.hsOverDepth = limit.hsOverDepth;
    }
    surface.update(data.info);

    data.components.clear();
    for (const core::LiveComponent& c : model.components()) {
        vis::ComponentRow row;
        row.id = static_cast<long long>(c.id);
        row.w = c.wave.w;
        row.theta = c.wave.theta;
        row.kx = c.wave.k * std::cos(c.wave.theta);
        row.kz = c.wave.k * std::sin(c.wave.theta);
        row.amplitude = c.wave.amplitude;
        row.target = c.target;
        data.components.push_back(row);
    }

    data.spectrum.clear();
    for (const core::EffectiveSpectrumPoint& point : core::effectiveSpectrum(m_waves)) {
        data.spectrum.push_back({point.w, m_spectrum->density(point.w), point.density});
    }
}

} // namespace seastate::app
