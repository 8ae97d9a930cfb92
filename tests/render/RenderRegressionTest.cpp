// Render regression: a fixed sea at a fixed time drawn at 640x400 without multisampling, for every
// field/colormap pair, compared with data/baselines/; the charts in their own window at the sizes
// the Charts dock has in 1024x700, 1280x800 and 1920x1080 windows, compared with baselines and
// probed for titles, legends and ticks that stay in place.
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/EffectiveSpectrum.h>
#include <seastate/core/spectra/SeaParams.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/vis/charts/ChartMath.h>
#include <seastate/vis/charts/ChartOverlays.h>
#include <seastate/vis/datasets/SurfacePolyData.h>
#include <seastate/vis/scene/RenderUtils.h>
#include <seastate/vis/scene/SeaScene.h>

#include <gtest/gtest.h>
#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkScalarBarActor.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace {

using namespace seastate;

constexpr int kWidth = 640;
constexpr int kHeight = 400;
// A pixel differs when a channel is off by more than 24 of 255: far above the rounding of one
// rasteriser run to the next (0 here), below any change of colour a reader would notice.
constexpr int kChannelThreshold = 24;
// At most 0.5 % of the pixels may differ (about 1300 of 256000): room for a different Mesa
// moving a few silhouette and text-edge pixels, not for a changed surface or colormap.
constexpr double kMaxDifferentFraction = 0.005;

// The fixed scene: a steady 10 m/s sea, 16 directions, seed 7, default grid at the origin, t = 20
// s.
class RenderFixture {
public:
    /// choppiness: lambda of the evaluator (6 makes many crests fold at this wind: J min is about 1
    /// - 0.34 lambda).
    explicit RenderFixture(double choppiness = 1.0)
        : m_window(vis::makeOffscreenWindow(kWidth, kHeight)) {
        core::SeaParams params;
        params.windSpeed = 10.0;
        params.seed = 7;
        m_set = core::buildComponents(params);
        core::ViewGridParams gridParams;
        m_grid = std::make_unique<core::ViewGrid>(gridParams, m_set.band.wMax, params.gravity);
        m_surface.setGrid(*m_grid);
        core::EvaluatorParams evaluatorParams;
        evaluatorParams.threads = 1;
        evaluatorParams.choppiness = choppiness;
        core::SurfaceEvaluator evaluator(evaluatorParams);
        evaluator.evaluateGrid(m_set.components, *m_grid, 20.0, m_surface.evaluatorFields(),
                               m_surface.output());
        m_surface.update(vis::FrameInfo{});
        m_scene.attach(m_window);
        m_scene.setSurface(m_surface.polyData());
        const double finestWidth = (m_grid->maxX() - m_grid->minX()) / 4.0;
        m_scene.resetCamera(0.0, 0.0, 0.5 * finestWidth, 0.0);
    }

    /// Shows the fixed sea's charts in `charts`.
    void showCharts(vis::ChartOverlays& charts) const {
        const auto spectrum = core::makeSpectrum(m_set.params.spectrumParams());
        vis::SpectrumChartData s;
        for (int i = 1; i <= 200; ++i) {
            s.w.push_back(i * 0.015);
            s.target.push_back(spectrum->density(s.w.back()));
        }
        for (const auto& c : m_set.components) {
            const double w = core::binFrequency(c);
            s.cells.push_back(
                {w - 0.5 * c.dw, w + 0.5 * c.dw, c.amplitude * c.amplitude / (2.0 * c.dw)});
        }
        s.bandMin = m_set.band.wMin;
        s.bandMax = m_set.band.wMax;
        s.peak = spectrum->peakFrequency();
        s.hs = s.hsTarget = 4.0 * std::sqrt(spectrum->bandVariance(s.bandMin, s.bandMax));
        s.tp = 2.0 * 3.14159265358979323846 / s.peak;
        vis::AmplitudeChartData a;
        for (const auto& c : m_set.components) {
            a.w.push_back(c.w);
            a.relative.push_back(c.theta - m_set.params.direction);
            a.dw.push_back(c.dw);
            a.amplitude.push_back(c.amplitude);
            a.target.push_back(c.amplitude);
        }
        vis::HsHistoryData h{{0.0, 10.0, 20.0}, {s.hs, s.hs, s.hs}, {s.hs, s.hs, s.hs}};
        charts.setSpectrum(s);
        charts.setAmplitudes(a);
        charts.setHistory(h);
    }

