// Writes the export folder frame by frame, keeping it a valid series after every step.
#include "datasets/ComponentPoints.h"
#include "datasets/SurfacePieces.h"
#include "export/CsvAppender.h"
#include "export/OutputFolder.h"
#include "export/PolyDataFile.h"
#include "export/PvdSeries.h"

#include <seastate/core/common/Compass.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/vis/export/ExportWriter.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <regex>
#include <system_error>
#include <thread>

namespace seastate::vis {
namespace fs = std::filesystem;

namespace {

// Each column names its unit, as every CSV SeaState writes (the GUI's charts, the command line).
constexpr const char* kSpectrumHeader =
    "t (s),w (rad/s),S_target (m^2 s/rad),S_effective (m^2 s/rad)";
// theta in degrees in [0, 360), like every CSV and JSON output (docs/directions.md).
double thetaDegrees(double theta) {
    return core::wrapDegrees(core::radToDeg(theta));
}
constexpr const char* kComponentsHeader = "t (s),id,w (rad/s),theta_deg (deg),kx (rad/m),"
                                          "kz (rad/m),amplitude (m),target (m)";

/// Files of a SeaState series and their temporaries (OutputFolder::createTemporary, and the
/// plain ".tmp" names of older versions): the only files --force removes. Frame numbers are the
/// names frameFileName() makes ("%06zu": six digits, or seven to eight without a leading zero
/// past frame 999999) and piece numbers those of surfacePieceName() ("%d", no leading zero), so
/// that "surface_1.vtp" or "surface_00000.vtp" is somebody else's file.
bool isSeriesFile(const std::string& name) {
    static const std::regex pattern(
        R"(((surface|components)(\.pvd|_([0-9]{6}|[1-9][0-9]{6,7})\.vtp)|surface_([0-9]{6}|[1-9][0-9]{6,7})(_(0|[1-9][0-9]{0,3})\.vtp|\.pvtp)|spectrum\.csv|components\.csv)(\.[A-Za-z0-9]{6})?(\.tmp)?)");
    return std::regex_match(name, pattern);
}

/// 12 significant digits: the tables of a series are data for other tools, kept close to exact.
void appendNumber(std::string& out, double value) {
    out += core::formatDecimal(value, core::limits::kMessageDigits);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

std::string frameFileName(const std::string& series, std::size_t index) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "_%06zu.vtp", index);
    return series + buffer;
}

std::string surfaceFileName(std::size_t index, int pieces) {
    if (pieces < 1) {
        return frameFileName("surface", index);
    }
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "surface_%06zu.pvtp", index);
    return buffer;
}

std::string surfacePieceName(std::size_t index, int piece) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "surface_%06zu_%d.vtp", index, piece);
    return buffer;
}

namespace {

/// Removes a frame's surface file (and its pieces) and component file, if regular files.
void removeFrame(const detail::OutputFolder& folder, std::size_t index, int pieces) {
    folder.removeQuietly(surfaceFileName(index, pieces));
    for (int piece = 0; piece < pieces; ++piece) {
        folder.removeQuietly(surfacePieceName(index, piece));
    }
    folder.removeQuietly(frameFileName("components", index));
}

} // namespace

/// A frame whose files are written and renamed but not yet listed in the .pvd files.
struct PendingFrame {
    std::size_t index = 0;
    double time = 0.0;
    std::string surfaceName, componentName;
    std::uint64_t spectrumSizeBefore = 0, componentSizeBefore = 0; ///< table sizes before its rows
    std::uint64_t bytes = 0;                                       ///< size of its two files
    bool synced = false; ///< its files are already synced (written by another process)
};

/// Frames written but not yet listed, at most: commitFrame waits (back-pressure) rather than let
/// the index trail the frames on disk by more, whatever the frame rate.
constexpr std::size_t kMaxPendingFrames = 2;

