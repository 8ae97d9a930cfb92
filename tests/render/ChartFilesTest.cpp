// Charts saved at a chosen size and as vector files (vis/ChartFiles.h, ChartPages): every chart of
// the Charts dock, the gauges' and the Directions chart drawn alone on a page of the size asked,
// and written as SVG, PDF and EPS, each read back: the picture's size and that it is not blank;
// the file's header, a sensible size, and the chart's own text inside it.
#include <seastate/vis/charts/ChartFiles.h>
#include <seastate/vis/charts/ChartOverlays.h>
#include <seastate/vis/charts/DirectionChart.h>
#include <seastate/vis/charts/GaugeCharts.h>

#include <gtest/gtest.h>
#include <vtkImageData.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace seastate;

namespace {

/// A folder of the test's own, removed afterwards.
class TempDir {
public:
    TempDir() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "seastate-chart-files-XXXXXX").string();
        m_path = mkdtemp(pattern.data());
    }
    ~TempDir() { std::filesystem::remove_all(m_path); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string file(const std::string& name) const { return (m_path / name).string(); }

private:
    std::filesystem::path m_path;
};

std::string contents(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A 14 m/s-like sea's curves: a peaked target, cells under it, 40 components.
void fill(vis::ChartOverlays& charts) {
    vis::SpectrumChartData s;
    for (int i = 1; i <= 100; ++i) {
        const double w = 0.03 * i;
        s.w.push_back(w);
        s.target.push_back(w > 0.2 ? 3.0 * std::exp(-std::pow((w - 0.6) / 0.15, 2.0)) : 0.0);
    }
    vis::AmplitudeChartData a;
    for (int c = 0; c < 40; ++c) {
        const double w = 0.4 + 0.02 * c;
        s.cells.push_back({w - 0.01, w + 0.01, 3.0 * std::exp(-std::pow((w - 0.6) / 0.15, 2.0))});
        a.id.push_back(static_cast<std::uint64_t>(c));
        a.w.push_back(w);
        a.theta.push_back(0.1 * (c % 5 - 2));
        a.k.push_back(w * w / 9.81);
        a.relative.push_back(a.theta.back());
        a.dw.push_back(0.02);
        a.amplitude.push_back(0.5 + 0.01 * c);
        a.target.push_back(0.5 + 0.01 * c);
    }
    s.bandMin = 0.4;
    s.bandMax = 1.2;
    s.peak = 0.6;
    s.hs = s.hsTarget = 5.1;
    s.tp = 10.5;
    charts.setSpectrum(s);
    charts.setAmplitudes(a);
    charts.setHistory({{0.0, 10.0, 20.0}, {5.0, 5.1, 5.1}, {5.1, 5.1, 5.1}});
}

/// Whether the image has at least two distinct colours (a chart, not an empty page).
bool drawn(vtkImageData* image) {
    const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
    const vtkIdType n = image->GetNumberOfPoints() * image->GetNumberOfScalarComponents();
    for (vtkIdType i = 1; i < n; ++i) {
        if (pixels[i] != pixels[0]) {
            return true;
        }
    }
    return false;
}

void expectSize(vtkImageData* image, int width, int height) {
    ASSERT_NE(image, nullptr);
    int dims[3] = {0, 0, 0};
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], width);
    EXPECT_EQ(dims[1], height);
    EXPECT_TRUE(drawn(image));
}

/// Reads back an SVG, PDF and EPS written by `write(path)` and checks each holds `text`.
template <class Write>
void expectVectorFiles(const TempDir& dir, const std::string& stem, const std::string& text,
                       Write write) {
    const std::vector<std::pair<std::string, std::string>> formats{
        {".svg", "<svg"}, {".pdf", "%PDF-"}, {".eps", "%!PS-Adobe"}};
    for (const auto& [extension, header] : formats) {
        const std::string path = dir.file(stem + extension);
        write(path);
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        EXPECT_FALSE(std::filesystem::exists(dir.file(stem + ".partial" + extension)));
        const std::string file = contents(path);
        EXPECT_NE(file.substr(0, 400).find(header), std::string::npos) << path;
        EXPECT_GT(file.size(), 2000U) << path;
        EXPECT_LT(file.size(), 20'000'000U) << path;
        if (extension != ".pdf") { // PDF text is in (possibly compressed) content streams
            EXPECT_NE(file.find(text), std::string::npos) << path << " lacks " << text;
        }
    }
}

} // namespace