    vis::SeaScene& scene() { return m_scene; }
    vtkRenderWindow* window() { return m_window; }
    const core::ViewGrid& grid() const { return *m_grid; }

private:
    vtkSmartPointer<vtkRenderWindow> m_window;
    core::ComponentSet m_set;
    std::unique_ptr<core::ViewGrid> m_grid;
    vis::SurfacePolyData m_surface;
    vis::SeaScene m_scene;
};

void compareWithBaseline(vtkRenderWindow* window, const std::string& name) {
    const vtkSmartPointer<vtkImageData> image = vis::captureImage(window);
    const std::filesystem::path output =
        std::filesystem::path(SEASTATE_RENDER_OUTPUT) / (name + ".png");
    std::filesystem::create_directories(output.parent_path());
    const std::filesystem::path baseline =
        std::filesystem::path(SEASTATE_BASELINES) / (name + ".png");
    const vtkSmartPointer<vtkImageData> expected = vis::readPng(baseline.string());
    if (expected == nullptr) {
        vis::writePng(image, output.string());
        FAIL() << "no baseline " << baseline << "; wrote " << output
               << " for review (copy it there once it looks right)";
    }
    const vis::ImageComparison result = vis::compareImages(image, expected, kChannelThreshold);
    if (!result.sameSize || result.fractionDifferent > kMaxDifferentFraction) {
        vis::writePng(image, output.string());
    }
    EXPECT_TRUE(result.sameSize) << name;
    EXPECT_LE(result.fractionDifferent, kMaxDifferentFraction)
        << name << ": max channel difference " << result.maxDifference << "; wrote " << output;
}

class FieldColormap : public ::testing::TestWithParam<std::tuple<vis::ColorField, vis::Colormap>> {
};

TEST_P(FieldColormap, MatchesBaseline) {
    const auto [field, colormap] = GetParam();
    RenderFixture fixture;
    vis::ColoringOptions options;
    options.field = field;
    options.colormap = colormap;
    fixture.scene().setColoring(options);
    compareWithBaseline(fixture.window(), vis::toString(field) + "-" + vis::toString(colormap));
}

INSTANTIATE_TEST_SUITE_P(AllPairs, FieldColormap,
                         ::testing::Combine(::testing::ValuesIn(vis::allColorFields()),
                                            ::testing::ValuesIn(vis::allColormaps())),
                         [](const ::testing::TestParamInfo<FieldColormap::ParamType>& param) {
                             std::string name = vis::toString(std::get<0>(param.param)) + "_" +
                                                vis::toString(std::get<1>(param.param));
                             for (char& c : name) {
                                 c = c == '-' ? '_' : c;
                             }
                             return name;
                         });

// The charts in a window of their own, as the Charts dock shows them.
class ChartsFixture {
public:
    ChartsFixture(int width, int height) : m_window(vis::makeOffscreenWindow(width, height)) {
        m_charts.attach(m_window);
        m_charts.layout(width, height);
        RenderFixture sea;
        sea.showCharts(m_charts);
    }
    vis::ChartOverlays& charts() { return m_charts; }
    vtkRenderWindow* window() { return m_window; }

private:
    vtkSmartPointer<vtkRenderWindow> m_window;
    vis::ChartOverlays m_charts;
};

// The Charts dock's view in a 1024x700, 1280x800 and 1920x1080 window (the dock a third of the
// window high under the 3D view).
const std::vector<std::pair<int, int>> kDockSizes{{592, 200}, {848, 240}, {1592, 330}};

std::string chartsName(int width, int height) {
    return "charts-" + std::to_string(width) + "x" + std::to_string(height);
}

TEST(Charts, MatchBaselinesAtTheThreeSizes) {
    for (const auto& [width, height] : kDockSizes) {
        ChartsFixture fixture(width, height);
        compareWithBaseline(fixture.window(), chartsName(width, height));
    }
}

bool dark(vtkImageData* image, int x, int y) {
    const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
    return p[0] < 110 && p[1] < 110 && p[2] < 110;
}

