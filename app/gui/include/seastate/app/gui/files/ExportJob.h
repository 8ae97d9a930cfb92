// Exporting a scenario's time series (surface, components, tables) on a worker thread, so the
// view stays live; reports progress and stops cleanly when cancelled.
#pragma once

#include <seastate/app/run/SeaRun.h>
#include <seastate/core/session/Scenario.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/vis/export/Compression.h>

#include <QObject>
#include <QString>

#include <atomic>
#include <optional>
#include <vector>

namespace seastate::app {

/// What to export: a scenario with the user's edits (Scenario::edits), replayed by a session with
/// the GUI's parameters, the frames on the grid t = origin + n / fps (s) from `from` to `to`, every
/// `every`-th one (exportFrames).
struct ExportRequest {
    core::Scenario scenario;
    QString directory;
    /// (s), >= 0: 0 gives the frames of `seastate run` at t = n / fps, the time the view shows
    /// gives frames from that very time.
    double origin = 0.0;
    double from = 0.0;   ///< (s), >= origin: frames from the first at or after it
    double to = 10.0;    ///< (s): frames up to the last at or before it
    double fps = 10.0;   ///< (1/s), > 0
    long long every = 1; ///< >= 1: every n-th frame of the grid from the first
    unsigned arrays = 0; ///< vis::SurfaceArray flags
    vis::Compression compression = vis::Compression::Lz4;
    bool force = false; ///< accept a folder that already holds files
    /// The GUI session's step, edit window and evaluator (choppiness); the export evaluates on
    /// one thread of its own.
    core::SessionParams session;
    /// A viewpoint the user moved by hand: the export holds it there; none = the scenario's path.
    std::optional<core::ViewpointSettings::Position> viewpoint;
    /// A fixed analysis grid: the grid stays where the view shows it (the viewpoint held there),
    /// so ParaView's probes stay in place.
    bool fixedGrid = false;
    /// The export's grid (cells, levels, spacing): none = the scenario's.
    std::optional<core::GridSettings> grid;
};

/// The frames `request` writes: the clock of SeaRun and how many (0 when none lies in the window;
/// a double, so that counts beyond the caps can be named). The frame numbers come from
/// vis::exportFrameNumbers, as `seastate run --from --to --every` takes them.
struct ExportFrames {
    FrameClock clock;
    double frames = 0.0;
};
ExportFrames exportFrames(const ExportRequest& request);

/// `request` made to write what `session` shows: replayed with its parameters and the user's wind
/// edits, and with the viewpoint held where the user moved it, if they did, or where it is now
/// for a fixed grid; the request's grid, if it has one, replaces the scenario's.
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
