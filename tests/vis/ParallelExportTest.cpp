// Tests the exporter with writer threads and without (frames written on the calling thread): every
// frame listed in order, the same files either way, real timings and progress, a stop request
// ends it with a valid series, and a failure keeps every frame before it.
#include "ExportTestUtil.h"
#include "FileSizeLimit.h"
#include "TestMesh.h"

#include <seastate/core/common/Limits.h>
#include <seastate/vis/export/ParallelExport.h>
#include <seastate/vis/export/VtkThreads.h>

#include <gtest/gtest.h>
#include <vtkFieldData.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <thread>
#include <unistd.h>

namespace seastate::vis {
namespace {

namespace fs = std::filesystem;

/// Frames of a small lattice at t = 0.25 i; `failAt` >= 0 makes that frame's production throw.
class TestSource {
public:
    explicit TestSource(long long failAt = -1)
        : m_mesh(test::makeLattice(9, 9, 1.0)), m_failAt(failAt) {}
    void operator()(long long index, ExportFrame& frame) {
        if (index == m_failAt) {
            throw std::runtime_error("test source failed at frame " + std::to_string(index));
        }
        if (std::find(m_meshed.begin(), m_meshed.end(), &frame) == m_meshed.end()) {
            frame.surface.setMesh(m_mesh.restX, m_mesh.restZ, m_mesh.triangles);
            m_meshed.push_back(&frame);
        }
        frame.info = FrameInfo{};
        frame.info.time = 0.25 * static_cast<double>(index);
        test::fillOutput(frame.surface.output(), m_mesh, frame.info.time);
        frame.surface.update(frame.info);
        frame.components.assign(1, ComponentRow{index, 0.5, 0.0, 0.02, 0.0, 0.1, 0.1});
        frame.spectrum.assign(1, SpectrumRow{0.5, 1.0, 0.9});
    }

private:
    test::Lattice m_mesh;
    long long m_failAt;
    std::vector<const ExportFrame*> m_meshed;
};

ExportOptions parallelOptions(const fs::path& dir) {
    ExportOptions o;
    o.directory = dir.string();
    o.compression = Compression::Zlib;
    return o;
}

/// The listed frames have times 0, 0.25, ... in order and name existing files.
void expectSeriesInOrder(const fs::path& dir, std::size_t frames) {
    const auto entries = test::readPvd(dir / "surface.pvd");
    ASSERT_EQ(entries.size(), frames);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        EXPECT_EQ(entries[i].first, 0.25 * static_cast<double>(i));
        EXPECT_EQ(entries[i].second, frameFileName("surface", i));
        EXPECT_EQ(
            test::readVtp(dir / entries[i].second)->GetFieldData()->GetArray("Time")->GetTuple1(0),
            entries[i].first);
    }
    EXPECT_EQ(test::readPvd(dir / "components.pvd").size(), frames);
    EXPECT_EQ(test::readLines(dir / "spectrum.csv").size(), 1 + frames);
    EXPECT_TRUE(test::temporaries(dir).empty());
}

/// Threads of this process now (the entries of /proc/self/task).
std::size_t threadsNow() {
    const fs::directory_iterator tasks("/proc/self/task");
    return static_cast<std::size_t>(std::distance(begin(tasks), end(tasks)));
}

/// Every file of a folder by name, with its bytes.
std::map<std::string, std::string> folderBytes(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        std::ifstream in(entry.path(), std::ios::binary);
        files[entry.path().filename().string()] =
            std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    return files;
}

/// What a run saw of itself while its frames were produced.
struct Observed {
    ExportResult result;
    std::vector<std::size_t> threads;              ///< threads of the process, per frame produced
    std::vector<std::thread::id> producers;        ///< the thread that produced each frame
    std::vector<std::size_t> listedBeforeProduced; ///< frames listed when each was produced
};

/// Exports `frames` frames into `dir` with `writerThreads` writer threads and watches it.
Observed observedRun(const fs::path& dir, int writerThreads, long long frames, bool durable) {
    ExportOptions options = parallelOptions(dir);
    options.durable = durable;
    ParallelExport exporter(options, kArrayHeight | kArrayNormals, writerThreads);
    Observed seen;
    TestSource source;
    seen.result = exporter.run(frames, [&](long long index, ExportFrame& frame) {
        seen.threads.push_back(threadsNow());
        seen.producers.push_back(std::this_thread::get_id());
        seen.listedBeforeProduced.push_back(exporter.writer().frameCount());
        source(index, frame);
    });
    return seen;
}

TEST(ExportFrameCount, CountsBothEndsAndSurvivesRounding) {
    EXPECT_EQ(exportFrameCount(1.0, 4.0), 5.0);
    EXPECT_EQ(exportFrameCount(0.0, 10.0), 1.0);
    EXPECT_EQ(exportFrameCount(2.3, 10.0), 24.0); // 2.3 * 10 = 22.999999999999996
    EXPECT_EQ(exportFrameCount(0.29, 10.0), 3.0);
    // A window's ends round to the grid the same way: 0.3 * 10 = 3.0000000000000004.
    EXPECT_EQ(exportFrameNumbers(0.3, 2.3, 10.0).first, 3.0);
    EXPECT_EQ(exportFrameNumbers(0.3, 2.3, 10.0).last, 23.0);
    EXPECT_EQ(exportFrameNumbers(0.25, 0.95, 10.0).first, 3.0);
    EXPECT_EQ(exportFrameNumbers(0.25, 0.95, 10.0).last, 9.0);
    EXPECT_LT(exportFrameNumbers(0.51, 0.55, 10.0).last,
              exportFrameNumbers(0.51, 0.55, 10.0).first);
    EXPECT_GT(exportFrameCount(1e6, 1000.0), static_cast<double>(core::limits::kMaxRunFrames));
}

TEST(ParallelExport, WritesEveryFrameInOrderWithRealTimings) {
    test::ScratchDir dir;
    constexpr long long kFrames = 12;
    ParallelExport exporter(parallelOptions(dir.path()), kArrayHeight | kArrayNormals, 2);
    std::vector<ExportProgress> seen;
    const ExportResult result = exporter.run(
        kFrames, TestSource(), {}, [&](const ExportProgress& now) { seen.push_back(now); });
    EXPECT_TRUE(result.failure.empty()) << result.failure;
    EXPECT_FALSE(result.stopped);
    EXPECT_EQ(result.frames, static_cast<std::size_t>(kFrames));
    EXPECT_EQ(result.bytes, exporter.writer().bytesWritten());
    expectSeriesInOrder(dir.path(), kFrames);

    // Each stage's time is measured (the writer threads' file times are summed), and the
    // per-thread sums cannot exceed the threads' share of the wall-clock time.
    EXPECT_GT(result.writing.surface, 0.0);
    EXPECT_GT(result.writing.components, 0.0);
    EXPECT_GT(result.writing.tables, 0.0);
    EXPECT_GT(result.writing.index, 0.0);
    EXPECT_GT(result.produce, 0.0);
    EXPECT_LE(result.writing.surface + result.writing.components, 2.0 * result.seconds);
    EXPECT_NEAR(result.framesPerSecond(), static_cast<double>(kFrames) / result.seconds, 1e-9);

    ASSERT_FALSE(seen.empty());
    for (std::size_t i = 1; i < seen.size(); ++i) {
        EXPECT_GE(seen[i].framesWritten, seen[i - 1].framesWritten);
        EXPECT_GE(seen[i].seconds, seen[i - 1].seconds);
        EXPECT_GE(seen[i].writing.surface, seen[i - 1].writing.surface);
    }
    EXPECT_EQ(seen.back().framesWritten, static_cast<std::size_t>(kFrames));
    EXPECT_EQ(seen.back().framesTotal, static_cast<std::size_t>(kFrames));
    EXPECT_EQ(seen.back().writing.surface, result.writing.surface);
}

TEST(ParallelExport, NoWriterThreadWritesTheThreadedRunsFilesOnTheCallingThread) {
    test::ScratchDir dir;
    constexpr long long kFrames = 12;
    runVtkLoopsOnCallingThread(); // or VTK's XML writer starts a thread pool for array ranges
    const std::size_t before = threadsNow();
    // Not durable: ExportWriter's index syncer (a thread of its own, waiting on fsync) stays out.
    const Observed threaded = observedRun(dir.path() / "threaded", 2, kFrames, false);
    const Observed alone = observedRun(dir.path() / "inline", 0, kFrames, false);
    ASSERT_TRUE(threaded.result.failure.empty()) << threaded.result.failure;
    ASSERT_TRUE(alone.result.failure.empty()) << alone.result.failure;
    expectSeriesInOrder(dir.path() / "inline", kFrames);

    // The two writer threads are seen while the frames are produced; without them, no thread but
    // the caller, which writes and lists each frame before it produces the next.
    ASSERT_EQ(threaded.threads.size(), static_cast<std::size_t>(kFrames));
    ASSERT_EQ(alone.threads.size(), static_cast<std::size_t>(kFrames));
    for (std::size_t i = 0; i < alone.threads.size(); ++i) {
        EXPECT_EQ(threaded.threads[i], before + 2) << "frame " << i;
        EXPECT_EQ(alone.threads[i], before) << "frame " << i;
        EXPECT_EQ(alone.producers[i], std::this_thread::get_id());
        EXPECT_EQ(alone.listedBeforeProduced[i], i);
    }
    EXPECT_EQ(threadsNow(), before);

    // The same files, byte for byte.
    const auto expected = folderBytes(dir.path() / "threaded");
    const auto actual = folderBytes(dir.path() / "inline");
    ASSERT_EQ(actual.size(), expected.size());
    for (const auto& [name, bytes] : expected) {
        const auto found = actual.find(name);
        ASSERT_NE(found, actual.end()) << name;
        EXPECT_TRUE(found->second == bytes) << name;
    }
    EXPECT_EQ(alone.result.bytes, threaded.result.bytes);

    // Every stage is timed, and on one thread the stages add up to no more than the run.
    const ExportResult& r = alone.result;
    EXPECT_GT(r.writing.surface, 0.0);
    EXPECT_GT(r.writing.components, 0.0);
    EXPECT_GT(r.writing.tables, 0.0);
    EXPECT_GT(r.writing.index, 0.0);
    EXPECT_GT(r.produce, 0.0);
    EXPECT_LE(r.produce + r.writing.surface + r.writing.components + r.writing.tables +
                  r.writing.index,
              r.seconds);
}

TEST(ParallelExport, NoWriterThreadLeavesDurableSyncingToTheIndexSyncer) {
    test::ScratchDir dir;
    runVtkLoopsOnCallingThread();
    const std::size_t before = threadsNow();
    const Observed alone = observedRun(dir.path(), 0, 6, true);
    ASSERT_TRUE(alone.result.failure.empty()) << alone.result.failure;
    expectSeriesInOrder(dir.path(), 6);
    for (std::size_t i = 0; i < alone.threads.size(); ++i) {
        EXPECT_EQ(alone.threads[i], before + 1) << "frame " << i; // ExportWriter's syncer only
        EXPECT_EQ(alone.producers[i], std::this_thread::get_id());
    }
}

/// The exporter with 0, 1 and 2 writer threads.
class ParallelExportWriters : public ::testing::TestWithParam<int> {};

TEST_P(ParallelExportWriters, AStopRequestEndsWithAValidSeries) {
    test::ScratchDir dir;
    ParallelExport exporter(parallelOptions(dir.path()), kAllSurfaceArrays, GetParam());
    std::atomic<bool> stop{false};
    const ExportResult result = exporter.run(
        1000, TestSource(), [&] { return stop.load(); },
        [&](const ExportProgress& now) {
            if (now.framesWritten >= 3) {
                stop = true;
            }
        });
    EXPECT_TRUE(result.failure.empty()) << result.failure;
    EXPECT_TRUE(result.stopped);
    EXPECT_GE(result.frames, 3U);
    EXPECT_LT(result.frames, 1000U);
    expectSeriesInOrder(dir.path(), result.frames);
    // No file of a dropped frame is left behind.
    EXPECT_FALSE(fs::exists(dir.path() / frameFileName("surface", result.frames)));
}

TEST_P(ParallelExportWriters, AFailureKeepsEveryFrameBeforeIt) {
    test::ScratchDir dir;
    ParallelExport exporter(parallelOptions(dir.path()), kArrayHeight, GetParam());
    const ExportResult result = exporter.run(20, TestSource(7));
    EXPECT_EQ(result.failure, "test source failed at frame 7");
    EXPECT_FALSE(result.stopped);
    EXPECT_EQ(result.frames, 7U);
    expectSeriesInOrder(dir.path(), 7);
    EXPECT_FALSE(fs::exists(dir.path() / frameFileName("surface", 7)));
}

TEST_P(ParallelExportWriters, WritesTheSeriesOnce) {
    test::ScratchDir dir;
    ParallelExport exporter(parallelOptions(dir.path()), kArrayHeight, GetParam());
    const ExportResult result = exporter.run(5, TestSource());
    EXPECT_TRUE(result.failure.empty()) << result.failure;
    expectSeriesInOrder(dir.path(), 5);
    EXPECT_THROW(exporter.run(5, TestSource()), std::invalid_argument); // once only
}

INSTANTIATE_TEST_SUITE_P(WriterThreads, ParallelExportWriters, ::testing::Values(0, 1, 2));

/// Exports up to 200 frames into `dir` with `writerThreads` writer threads in a child process
/// whose files may not grow past `bytes` (FileSizeLimit.h). Returns the frames the child listed,
/// -1 when it did not exit; its failure message is in `failure`.
long long framesUnderFileSizeLimit(const fs::path& dir, int writerThreads, rlim_t bytes,
                                   std::string& failure) {
    const fs::path message = dir.string() + ".failure";
    const int status = test::exitStatusUnderFileSizeLimit(bytes, [&] {
        try {
            ParallelExport exporter(parallelOptions(dir), kArrayHeight, writerThreads);
            const ExportResult result = exporter.run(200, TestSource());
            std::ofstream(message) << result.failure << '\n';
            return static_cast<int>(result.frames);
        } catch (...) {
            return 255; // the folder could not be opened
        }
    });
    if (status < 0) {
        return -1;
    }
    const std::vector<std::string> lines = test::readLines(message);
    failure = lines.empty() ? std::string() : lines.front();
    return status == 255 ? -1 : status;
}

TEST(ParallelExport, AWriteErrorEndsTheRunAtTheSameFrameWithOrWithoutWriterThreads) {
    test::ScratchDir dir;
    {
        ParallelExport probe(parallelOptions(dir.path() / "probe"), kArrayHeight, 0);
        ASSERT_TRUE(probe.run(1, TestSource()).failure.empty());
    }
    // Room for a frame's files; the indexes and tables, which grow by a line a frame, reach the
    // limit some tens of frames later.
    const auto frameBytes = fs::file_size(dir.path() / "probe" / frameFileName("surface", 0));
    const rlim_t limit = frameBytes + 2000;
    std::string threadedFailure;
    std::string aloneFailure;
    const long long threaded =
        framesUnderFileSizeLimit(dir.path() / "threaded", 2, limit, threadedFailure);
    const long long alone = framesUnderFileSizeLimit(dir.path() / "inline", 0, limit, aloneFailure);
    ASSERT_GT(alone, 0);
    ASSERT_LT(alone, 200);
    EXPECT_EQ(alone, threaded);
    EXPECT_FALSE(aloneFailure.empty());
    // The same message, but for the folder it names.
    std::string expected = threadedFailure;
    const std::string threadedName = "threaded";
    if (const auto at = expected.find(threadedName); at != std::string::npos) {
        expected.replace(at, threadedName.size(), "inline");
    }
    EXPECT_EQ(aloneFailure, expected);
    const auto listed = static_cast<std::size_t>(alone);
    expectSeriesInOrder(dir.path() / "inline", listed);
    EXPECT_FALSE(fs::exists(dir.path() / "inline" / frameFileName("surface", listed)));
    EXPECT_FALSE(fs::exists(dir.path() / "inline" / frameFileName("components", listed)));
}

TEST(ParallelExport, RefusesANegativeWriterCount) {
    test::ScratchDir dir;
    EXPECT_THROW(ParallelExport(parallelOptions(dir.path()), kArrayHeight, -1),
                 std::invalid_argument);
}

} // namespace
} // namespace seastate::vis