// Titles have room and stay inside their panels, legends lie right of the data, the top tick's
// label is below the title, ticks are round: at every size.
TEST(Charts, TextStaysInItsPlaceAtTheThreeSizes) {
    for (const auto& [width, height] : kDockSizes) {
        SCOPED_TRACE(chartsName(width, height));
        ChartsFixture fixture(width, height);
        const vtkSmartPointer<vtkImageData> image = vis::captureImage(fixture.window());
        vis::ChartOverlays& charts = fixture.charts();
        const std::array<vtkChartXY*, 3> xy{charts.spectrumChart(), charts.amplitudeChart(),
                                            charts.historyChart()};
        for (int c = 0; c < 3; ++c) {
            const vtkRectf panel = charts.panel(c);
            const int x0 = static_cast<int>(panel.GetX());
            const int x1 = static_cast<int>(panel.GetX() + panel.GetWidth()) - 1;
            const int top = static_cast<int>(panel.GetY() + panel.GetHeight()) - 1;
            const int titleBottom = top - 36;
            int titlePixels = 0;
            for (int y = titleBottom; y < top; ++y) {
                // Text running through the panel's sides would be clipped there.
                EXPECT_FALSE(dark(image, x0 + 2, y)) << "chart " << c << " title at its left edge";
                EXPECT_FALSE(dark(image, x1 - 2, y)) << "chart " << c << " title at its right edge";
                for (int x = x0 + 3; x < x1 - 3; ++x) {
                    titlePixels += dark(image, x, y) ? 1 : 0;
                }
            }
            EXPECT_GT(titlePixels, 50) << "chart " << c << " has no title";
            // The plot's top (where the top tick's label is centred) lies a label's half height
            // below the title band.
            const int plotTop = xy[static_cast<std::size_t>(c)]->GetPoint2()[1];
            EXPECT_LE(plotTop + 7, titleBottom) << "chart " << c;
            EXPECT_GE(static_cast<float>(xy[static_cast<std::size_t>(c)]->GetPoint1()[0]),
                      panel.GetX());
            // Round ticks on the value axis.
            vtkDoubleArray* ticks =
                xy[static_cast<std::size_t>(c)]->GetAxis(vtkAxis::LEFT)->GetTickPositions();
            ASSERT_GE(ticks->GetNumberOfTuples(), 2);
            const double step = ticks->GetValue(1) - ticks->GetValue(0);
            EXPECT_NEAR(step, vis::niceStep(step, 1), 1e-12 * step) << "chart " << c;
        }
        // Legends outside the data: the plots end well left of their panels' right sides.
        for (int c = 0; c < 2; ++c) {
            const vtkRectf panel = charts.panel(c);
            EXPECT_LE(static_cast<float>(xy[static_cast<std::size_t>(c)]->GetPoint2()[0]),
                      panel.GetX() + panel.GetWidth() - 60.0F)
                << "chart " << c << " leaves no room for its legend";
        }
    }
}

// The charts are drawn into their layers' textures only when they change; renderings between
// composite those textures and look the same.
TEST(Charts, AreDrawnOnlyWhenTheyChange) {
    ChartsFixture fixture(848, 240);
    vis::ChartOverlays& charts = fixture.charts();
    const auto first = vis::captureImage(fixture.window());
    const int drawn = charts.chartRenders();
    const unsigned long long generation = charts.generation();
    EXPECT_GE(drawn, 1);
    for (int frame = 0; frame < 3; ++frame) {
        fixture.window()->Render();
    }
    const auto cached = vis::captureImage(fixture.window());
    EXPECT_EQ(charts.chartRenders(), drawn) << "unchanged charts were drawn again";
    EXPECT_EQ(vis::compareImages(first, cached, 0).fractionDifferent, 0.0);
    RenderFixture sea;
    sea.showCharts(charts); // the same data again
    EXPECT_EQ(charts.generation(), generation) << "the same data counts as a change";
    fixture.window()->Render();
    EXPECT_EQ(charts.chartRenders(), drawn) << "charts given the same data were drawn again";
    charts.setHistory(vis::HsHistoryData{{0.0, 30.0}, {1.0, 2.0}, {2.0, 2.0}});
    EXPECT_GT(charts.generation(), generation);
    fixture.window()->Render();
    EXPECT_EQ(charts.chartRenders(), drawn + 1) << "only the Hs strip's layer must be drawn again";
    const auto changed = vis::captureImage(fixture.window());
    EXPECT_GT(vis::compareImages(first, changed, kChannelThreshold).fractionDifferent, 0.0);
}

