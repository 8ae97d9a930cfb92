// The GUI's export: the frames of `seastate run` (SeaRun) written by the vis layer's exporter, on
// the job's thread.
#include <seastate/app/gui/files/ExportJob.h>
#include <seastate/app/run/SeaRunSource.h>
#include <seastate/vis/export/ParallelExport.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

namespace seastate::app {
namespace {

/// One writer thread: the export overlaps evaluation with writing and leaves a core to the view.
constexpr int kWriterThreads = 1;

} // namespace

ExportFrames exportFrames(const ExportRequest& request) {
    ExportFrames out;
    out.clock.fps = request.fps;
    out.clock.offset = request.origin;
    out.clock.every = std::max(1LL, request.every);
    const vis::FrameNumbers numbers =
        vis::exportFrameNumbers(std::max(0.0, request.from - request.origin),
                                std::max(0.0, request.to - request.origin), request.fps);
    out.clock.first = static_cast<long long>(numbers.first);
    if (request.to >= request.origin && numbers.last >= numbers.first) {
        out.frames =
            std::floor((numbers.last - numbers.first) / static_cast<double>(out.clock.every)) + 1.0;
    }
    return out;
}

ExportRequest exportOfSession(ExportRequest request, const core::SeaSession& session) {
    request.scenario = session.scenario(); // with the user's edits, replayed from t = 0
    if (request.grid) {
        request.scenario.grid = *request.grid;
    }
    request.session = session.params();
    // A grid held in place keeps one spacing too, as `seastate run --fixed-grid` does.
    request.session.gridFollowsSea = session.params().gridFollowsSea && !request.fixedGrid;
    request.session.horizonLevels = 0; // the view's far field is not exported
    if (session.viewpointSetByUser() || request.fixedGrid) {
        request.viewpoint = core::ViewpointSettings::Position{session.viewX(), session.viewZ()};
    }
    return request;
}

ExportJob::ExportJob(ExportRequest request) : m_request(std::move(request)) {}

void ExportJob::run() {
    try {
        vis::ExportOptions options;
        options.directory = m_request.directory.toStdString();
        options.compression = m_request.compression;
        options.force = m_request.force;
        // The frames of `seastate run`, so a GUI export equals the command line's.
        const ExportFrames frames = exportFrames(m_request);
        core::SessionParams params = m_request.session;
        params.evaluator.threads = 1; // the view keeps the other core
        SeaRun sea(m_request.scenario, frames.clock, params);
        if (m_request.viewpoint) {
            sea.holdViewpoint(m_request.viewpoint->x, m_request.viewpoint->z);
        }
        vis::ParallelExport exporter(options, m_request.arrays, kWriterThreads);
        const auto total = static_cast<int>(frames.frames);
        int shown = 0;
        const vis::ExportResult result = exporter.run(
            total, SeaRunSource(sea), [this] { return m_cancelled.load(); },
            [&](const vis::ExportProgress& now) {
                if (static_cast<int>(now.framesWritten) > shown) {
                    shown = static_cast<int>(now.framesWritten);
                    emit progress(shown, total);
                }
            });
        if (!result.failure.empty()) {
            emit finished(false, tr("%1 (%2 holds the %3 complete frames written before)")
                                     .arg(QString::fromStdString(result.failure))
                                     .arg(m_request.directory)
                                     .arg(result.frames));
        } else if (result.stopped) {
            emit finished(true, tr("Export cancelled after %1 frames; the series in %2 is valid.")
                                    .arg(result.frames)
                                    .arg(m_request.directory));
        } else {
            emit finished(true, tr("Exported %1 frames to %2 (%3 frames/s).")
                                    .arg(result.frames)
                                    .arg(m_request.directory)
                                    .arg(result.framesPerSecond(), 0, 'f', 1));
        }
    } catch (const std::exception& error) {
        emit finished(false, QString::fromStdString(error.what()));
    }
}

} // namespace seastate::app