struct ExportWriter::Impl {
    ExportOptions options;
    detail::OutputFolder folder;       // every file is made relative to it
    FrameFileWriter worker;            // for writeFrame
    detail::PvdSeries surfaceSeries;   // touched by the syncer only while it runs
    detail::PvdSeries componentSeries; // likewise
    std::optional<detail::CsvAppender> spectrumTable;
    std::optional<detail::CsvAppender> componentTable;
    std::uint64_t frameBytes = 0;
    ExportTimings timings;
    bool finished = false;
    std::size_t nextIndex = 0;
    std::string spectrumChunk, componentChunk; // reused row buffers

    // With durable output, a syncer thread fsyncs each frame's files and only then lists the frame
    // in the .pvd files (fsynced too), so a power loss never leaves an index naming lost data,
    // while the next frame is already being written.
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<PendingFrame> pending;
    bool stopping = false;
    std::exception_ptr syncError;
    std::optional<PendingFrame> failedFrame; // the first frame the syncer could not commit
    std::optional<std::size_t> partlyListed; // a frame components.pvd names but surface.pvd not
    std::atomic<std::size_t> committed{0};
    std::atomic<std::uint64_t> indexBytes{0};
    double indexSeconds = 0.0; // syncer time, added to timings.index at finish
    std::thread syncer;

    explicit Impl(const ExportOptions& o)
        : options(o), folder(o.directory), worker(o.compression, o.compressionLevel),
          surfaceSeries(folder, "surface.pvd"), componentSeries(folder, "components.pvd") {}

    /// Lists one frame in both .pvd files and rewrites them, one after the other, so that a
    /// crash leaves the two indexes at most one frame apart. Throws WriteError with the in-memory
    /// series as they were. If components.pvd already names the frame when surface.pvd fails and
    /// cannot be restored, the frame is recorded in `partlyListed` and its files must stay.
    void commit(const PendingFrame& frame) {
        componentSeries.add(frame.time, frame.componentName);
        surfaceSeries.add(frame.time, frame.surfaceName);
        const auto forget = [&] {
            componentSeries.removeLast();
            surfaceSeries.removeLast();
        };
        try {
            componentSeries.write(options.durable);
        } catch (...) {
            forget();
            throw;
        }
        try {
            surfaceSeries.write(options.durable);
        } catch (...) {
            forget();
            try {
                componentSeries.write(options.durable);
            } catch (...) { // NOLINT(bugprone-empty-catch): the first error is the one reported
                partlyListed = frame.index;
            }
            throw;
        }
        committed = surfaceSeries.size();
        indexBytes = folder.size(surfaceSeries.name()) + folder.size(componentSeries.name());
    }

    /// Removes the files of a frame that no .pvd file names.
    void removeUnlisted(const PendingFrame& frame) {
        if (partlyListed != frame.index) {
            removeFrame(folder, frame.index, options.surfacePieces);
            frameBytes -= frame.bytes;
        }
    }

    /// The syncer: fsyncs the oldest pending frame's files, lists it, and goes on to the next.
    void syncLoop() {
        std::unique_lock lock(mutex);
        for (;;) {
            changed.wait(lock, [&] { return stopping || !pending.empty(); });
            if (pending.empty() || syncError) {
                return;
            }
            const PendingFrame frame = pending.front();
            lock.unlock();
            const auto start = std::chrono::steady_clock::now();
            std::exception_ptr error;
            try {
                if (!frame.synced) {
                    folder.sync(frame.surfaceName);
                    folder.sync(frame.componentName);
                }
                commit(frame);
            } catch (...) {
                error = std::current_exception();
            }
            const double seconds = secondsSince(start);
            lock.lock();
            indexSeconds += seconds;
            if (error) {
                syncError = error;
                failedFrame = frame;
            } else {
                pending.pop_front();
            }
            changed.notify_all();
            if (error) {
                return;
            }
        }
    }

