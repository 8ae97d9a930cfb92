// Tests the exporter with writer threads: every frame listed in order, real timings and progress,
// a stop request ends it with a valid series, and a failure keeps every frame before it.
#include "ExportTestUtil.h"
#include "TestMesh.h"

#include <seastate/core/common/Limits.h>
#include <seastate/vis/export/ParallelExport.h>

#include <gtest/gtest.h>
#include <vtkFieldData.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>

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

ExportOptions parallelOptions(const test::ScratchDir& dir) {
    ExportOptions o;
    o.directory = dir.str();
    o.compression = Compression::Zlib;
    return o;
}

/// The listed frames have times 0, 0.25, ... in order and name existing files.
void expectSeriesInOrder(const test::ScratchDir& dir, std::size_t frames) {
    const auto entries = test::readPvd(dir.path() / "surface.pvd");
    ASSERT_EQ(entries.size(), frames);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        EXPECT_EQ(entries[i].first, 0.25 * static_cast<double>(i));
        EXPECT_EQ(entries[i].second, frameFileName("surface", i));
        EXPECT_EQ(test::readVtp(dir.path() / entries[i].second)
                      ->GetFieldData()
                      ->GetArray("Time")
                      ->GetTuple1(0),
                  entries[i].first);
    }
    EXPECT_EQ(test::readPvd(dir.path() / "components.pvd").size(), frames);
    EXPECT_EQ(test::readLines(dir.path() / "spectrum.csv").size(), 1 + frames);
    EXPECT_TRUE(test::temporaries(dir.path()).empty());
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
    ParallelExport exporter(parallelOptions(dir), kArrayHeight | kArrayNormals, 2);
    std::vector<ExportProgress> seen;
    const ExportResult result = exporter.run(
        kFrames, TestSource(), {}, [&](const ExportProgress& now) { seen.push_back(now); });
    EXPECT_TRUE(result.failure.empty()) << result.failure;
    EXPECT_FALSE(result.stopped);
    EXPECT_EQ(result.frames, static_cast<std::size_t>(kFrames));
    EXPECT_EQ(result.bytes, exporter.writer().bytesWritten());
    expectSeriesInOrder(dir, kFrames);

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

TEST(ParallelExport, AStopRequestEndsWithAValidSeries) {
    test::ScratchDir dir;
    ParallelExport exporter(parallelOptions(dir), kAllSurfaceArrays, 2);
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
    expectSeriesInOrder(dir, result.frames);
    // No file of a dropped frame is left behind.
    EXPECT_FALSE(fs::exists(dir.path() / frameFileName("surface", result.frames)));
}

TEST(ParallelExport, AFailureKeepsEveryFrameBeforeIt) {
    test::ScratchDir dir;
    ParallelExport exporter(parallelOptions(dir), kArrayHeight, 2);
    const ExportResult result = exporter.run(20, TestSource(7));
    EXPECT_EQ(result.failure, "test source failed at frame 7");
    EXPECT_FALSE(result.stopped);
    EXPECT_EQ(result.frames, 7U);
    expectSeriesInOrder(dir, 7);
    EXPECT_FALSE(fs::exists(dir.path() / frameFileName("surface", 7)));
}

TEST(ParallelExport, OneWriterThreadWritesTheSameSeries) {
    test::ScratchDir dir;
    ParallelExport exporter(parallelOptions(dir), kArrayHeight, 1);
    const ExportResult result = exporter.run(5, TestSource());
    EXPECT_TRUE(result.failure.empty()) << result.failure;
    expectSeriesInOrder(dir, 5);
    EXPECT_THROW(exporter.run(5, TestSource()), std::invalid_argument); // once only
}

TEST(ParallelExport, RefusesNoWriterThreads) {
    test::ScratchDir dir;
    EXPECT_THROW(ParallelExport(parallelOptions(dir), kArrayHeight, 0), std::invalid_argument);
}

} // namespace
} // namespace seastate::vis
