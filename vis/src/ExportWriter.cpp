// Writes the export folder frame by frame, keeping it a valid series after every step.
#include "AtomicFile.h"
#include "ComponentPoints.h"
#include "CsvAppender.h"
#include "PolyDataFile.h"
#include "PvdSeries.h"

#include <seastate/vis/ExportWriter.h>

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

constexpr const char* kSpectrumHeader = "t,w,S_target,S_effective";
constexpr const char* kComponentsHeader = "t,id,w,theta,kx,kz,amplitude,target";

/// Files of a SeaState series (and their temporaries), the ones --force replaces.
bool isSeriesFile(const std::string& name) {
    static const std::regex pattern(
        R"(((surface|components)(\.pvd|_[0-9]+\.vtp)|spectrum\.csv|components\.csv)(\.tmp)?)");
    return std::regex_match(name, pattern);
}

void prepareDirectory(const ExportOptions& options) {
    const fs::path dir(options.directory);
    std::error_code error;
    const fs::file_status status = fs::status(dir, error);
    if (fs::exists(status)) {
        if (!fs::is_directory(status)) {
            throw NotAFolder("cannot write to " + options.directory + ": it is not a folder");
        }
        std::vector<fs::path> files;
        bool other = false;
        for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
            if (isSeriesFile(it->path().filename().string())) {
                files.push_back(it->path());
            } else {
                other = true;
            }
        }
        if (error) {
            throw WriteError("cannot read folder " + options.directory + ": " + error.message());
        }
        if ((other || !files.empty()) && !options.force) {
            throw DirectoryNotEmpty("output folder " + options.directory + " is not empty");
        }
        for (const fs::path& file : files) {
            if (!fs::remove(file, error) && error) {
                throw WriteError("cannot remove " + file.string() + ": " + error.message());
            }
        }
    } else if (!fs::create_directories(dir, error) && error) {
        throw WriteError("cannot create folder " + options.directory + ": " + error.message());
    }
}

/// %.12g, the precision of SeaState's other CSV output.
void appendNumber(std::string& out, double value) {
    char buffer[32];
    const int length = std::snprintf(buffer, sizeof buffer, "%.12g", value);
    out.append(buffer, static_cast<std::size_t>(length));
}

