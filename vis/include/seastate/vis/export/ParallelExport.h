// The export driver of SeaState, shared by `seastate run` and the GUI's export: frames produced
// on the calling thread are compressed and written by writer threads, several at once, while the
// next frame is produced (or, with no writer thread, on the calling thread between frames), and
// listed in frame order by ExportWriter (docs/export.md).
#pragma once

#include <seastate/vis/datasets/SurfacePolyData.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/FrameInfo.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace seastate::vis {

/// The frame numbers n of the grid t = n / fps (1/s) from `from` to `to` (s): `first`, the first
/// at or after `from`, ceil(from fps (1 - 1e-12)), and `last`, the last at or before `to`,
/// floor(to fps (1 + 1e-12)); the factors keep a time on the grid from losing its frame to
/// rounding. No frame lies in the window when last < first. Doubles, so that counts above
/// core::limits::kMaxRunFrames (which callers refuse) can be named in a message. Expects finite
/// times >= 0 and fps > 0; does not throw.
struct FrameNumbers {
    double first = 0.0;
    double last = 0.0;
};
FrameNumbers exportFrameNumbers(double from, double to, double fps);

/// A failed frame's or run's exception as the one line a run reports: its what(), "out of
/// memory" for std::bad_alloc, "unknown error" for anything else. Does not throw.
std::string describeFailure(const std::exception_ptr& error);

/// Frames of an export of `duration` (s) at `fps` (1/s): t = 0, 1/fps, ... up to and including
/// the duration, exportFrameNumbers(0, duration, fps).last + 1.
double exportFrameCount(double duration, double fps);

/// One frame as a ParallelExport::FrameSource fills it: the surface and the rest of its export
/// data. The buffers are reused from frame to frame.
struct ExportFrame {
    explicit ExportFrame(unsigned arrays) : surface(arrays) {}
    SurfacePolyData surface;
    FrameInfo info;
    std::vector<ComponentRow> components;
    std::vector<SpectrumRow> spectrum;
    /// Its .vtp files are already in the folder, complete, renamed and (with durable output)
    /// synced: another process of a parallel run wrote them, and the export only lists the
    /// frame. Its surface is not read then.
    bool external = false;
};

/// Thrown by a FrameSource to end the export as a stop request does (another process of a
/// parallel run stopped): the frames before it are finished and listed, the rest are dropped.
class StopExport : public std::exception {
public:
    const char* what() const noexcept override { return "export stopped"; }
};

/// How far an export is, as its progress callback sees it.
struct ExportProgress {
    std::size_t framesWritten = 0; ///< frames listed in the series so far
    std::size_t framesTotal = 0;   ///< frames asked for
    double seconds = 0.0;          ///< wall-clock time since the export started (s)
    double produce = 0.0;          ///< time spent producing frames so far (s)
    /// Time per writing stage so far (s), as ExportResult::writing; the writer threads' file
    /// times (or the calling thread's, without writer threads) as of the frame each wrote last,
    /// the index's syncing time only at the end.
    ExportTimings writing;
    /// Frames listed per second of wall-clock time (1/s); 0 before the first.
    double framesPerSecond() const;
};

/// What an export did, once it has ended.
struct ExportResult {
    std::size_t frames = 0;  ///< complete frames, all listed in the series
    std::uint64_t bytes = 0; ///< bytes of the committed files
    double seconds = 0.0;    ///< wall-clock time of the whole export (s)
    double produce = 0.0;    ///< time spent producing frames (the FrameSource) (s)
    /// Time per writing stage (s): surface and components summed over the writer threads (they
    /// overlap each other and production; without writer threads they are part of the calling
    /// thread's time between frames), tables and index as ExportWriter measures them.
    ExportTimings writing;
    bool stopped = false; ///< the stop request ended it before every frame was written
    std::string failure;  ///< the first error ("out of memory", a write error); empty if none
    /// Frames per second of wall-clock time (1/s).
    double framesPerSecond() const;
};

/// Writes an export with writer threads, or with none on the thread that calls run(). The output
/// folder is opened by the constructor; run() writes the frames and finishes the series. Every
/// frame before a failure is kept and listed, the files of later ones are removed, and no
/// temporary is left. The files do not depend on the number of writer threads.
class ParallelExport {
public:
    /// Produces frame `index` into `frame` (every field), on the thread that called run(). May
    /// throw; the export then ends with that failure, or as stopped for StopExport.
    using FrameSource = std::function<void(long long index, ExportFrame& frame)>;
    /// Whether to stop; polled on run()'s thread before each frame and every 20 ms while it waits
    /// for a writer, so it may read a flag a signal handler or another thread sets.
    using StopRequest = std::function<bool()>;
    /// Called on run()'s thread after each frame is handed over (without writer threads: written
    /// and listed), while it waits when the count of listed frames changes, and once at the end.
    using ProgressCallback = std::function<void(const ExportProgress&)>;

    /// Two writer threads compress two frames at once on the 2 cores SeaState targets, while a
    /// third frame is produced.
    static constexpr int kDefaultWriterThreads = 2;

    /// Opens the output folder with `options` for surfaces with the `arrays` (SurfaceArray flags);
    /// `writerThreads` >= 0. With 0, run() starts no thread of its own: each frame is compressed,
    /// written and listed on run()'s thread right after it is produced, so that an export uses one
    /// core (ExportWriter's index syncer, with durable output, waits on the disk, not a core; VTK's
    /// own loops stay on the thread after runVtkLoopsOnCallingThread, VtkThreads.h).
    /// Throws what ExportWriter's constructor throws (DirectoryNotEmpty, ForeignFile, NotAFolder,
    /// WriteError), std::invalid_argument for writerThreads < 0, std::bad_alloc.
    ParallelExport(const ExportOptions& options, unsigned arrays,
                   int writerThreads = kDefaultWriterThreads);
    ~ParallelExport();
    ParallelExport(const ParallelExport&) = delete;
    ParallelExport& operator=(const ParallelExport&) = delete;

    /// Writes frames 0 .. frames - 1 from `source` and finishes the series. After a stop request
    /// only the frames being written are finished (queued ones are dropped), so it ends within
    /// about one frame's time; the source's StopExport ends it the same way. Without writer
    /// threads the request is looked at between frames. Call once. Failures
    /// of the work (a write error, out of memory, the source's other exceptions) end in
    /// ExportResult::failure; throws nothing else but
    /// std::invalid_argument for frames < 0 or a second call.
    ExportResult run(long long frames, const FrameSource& source, const StopRequest& stop = {},
                     const ProgressCallback& progress = {});

    /// The series being written (frame count, bytes, folder).
    const ExportWriter& writer() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace seastate::vis