    /// Waits until the syncer has listed every pending frame (or failed), then stops it.
    void stopSyncer() {
        if (!syncer.joinable()) {
            return;
        }
        {
            std::lock_guard lock(mutex);
            stopping = true;
        }
        changed.notify_all();
        syncer.join();
    }

    /// After a syncer failure: removes the files of every frame it did not list and cuts the
    /// tables back to the rows of the listed frames.
    void discardUncommitted() {
        if (!failedFrame) {
            return;
        }
        for (const PendingFrame& frame : pending) {
            removeUnlisted(frame);
        }
        spectrumTable->truncate(failedFrame->spectrumSizeBefore);
        componentTable->truncate(failedFrame->componentSizeBefore);
        pending.clear();
    }

    void rethrowSyncError() {
        std::lock_guard lock(mutex);
        if (syncError) {
            std::rethrow_exception(syncError);
        }
    }
};

void checkExportFolder(const ExportOptions& options) {
    if (!detail::folderExists(options.directory)) {
        return; // the run creates it
    }
    const detail::OutputFolder folder(options.directory);
    (void)detail::earlierFiles(folder, options.force, isSeriesFile);
}

ExportWriter::ExportWriter(const ExportOptions& options) {
    detail::createFolder(options.directory);
    try {
        m_impl = std::make_unique<Impl>(options);
    } catch (const WriteError& error) {
        if (fs::exists(options.directory) && !fs::is_directory(options.directory)) {
            throw NotAFolder("cannot write to " + core::quotePath(options.directory) +
                             ": it is not a folder");
        }
        throw;
    }
    Impl& d = *m_impl;
    const std::vector<std::string> earlier =
        detail::earlierFiles(d.folder, options.force, isSeriesFile);
    // Empty indexes replace an earlier run's first, so the folder is a valid series at every
    // moment: the earlier one, then an empty one, then the new one growing. Only then do the
    // earlier run's files (now listed nowhere) go.
    d.surfaceSeries.write(options.durable);
    d.componentSeries.write(options.durable);
    for (const std::string& name : earlier) {
        if (name != d.surfaceSeries.name() && name != d.componentSeries.name()) {
            d.folder.remove(name);
        }
    }
    d.spectrumTable.emplace(d.folder, "spectrum.csv", kSpectrumHeader);
    d.componentTable.emplace(d.folder, "components.csv", kComponentsHeader);
    if (options.durable) {
        d.folder.syncEntries();
        d.syncer = std::thread([&d] { d.syncLoop(); });
    }
}

ExportWriter::~ExportWriter() {
    if (m_impl && !m_impl->finished) {
        try {
            finish();
        } catch (...) { // NOLINT(bugprone-empty-catch): a destructor must not throw
        }
    }
    if (m_impl) {
        m_impl->stopSyncer();
    }
}

struct FrameFileWriter::Impl {
    Impl(Compression compression, int level)
        : surfaceFile(compression, level), componentFile(compression, level) {}
    detail::PolyDataFile surfaceFile;
    detail::PolyDataFile componentFile;
    detail::ComponentPoints componentPoints;
    std::optional<detail::SurfacePiece> piece; // piece 0 of a surface written in pieces
    double surfaceSeconds = 0.0, componentSeconds = 0.0;
};

FrameFileWriter::FrameFileWriter(Compression compression, int compressionLevel)
    : m_impl(std::make_unique<Impl>(compression, compressionLevel)) {}

FrameFileWriter::~FrameFileWriter() = default;

ExportTimings FrameFileWriter::timings() const {
    ExportTimings timings;
    timings.surface = m_impl->surfaceSeconds;
    timings.components = m_impl->componentSeconds;
    return timings;
}

