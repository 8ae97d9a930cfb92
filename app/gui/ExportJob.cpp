// The GUI's export: the frame loop of `seastate run` (SeaRun) feeding the writer of the vis layer,
// on the job's thread.
#include "ExportJob.h"

#include "run/SeaRun.h"

#include <seastate/vis/ExportWriter.h>
#include <seastate/vis/SurfacePolyData.h>

#include <cmath>
#include <exception>
#include <utility>

namespace seastate::app {

int exportFrameCount(double duration, double fps) {
    // As `seastate run`: frames at t = 0, 1/fps, ... up to and including the duration.
    return static_cast<int>(std::floor(duration * fps * (1.0 + 1e-12))) + 1;
}

ExportJob::ExportJob(ExportRequest request) : m_request(std::move(request)) {}

void ExportJob::run() {
    try {
        vis::ExportOptions options;
        options.directory = m_request.directory.toStdString();
        options.compression = m_request.compression;
        options.force = m_request.force;
        // The frame loop of `seastate run`, so a GUI export equals the command line's.
        SeaRun run(m_request.scenario, m_request.fps, m_request.edits);
        vis::ExportWriter writer(options);
        vis::SurfacePolyData surface(m_request.arrays);
        FrameData data;
        const int total = exportFrameCount(m_request.duration, m_request.fps);
        for (int frame = 0; frame < total && !m_cancelled.load(); ++frame) {
            run.frame(frame, surface, data);
            writer.writeFrame(data.info, surface, data.components, data.spectrum);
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
