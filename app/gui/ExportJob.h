// Exporting a scenario's time series (surface, components, tables) on a worker thread, so the
// view stays live; reports progress and stops cleanly when cancelled.
#pragma once

#include <seastate/core/Scenario.h>
#include <seastate/core/SeaSession.h>
#include <seastate/vis/Compression.h>

#include <QObject>
#include <QString>

#include <atomic>
#include <optional>
#include <vector>

namespace seastate::app {

/// What to export: a scenario with the user's wind edits, replayed by a session with the GUI's
/// parameters, from `start` for `duration` (s) at `fps` frames per simulated second.
struct ExportRequest {
    core::Scenario scenario;
    QString directory;
    double start = 0.0;     ///< (s), >= 0: 0, or the time the view shows
    double duration = 10.0; ///< (s), > 0; frames as vis::exportFrameCount counts them
    double fps = 10.0;      ///< (1/s), > 0
    unsigned arrays = 0;    ///< vis::SurfaceArray flags
    vis::Compression compression = vis::Compression::Zlib;
    bool force = false; ///< accept a folder that already holds files
    /// The GUI session's step, edit window and evaluator (choppiness); the export evaluates on
    /// one thread of its own.
    core::SessionParams session;
    /// The user's wind edits, replayed from t = 0 as the GUI's session applied them.
    std::vector<core::WindEdit> edits;
    /// A viewpoint the user moved by hand: the export holds it there; none = the scenario's path.
    std::optional<core::ViewpointSettings::Position> viewpoint;
};

/// `request` made to write what `session` shows: replayed with its parameters and the user's wind
/// edits, and with the viewpoint held where the user moved it, if they did.
ExportRequest exportOfSession(ExportRequest request, const core::SeaSession& session);

/// Runs one export through vis::ParallelExport, as `seastate run` does, with one writer thread
/// (the view keeps the other core). Move it to a QThread and start run(); cancel() may be called
/// from any thread.
class ExportJob : public QObject {
    Q_OBJECT
public:
    explicit ExportJob(ExportRequest request);
    /// Asks the job to stop after the frames being written; the series stays valid.
    void cancel() { m_cancelled.store(true); }
    bool cancelled() const { return m_cancelled.load(); }

public slots:
    /// Simulates and writes every frame; emits progress when the count of listed frames grows
    /// and finished at the end.
    void run();

signals:
    void progress(int framesWritten, int framesTotal);
    /// ok is false after an error (message says what, and how many frames were kept); a
    /// cancelled export finishes ok.
    void finished(bool ok, const QString& message);

private:
    ExportRequest m_request;
    std::atomic<bool> m_cancelled{false};
};

} // namespace seastate::app
