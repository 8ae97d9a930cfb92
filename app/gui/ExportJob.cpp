// The export loop: wind simulation, view grid along the viewpoint path, evaluator, poly data and
// the writer of the vis layer.
#include "ExportJob.h"

#include <seastate/core/Angles.h>
#include <seastate/core/EffectiveSpectrum.h>
#include <seastate/core/SeaStateTable.h>
#include <seastate/core/Spectrum.h>
#include <seastate/core/SurfaceEvaluator.h>
#include <seastate/core/ViewGrid.h>
#include <seastate/core/WindSimulation.h>
#include <seastate/vis/ExportWriter.h>
#include <seastate/vis/SurfacePolyData.h>

#include <cmath>
#include <exception>
#include <memory>
#include <utility>

namespace seastate::app {

int exportFrameCount(double duration, double fps) {
    return static_cast<int>(std::floor(duration * fps + 1e-9)) + 1;
}

ExportJob::ExportJob(ExportRequest request) : m_request(std::move(request)) {}

void ExportJob::run() {
    try {
        const core::Scenario& scenario = m_request.scenario;
        scenario.validate();
        vis::ExportOptions options;
        options.directory = m_request.directory.toStdString();
        options.compression = m_request.compression;
        options.force = m_request.force;
        vis::ExportWriter writer(options);
        core::WindSimulation simulation(scenario);
        // One worker thread: the other core keeps the GUI live.
        core::EvaluatorParams evaluatorParams;
        evaluatorParams.threads = 1;
        core::SurfaceEvaluator evaluator(evaluatorParams);
        vis::SurfacePolyData surface(m_request.arrays);
        std::unique_ptr<core::ViewGrid> grid;
        double gridX = 0.0;
        double gridZ = 0.0;
        double gridWMax = 0.0;
        const int total = exportFrameCount(m_request.duration, m_request.fps);
        for (int frame = 0; frame < total && !m_cancelled.load(); ++frame) {
            const double t = frame / m_request.fps;
            simulation.advanceTo(t, 0.05);
            const core::WindModel& model = simulation.model();
            const core::SeaParams sea = model.currentSea();
            const core::FrequencyBand band =
                sea.band ? *sea.band : core::SeaStateTable::builtin().lookup(sea.windSpeed).band;
            const auto view = scenario.viewpoint.at(t);
            if (!grid || view.x != gridX || view.z != gridZ || band.wMax != gridWMax) {
                core::ViewGridParams params;
                params.cellsPerLevel = scenario.grid.cells;
                params.levels = scenario.grid.levels;
                params.spacing = scenario.grid.spacing;
                params.viewX = view.x;
                params.viewZ = view.z;
                grid = std::make_unique<core::ViewGrid>(params, band.wMax, sea.gravity);
                surface.setGrid(*grid);
                gridX = view.x;
                gridZ = view.z;
                gridWMax = band.wMax;
            }
            const std::vector<core::WaveComponent> waves = model.waves();
            evaluator.evaluateGrid(waves, *grid, t, surface.evaluatorFields(), surface.output());
            const core::WindModelDiagnostics d = model.diagnostics();
            vis::FrameInfo info;
            info.time = t;
            info.windSpeed = d.windSpeed;
            info.windDirectionDeg = core::radToDeg(d.direction);
            info.seaStateClass = core::SeaStateTable::builtin().lookup(d.windSpeed).number;
            info.hsNow = d.hs;
            info.hsTarget = d.hsTarget;
            info.seed = scenario.seed;
            info.componentCount = d.componentCount;
#ifdef SEASTATE_VERSION
            info.version = SEASTATE_VERSION;
#endif
            surface.update(info);
            std::vector<vis::ComponentRow> components;
            components.reserve(model.components().size());
            for (const core::LiveComponent& c : model.components()) {
                components.push_back({static_cast<long long>(c.id), c.wave.w, c.wave.theta,
                                      c.wave.k * std::cos(c.wave.theta),
                                      c.wave.k * std::sin(c.wave.theta), c.wave.amplitude,
                                      c.target});
            }
            const auto spectrum = core::makeSpectrum(sea.spectrumParams());
            std::vector<vis::SpectrumRow> rows;
            for (const core::EffectiveSpectrumPoint& p : core::effectiveSpectrum(waves)) {
                rows.push_back({p.w, spectrum->density(p.w), p.density});
            }
            writer.writeFrame(info, surface, components, rows);
            emit progress(frame + 1, total);
        }
        writer.finish();
        emit finished(true, m_cancelled.load()
                                ? tr("Export cancelled after %1 frames; the series in %2 is valid.")
                                      .arg(writer.frameCount())
                                      .arg(m_request.directory)
                                : tr("Exported %1 frames to %2.")
                                      .arg(writer.frameCount())
                                      .arg(m_request.directory));
    } catch (const std::exception& error) {
        emit finished(false, QString::fromStdString(error.what()));
    }
}

} // namespace seastate::app