// The log spectrum axis spans decades down from the top and draws zeros at its bottom.
TEST(Charts, LogSpectrumAxisHandlesZeros) {
    ChartsFixture fixture(848, 240);
    vis::ChartOverlays& charts = fixture.charts();
    charts.setSpectrumLogScale(true);
    fixture.window()->Render();
    vtkAxis* axis = charts.spectrumChart()->GetAxis(vtkAxis::LEFT);
    EXPECT_TRUE(axis->GetLogScaleActive());
    vtkDoubleArray* ticks = axis->GetTickPositions();
    ASSERT_GE(ticks->GetNumberOfTuples(), 2);
    EXPECT_EQ(charts.spectrumChart()->GetPlot(0)->GetInput()->GetNumberOfRows() > 0, true);
    vtkTable* steps = charts.spectrumChart()->GetPlot(0)->GetInput();
    for (vtkIdType r = 0; r < steps->GetNumberOfRows(); ++r) {
        EXPECT_GT(steps->GetValue(r, 1).ToDouble(), 0.0) << "a zero on a log axis";
        EXPECT_GT(steps->GetValue(r, 2).ToDouble(), 0.0) << "a zero on a log axis";
    }
    const auto logImage = vis::captureImage(fixture.window());
    charts.setSpectrumLogScale(false);
    fixture.window()->Render();
    EXPECT_FALSE(axis->GetLogScaleActive());
    EXPECT_GT(vis::compareImages(logImage, vis::captureImage(fixture.window()), kChannelThreshold)
                  .fractionDifferent,
              0.0);
}

// The scalar bar is labelled with round values and 0 where the range spans it.
TEST(ScalarBar, HasRoundLabelsWithZero) {
    RenderFixture fixture;
    fixture.window()->Render();
    double lo = 0.0;
    double hi = 0.0;
    fixture.scene().currentRange(lo, hi);
    ASSERT_LT(lo, 0.0);
    ASSERT_GT(hi, 0.0);
    vtkScalarBarActor* bar = fixture.scene().scalarBarActor();
    EXPECT_TRUE(bar->GetUseCustomLabels());
    EXPECT_TRUE(bar->GetDrawBackground());
    vtkDoubleArray* labels = bar->GetCustomLabels();
    ASSERT_GE(labels->GetNumberOfTuples(), 3);
    bool zero = false;
    const double step = labels->GetValue(1) - labels->GetValue(0);
    EXPECT_NEAR(step, vis::niceStep(step, 1), 1e-12 * step);
    for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i) {
        zero = zero || labels->GetValue(i) == 0.0;
        EXPECT_GE(labels->GetValue(i), lo);
        EXPECT_LE(labels->GetValue(i), hi);
    }
    EXPECT_TRUE(zero);
}

// A fixed colour range stays as set whatever the surface does.
TEST(ScalarBar, FixedRangeStaysFixed) {
    RenderFixture fixture;
    vis::ColoringOptions options;
    options.automaticRange = false;
    options.rangeMin = -0.25;
    options.rangeMax = 0.75;
    fixture.scene().setColoring(options);
    fixture.scene().updateColoring();
    double lo = 0.0;
    double hi = 0.0;
    fixture.scene().currentRange(lo, hi);
    EXPECT_EQ(lo, -0.25);
    EXPECT_EQ(hi, 0.75);
    options.automaticRange = true;
    fixture.scene().setColoring(options);
    fixture.scene().currentRange(lo, hi);
    EXPECT_NE(hi, 0.75) << "the automatic range follows the surface";
}

// Folding crests (J <= 0) in the foam colour.
TEST(Folding, MatchesBaseline) {
    RenderFixture fixture(6.0);
    vis::ColoringOptions options;
    options.field = vis::ColorField::Jacobian;
    options.colormap = vis::Colormap::Folding;
    fixture.scene().setColoring(options);
    double lo = 0.0;
    double hi = 0.0;
    fixture.scene().currentRange(lo, hi);
    EXPECT_LT(lo, 0.0) << "the scene must fold for this test to show anything";
    compareWithBaseline(fixture.window(), "jacobian-folding-choppy");
}

