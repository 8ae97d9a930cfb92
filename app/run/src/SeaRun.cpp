// Frame-by-frame wiring of the session into export data.
#include <seastate/app/run/SeaRun.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/EffectiveSpectrum.h>
#include <seastate/core/spectra/SeaStateTable.h>
#include <seastate/vis/export/ParallelExport.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seastate::app {
namespace {

const FrameClock& validClock(const FrameClock& clock) {
    if (!std::isfinite(clock.fps) || !(clock.fps > 0.0)) {
        throw std::invalid_argument("fps: expected a frame rate > 0 (1/s)");
    }
    if (clock.first < 0 || clock.every < 1 || !std::isfinite(clock.offset) || clock.offset < 0.0) {
        throw std::invalid_argument(
            "frame clock: expected a first frame >= 0, a stride >= 1 and an offset >= 0 s");
    }
    return clock;
}

std::vector<vis::ComponentRow> componentRows(const core::WindModel& model) {
    std::vector<vis::ComponentRow> rows;
    rows.reserve(model.components().size());
    for (const core::LiveComponent& c : model.components()) {
        vis::ComponentRow row;
        row.id = static_cast<long long>(c.id);
        row.w = c.wave.w;
        row.theta = c.wave.theta;
        row.kx = c.wave.k * std::cos(c.wave.theta);
        row.kz = c.wave.k * std::sin(c.wave.theta);
        row.amplitude = c.wave.amplitude;
        row.target = c.target;
        rows.push_back(row);
    }
    return rows;
}

/// Throws std::runtime_error when a value of the frame is not finite, before anything of the frame
/// is written: the export ends with the frames before it (exit status 1), never a NaN in a file.
void requireFinite(const vis::SurfacePolyData& surface, const FrameData& data, double t) {
    const core::SurfaceOutput& out = surface.output();
    bool finite = std::isfinite(data.info.hsNow) && std::isfinite(data.info.hsTarget);
    for (const float* field : {out.dx, out.dy, out.dz, out.nx, out.ny, out.nz, out.jacobian}) {
        for (std::size_t i = 0; field != nullptr && finite && i < surface.vertexCount(); ++i) {
            finite = std::isfinite(field[i]);
        }
    }
    for (const vis::ComponentRow& row : data.components) {
        finite = finite && std::isfinite(row.amplitude) && std::isfinite(row.target);
    }
    if (!finite) {
        throw std::runtime_error("the sea is not finite at t = " +
                                 core::formatDecimal(t, core::limits::kMessageDigits) + " s");
    }
}

} // namespace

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

SeaRun::SeaRun(const core::Scenario& scenario, const FrameClock& clock,
               const core::SessionParams& params)
    : m_clock(validClock(clock)), m_session(scenario, params) {}

void SeaRun::advance(long long index) {
    const double t = frameTime(index);
    // In pieces of 2000 model steps (a few milliseconds), so that a stop request ends a catch-up
    // of millions of steps at once; the session's state does not depend on where it was stopped.
    const double piece = 2000.0 * m_session.params().maxStep;
    while (t > m_session.time()) {
        if (m_stop && m_stop()) {
            throw vis::StopExport();
        }
        m_session.advanceTo(std::min(t, m_session.time() + piece));
    }
}

void SeaRun::frame(long long index, vis::SurfacePolyData& surface, FrameData& data) {
    advance(index);
    auto known = std::find_if(m_surfaceGrids.begin(), m_surfaceGrids.end(),
                              [&](const auto& entry) { return entry.first == &surface; });
    if (known == m_surfaceGrids.end()) {
        known = m_surfaceGrids.insert(m_surfaceGrids.end(), {&surface, 0});
    }
    if (known->second != m_session.gridGeneration()) {
        surface.setGrid(m_session.grid()); // SurfacePolyData keeps its buffers for the same size
        known->second = m_session.gridGeneration();
    }
    m_session.evaluate(surface.evaluatorFields(), surface.output());
    describe(index, data);
    requireFinite(surface, data, frameTime(index));
    surface.update(data.info);
}

void SeaRun::frameData(long long index, FrameData& data) {
    advance(index);
    describe(index, data);
}

void SeaRun::describe(long long index, FrameData& data) const {
    const core::Scenario& scenario = m_session.scenario();
    const core::WindModelDiagnostics d = m_session.diagnostics();
    const core::Spectrum& spectrum = m_session.spectrum();
    data.info = describeFrame(d, frameTime(index), scenario.sea.seed);
    data.info.gridSpacing = m_session.gridSpacing();
    data.info.gridSpacingTime = m_session.gridSpacingTime();
    if (scenario.sea.depth != core::kDeepWater) {
        const core::DepthLimitation limit = core::depthLimitation(
            d.hs, spectrum.peakFrequency(), scenario.sea.depth, scenario.sea.gravity);
        data.info.finiteDepth = true;
        data.info.depthLimited = limit.limited;
        data.info.hsOverDepth = limit.hsOverDepth;
    }
    data.components = componentRows(m_session.model());
    data.spectrum.clear();
    for (const core::EffectiveSpectrumPoint& point : core::effectiveSpectrum(m_session.waves())) {
        data.spectrum.push_back({point.w, spectrum.density(point.w), point.density});
    }
}

} // namespace seastate::app