TEST(ChartFiles, formatsFollowTheExtension) {
    EXPECT_EQ(vis::chartFileFormat("a/b.PNG"), vis::ChartFileFormat::Png);
    EXPECT_EQ(vis::chartFileFormat("b.svg"), vis::ChartFileFormat::Svg);
    EXPECT_EQ(vis::chartFileFormat("b.Pdf"), vis::ChartFileFormat::Pdf);
    EXPECT_EQ(vis::chartFileFormat("b.eps"), vis::ChartFileFormat::Eps);
    EXPECT_EQ(vis::chartFileFormat("b.csv"), vis::ChartFileFormat::Csv);
    EXPECT_FALSE(vis::chartFileFormat("b.jpg"));
    EXPECT_FALSE(vis::chartFileFormat("svg"));
    EXPECT_TRUE(vis::isVectorFormat(vis::ChartFileFormat::Eps));
    EXPECT_FALSE(vis::isVectorFormat(vis::ChartFileFormat::Png));
}

TEST(ChartFiles, everyDockChartRendersAtTheSizeAsked) {
    vis::ChartOverlays charts;
    fill(charts);
    for (int chart = 0; chart < 3; ++chart) {
        expectSize(charts.renderImage(chart, 1200, 800), 1200, 800);
    }
    expectSize(charts.renderImage(0, 300, 2000), 300, 2000);
    EXPECT_THROW(charts.renderImage(3, 100, 100), std::invalid_argument);
    EXPECT_THROW(charts.renderImage(0, 8, 100), std::invalid_argument);
    EXPECT_THROW(charts.renderImage(0, 100, 9000), std::invalid_argument);
}

TEST(ChartFiles, dockChartsWriteVectorFilesWithTheirText) {
    const TempDir dir;
    vis::ChartOverlays charts;
    fill(charts);
    expectVectorFiles(dir, "spectrum", "w (rad/s)",
                      [&](const std::string& path) { charts.writeVector(0, 900, 600, path); });
    expectVectorFiles(dir, "amplitudes", "approaching",
                      [&](const std::string& path) { charts.writeVector(1, 900, 600, path); });
    expectVectorFiles(dir, "hs", "t (s)",
                      [&](const std::string& path) { charts.writeVector(2, 600, 400, path); });
    EXPECT_THROW(charts.writeVector(0, 900, 600, dir.file("spectrum.png")), std::invalid_argument);
    EXPECT_THROW(charts.writeVector(0, 900, 600, "/nonexistent-folder/spectrum.svg"),
                 std::runtime_error);
}

TEST(ChartFiles, directionsChartRendersAndWritesVectorFiles) {
    vis::ChartOverlays charts;
    fill(charts);
    vis::DirectionChart directions;
    directions.setData(charts.amplitudes(), 0.0);
    expectSize(directions.renderImage(1000, 1000), 1000, 1000);
    const TempDir dir;
    expectVectorFiles(dir, "directions", "steady",
                      [&](const std::string& path) { directions.writeVector(800, 700, path); });
}

TEST(ChartFiles, gaugeChartsWriteVectorFiles) {
    vis::GaugeChartData data;
    data.now = 30.0;
    vis::GaugeChartData::Gauge gauge;
    gauge.label = "1 (0, 0) m";
    for (int i = 0; i < 300; ++i) {
        gauge.t.push_back(0.1 * i);
        gauge.eta.push_back(std::sin(0.6 * 0.1 * i));
    }
    for (int i = 1; i < 50; ++i) {
        gauge.w.push_back(0.05 * i);
        gauge.density.push_back(std::exp(-std::pow(0.05 * i - 0.6, 2.0) / 0.02));
    }
    gauge.resolved = true;
    data.gauges.push_back(gauge);
    vis::GaugeCharts gauges;
    gauges.setData(data);
    expectSize(gauges.renderImage(1, 640, 480), 640, 480);
    const TempDir dir;
    expectVectorFiles(dir, "elevation", "1 (0, 0) m",
                      [&](const std::string& path) { gauges.writeVector(0, 800, 500, path); });
}