// The pinholes in rows [y0, y1) (0 = bottom row): pixels whose brightest channel is less than
// half the mean brightest channel of their 8 neighbours. A back face drawn where the front face
// should be is lit by the ambient term alone, 0.15 / (0.15 + 0.75 n.l + ...) of its neighbours'
// light: below a third of it wherever the surface is lit. Shading and colour change far less from
// one pixel to the next, even across a crest's silhouette against the trough behind it.
int pinholes(vtkImageData* image, int y0, int y1) {
    int dims[3];
    image->GetDimensions(dims);
    const int components = image->GetNumberOfScalarComponents();
    const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
    const auto bright = [&](int x, int y) {
        const unsigned char* p = pixels + (static_cast<long>(y) * dims[0] + x) * components;
        return static_cast<int>(std::max({p[0], p[1], p[2]}));
    };
    int count = 0;
    for (int y = std::max(y0, 1); y < std::min(y1, dims[1] - 1); ++y) {
        for (int x = 1; x < dims[0] - 1; ++x) {
            int around = 0;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    around += dx == 0 && dy == 0 ? 0 : bright(x + dx, y + dy);
                }
            }
            count += 2 * 8 * bright(x, y) < around ? 1 : 0;
        }
    }
    return count;
}

// The far field of a fixed sea has no pinholes (see pinholes()): every field's default colormap,
// from the old default camera (14 degrees, 80 m) and from a low and an oblique view over the whole
// grid, at 1280 x 800; rows above the bottom quarter (the scale bar's text).
TEST(FarField, HasNoPinholes) {
    RenderFixture fixture;
    // The window's size: pinholes are a few per frame at 1280 x 800, and sub-pixel at 640 x 400.
    constexpr int kFarWidth = 1280;
    constexpr int kFarHeight = 800;
    fixture.window()->SetSize(kFarWidth, kFarHeight);
    const double outer = fixture.grid().maxX() - fixture.grid().minX();
    struct View {
        double elevationDeg;
        double distance;
    };
    const View views[] = {{14.0, outer / 8.0}, {12.0, 0.6 * outer}, {30.0, 0.6 * outer}};
    for (const vis::ColorField field : vis::allColorFields()) {
        vis::ColoringOptions options;
        options.field = field;
        options.colormap = vis::defaultColormap(field);
        options.showScalarBar = false;
        fixture.scene().setColoring(options);
        for (const View& view : views) {
            const double e = view.elevationDeg * 3.14159265358979323846 / 180.0;
            const double position[3] = {-view.distance * std::cos(e), view.distance * std::sin(e),
                                        0.0};
            const double focal[3] = {0.0, 0.0, 0.0};
            const double up[3] = {0.0, 1.0, 0.0};
            fixture.scene().setCamera(position, focal, up, 0.0, 0.0, 40.0);
            const auto image = vis::captureImage(fixture.window());
            const int dark = pinholes(image, kFarHeight / 4, kFarHeight);
            if (dark > 0) {
                const std::filesystem::path output =
                    std::filesystem::path(SEASTATE_RENDER_OUTPUT) /
                    ("far-field-" + vis::toString(field) + "-" +
                     std::to_string(static_cast<int>(view.elevationDeg)) + ".png");
                std::filesystem::create_directories(output.parent_path());
                vis::writePng(image, output.string());
            }
            EXPECT_EQ(dark, 0) << vis::toString(field) << " at " << view.elevationDeg << " deg";
        }
    }
}

// A changed colormap must fail the comparison: the threshold is not so loose that anything passes.
TEST(Comparison, DetectsAChangedColormap) {
    RenderFixture fixture;
    vis::ColoringOptions options;
    options.colormap = vis::Colormap::Balance;
    fixture.scene().setColoring(options);
    const auto balance = vis::captureImage(fixture.window());
    options.colormap = vis::Colormap::Viridis;
    fixture.scene().setColoring(options);
    const auto viridis = vis::captureImage(fixture.window());
    const auto result = vis::compareImages(balance, viridis, kChannelThreshold);
    EXPECT_GT(result.fractionDifferent, 10 * kMaxDifferentFraction);
    EXPECT_EQ(vis::compareImages(balance, balance, 0).fractionDifferent, 0.0);
}

} // namespace