void ExportWriter::writeFrameFiles(FrameFileWriter& worker, std::size_t index,
                                   const FrameInfo& info, const SurfacePolyData& surface,
                                   const std::vector<ComponentRow>& components) const {
    const Impl& d = *m_impl;
    FrameFileWriter::Impl& w = *worker.m_impl;
    const std::string surfaceName = surfaceFileName(index, d.options.surfacePieces);
    const std::string componentName = frameFileName("components", index);
    // Durable output syncs in the syncer thread, so the files themselves are written unsynced.
    auto start = std::chrono::steady_clock::now();
    if (d.options.surfacePieces > 0) {
        writeSurfacePieces(worker, index, surface);
    } else {
        w.surfaceFile.write(surface.polyData(), d.folder, surfaceName, false);
    }
    w.surfaceSeconds += secondsSince(start);
    try {
        start = std::chrono::steady_clock::now();
        w.componentPoints.update(info.time, components);
        w.componentFile.write(w.componentPoints.polyData(), d.folder, componentName, false);
        w.componentSeconds += secondsSince(start);
    } catch (...) {
        d.folder.removeQuietly(surfaceName);
        d.folder.removeQuietly(surfacePieceName(index, 0));
        throw;
    }
}

void ExportWriter::writeSurfacePieces(FrameFileWriter& worker, std::size_t index,
                                      const SurfacePolyData& surface) const {
    const Impl& d = *m_impl;
    FrameFileWriter::Impl& w = *worker.m_impl;
    const int pieces = d.options.surfacePieces;
    if (!w.piece) {
        w.piece.emplace(0, pieces);
    }
    vtkPolyData* piece = w.piece->extract(surface);
    // The piece is synced here: the syncer syncs the files the indexes name, the .pvtp.
    const std::string pieceName = surfacePieceName(index, 0);
    w.surfaceFile.write(piece, d.folder, pieceName, d.options.durable);
    std::vector<std::string> names;
    names.reserve(static_cast<std::size_t>(pieces));
    for (int p = 0; p < pieces; ++p) {
        names.push_back(surfacePieceName(index, p));
    }
    try {
        d.folder.writeAtomically(surfaceFileName(index, pieces),
                                 detail::pvtpText(piece, pieces, names), false);
    } catch (...) {
        d.folder.removeQuietly(pieceName);
        throw;
    }
}

void ExportWriter::discardFrameFiles(std::size_t index) const {
    removeFrame(m_impl->folder, index, m_impl->options.surfacePieces);
}

std::size_t ExportWriter::nextFrameIndex() const {
    return m_impl->nextIndex;
}

void ExportWriter::writeFrame(const FrameInfo& info, const SurfacePolyData& surface,
                              const std::vector<ComponentRow>& components,
                              const std::vector<SpectrumRow>& spectrum) {
    Impl& d = *m_impl;
    if (d.finished) {
        throw WriteError("cannot write a frame to " + core::quotePath(d.options.directory) +
                         ": export finished");
    }
    d.rethrowSyncError();
    writeFrameFiles(d.worker, d.nextIndex, info, surface, components);
    commitFrame(d.nextIndex, info, components, spectrum);
}