std::uint64_t fileSize(const std::string& path) {
    std::error_code error;
    const auto size = fs::file_size(path, error);
    return error ? 0 : static_cast<std::uint64_t>(size);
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

/// A frame whose files are written and renamed but not yet listed in the .pvd files.
struct PendingFrame {
    std::size_t index = 0;
    double time = 0.0;
    std::string surfacePath, componentPath;
    std::uint64_t spectrumSizeBefore = 0, componentSizeBefore = 0; ///< table sizes before its rows
    std::uint64_t bytes = 0;                                       ///< size of its two files
};

struct ExportWriter::Impl {
    ExportOptions options;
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
        : options(o), worker(o.compression, o.compressionLevel), surfaceSeries(path("surface.pvd")),
          componentSeries(path("components.pvd")) {}

    std::string path(const std::string& name) const {
        return (fs::path(options.directory) / name).string();
    }

    /// Lists one frame in both .pvd files and rewrites them, one after the other, so that a
    /// crash leaves the two indexes at most one frame apart. Throws WriteError with the in-memory
    /// series as they were. If components.pvd already names the frame when surface.pvd fails and
    /// cannot be restored, the frame is recorded in `partlyListed` and its files must stay.
    void commit(const PendingFrame& frame) {
        componentSeries.add(frame.time, fs::path(frame.componentPath).filename().string());
        surfaceSeries.add(frame.time, fs::path(frame.surfacePath).filename().string());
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
        indexBytes = fileSize(surfaceSeries.path()) + fileSize(componentSeries.path());
    }

    /// Removes the files of a frame that no .pvd file names.
    void removeUnlisted(const PendingFrame& frame) {
        if (partlyListed != frame.index) {
            detail::removeQuietly(frame.surfacePath);
            detail::removeQuietly(frame.componentPath);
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
                detail::syncFile(frame.surfacePath);
                detail::syncFile(frame.componentPath);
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

ExportWriter::ExportWriter(const ExportOptions& options) {
    prepareDirectory(options);
    m_impl = std::make_unique<Impl>(options);
    Impl& d = *m_impl;
    d.surfaceSeries.write(options.durable);
    d.componentSeries.write(options.durable);
    d.spectrumTable.emplace(d.path("spectrum.csv"), kSpectrumHeader);
    d.componentTable.emplace(d.path("components.csv"), kComponentsHeader);
    if (options.durable) {
        detail::syncDirectory(options.directory);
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
    double surfaceSeconds = 0.0, componentSeconds = 0.0;
};

FrameFileWriter::FrameFileWriter(Compression compression, int compressionLevel)
    : m_impl(std::make_unique<Impl>(compression, compressionLevel)) {}

FrameFileWriter::~FrameFileWriter() = default;

void ExportWriter::writeFrameFiles(FrameFileWriter& worker, std::size_t index,
                                   const FrameInfo& info, const SurfacePolyData& surface,
                                   const std::vector<ComponentRow>& components) const {
    const Impl& d = *m_impl;
    FrameFileWriter::Impl& w = *worker.m_impl;
    const std::string surfacePath = d.path(frameFileName("surface", index));
    const std::string componentPath = d.path(frameFileName("components", index));
    // Durable output syncs in the syncer thread, so the files themselves are written unsynced.
    auto start = std::chrono::steady_clock::now();
    w.surfaceFile.write(surface.polyData(), surfacePath, false);
    w.surfaceSeconds += secondsSince(start);
    try {
        start = std::chrono::steady_clock::now();
        w.componentPoints.update(info.time, components);
        w.componentFile.write(w.componentPoints.polyData(), componentPath, false);
        w.componentSeconds += secondsSince(start);
    } catch (...) {
        detail::removeQuietly(surfacePath);
        throw;
    }
}

void ExportWriter::discardFrameFiles(std::size_t index) const {
    detail::removeQuietly(m_impl->path(frameFileName("surface", index)));
    detail::removeQuietly(m_impl->path(frameFileName("components", index)));
}

std::size_t ExportWriter::nextFrameIndex() const {
    return m_impl->nextIndex;
}

void ExportWriter::writeFrame(const FrameInfo& info, const SurfacePolyData& surface,
                              const std::vector<ComponentRow>& components,
                              const std::vector<SpectrumRow>& spectrum) {
    Impl& d = *m_impl;
    if (d.finished) {
        throw WriteError("cannot write a frame to " + d.options.directory + ": export finished");
    }
    d.rethrowSyncError();
    writeFrameFiles(d.worker, d.nextIndex, info, surface, components);
    commitFrame(d.nextIndex, info, components, spectrum);
}

void ExportWriter::commitFrame(std::size_t index, const FrameInfo& info,
                               const std::vector<ComponentRow>& components,
                               const std::vector<SpectrumRow>& spectrum) {
    Impl& d = *m_impl;
    PendingFrame frame;
    frame.index = index;
    frame.time = info.time;
    frame.surfacePath = d.path(frameFileName("surface", frame.index));
    frame.componentPath = d.path(frameFileName("components", frame.index));
    try {
        if (d.finished) {
            throw WriteError("cannot write a frame to " + d.options.directory +
                             ": export finished");
        }
        if (index != d.nextIndex) {
            throw WriteError("cannot write frame " + std::to_string(index) + " to " +
                             d.options.directory + ": frame " + std::to_string(d.nextIndex) +
                             " comes first");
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
                 {row.w, row.theta, row.kx, row.kz, row.amplitude, row.target}) {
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

        frame.bytes = fileSize(frame.surfacePath) + fileSize(frame.componentPath);
        d.frameBytes += frame.bytes;
        if (d.options.durable) {
            {
                std::lock_guard lock(d.mutex);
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
        detail::syncDirectory(d.options.directory);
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