void ExportWriter::commitFrame(std::size_t index, const FrameInfo& info,
                               const std::vector<ComponentRow>& components,
                               const std::vector<SpectrumRow>& spectrum, bool synced) {
    Impl& d = *m_impl;
    PendingFrame frame;
    frame.index = index;
    frame.synced = synced;
    frame.time = info.time;
    frame.surfaceName = surfaceFileName(frame.index, d.options.surfacePieces);
    frame.componentName = frameFileName("components", frame.index);
    try {
        if (d.finished) {
            throw WriteError("cannot write a frame to " + core::quotePath(d.options.directory) +
                             ": export finished");
        }
        if (index != d.nextIndex) {
            throw WriteError("cannot write frame " + std::to_string(index) + " to " +
                             core::quotePath(d.options.directory) + ": frame " +
                             std::to_string(d.nextIndex) + " comes first");
        }
        d.rethrowSyncError();
    } catch (...) {
        discardFrameFiles(index);
        throw;
    }
    frame.spectrumSizeBefore = d.spectrumTable->size();
    frame.componentSizeBefore = d.componentTable->size();
    try {
        auto start = std::chrono::steady_clock::now();
        d.spectrumChunk.clear();
        for (const SpectrumRow& row : spectrum) {
            for (const double value : {info.time, row.w, row.target}) {
                appendNumber(d.spectrumChunk, value);
                d.spectrumChunk += ',';
            }
            appendNumber(d.spectrumChunk, row.effective);
            d.spectrumChunk += '\n';
        }
        d.componentChunk.clear();
        for (const ComponentRow& row : components) {
            appendNumber(d.componentChunk, info.time);
            d.componentChunk += ',' + std::to_string(row.id);
            for (const double value :
                 {row.w, thetaDegrees(row.theta), row.kx, row.kz, row.amplitude, row.target}) {
                d.componentChunk += ',';
                appendNumber(d.componentChunk, value);
            }
            d.componentChunk += '\n';
        }
        d.spectrumTable->append(d.spectrumChunk);
        try {
            d.componentTable->append(d.componentChunk);
        } catch (...) {
            d.spectrumTable->truncate(frame.spectrumSizeBefore); // both tables end at one frame
            throw;
        }
        d.timings.tables += secondsSince(start);

        frame.bytes = d.folder.size(frame.surfaceName) + d.folder.size(frame.componentName);
        for (int piece = 0; piece < d.options.surfacePieces; ++piece) {
            frame.bytes += d.folder.size(surfacePieceName(index, piece));
        }
        d.frameBytes += frame.bytes;
        if (d.options.durable) {
            {
                std::unique_lock lock(d.mutex);
                d.changed.wait(lock,
                               [&] { return d.pending.size() < kMaxPendingFrames || d.syncError; });
                d.pending.push_back(frame);
            }
            d.changed.notify_all();
        } else {
            start = std::chrono::steady_clock::now();
            d.commit(frame);
            d.timings.index += secondsSince(start);
        }
    } catch (...) {
        d.removeUnlisted(frame);
        d.spectrumTable->truncate(frame.spectrumSizeBefore);
        d.componentTable->truncate(frame.componentSizeBefore);
        throw;
    }
    ++d.nextIndex;
}

void ExportWriter::finish() {
    Impl& d = *m_impl;
    if (d.finished) {
        return;
    }
    d.finished = true;
    d.stopSyncer();
    d.timings.index += d.indexSeconds;
    d.timings.surface = d.worker.m_impl->surfaceSeconds;
    d.timings.components = d.worker.m_impl->componentSeconds;
    std::optional<WriteError> failure;
    if (d.syncError) {
        d.discardUncommitted();
        try {
            std::rethrow_exception(d.syncError);
        } catch (const WriteError& error) {
            failure = error;
        } catch (const std::exception& error) {
            failure = WriteError(error.what());
        }
    }
    for (auto* table : {&d.spectrumTable, &d.componentTable}) {
        if (table->has_value()) {
            try {
                (*table)->close(d.options.durable);
            } catch (const WriteError& error) {
                if (!failure) {
                    failure = error;
                }
            }
        }
    }
    if (d.options.durable) {
        d.folder.syncEntries();
    }
    if (failure) {
        throw *failure;
    }
}

std::size_t ExportWriter::frameCount() const {
    return m_impl->committed;
}

std::uint64_t ExportWriter::bytesWritten() const {
    const Impl& d = *m_impl;
    std::uint64_t bytes = d.frameBytes;
    for (const auto* table : {&d.spectrumTable, &d.componentTable}) {
        if (table->has_value()) {
            bytes += (*table)->size();
        }
    }
    return bytes + d.indexBytes;
}

const ExportTimings& ExportWriter::timings() const {
    return m_impl->timings;
}

const std::string& ExportWriter::directory() const {
    return m_impl->options.directory;
}

} // namespace seastate::vis
