// The directional chart (vis::DirectionChart) and the charts' hover hit test (vis/ChartPicking):
// drawn offscreen, where components land, equal axis scales, the table it shows, and the picks.
#include <seastate/core/common/Angles.h>
#include <seastate/vis/charts/ChartOverlays.h>
#include <seastate/vis/charts/ChartPicking.h>
#include <seastate/vis/charts/DirectionChart.h>
#include <seastate/vis/scene/RenderUtils.h>

#include <gtest/gtest.h>
#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

using namespace seastate;

namespace {

using seastate::core::kPi;

// Four components, one in each state, in four directions; amplitudes 0.2 .. 0.8 m.
vis::AmplitudeChartData fourStates(double wind) {
    vis::AmplitudeChartData data;
    const std::array<double, 4> amplitude{0.8, 0.2, 0.6, 0.4};
    const std::array<double, 4> target{0.8, 0.5, 0.3, 0.0}; // steady, growing, approaching, dying
    for (std::size_t c = 0; c < 4; ++c) {
        const double theta = wind + (static_cast<double>(c) - 1.5) * 0.9;
        data.id.push_back(100 + c);
        data.w.push_back(0.6 + 0.25 * static_cast<double>(c));
        data.theta.push_back(theta);
        data.k.push_back(data.w.back() * data.w.back() / 9.81);
        data.relative.push_back(theta - wind);
        data.dw.push_back(0.05);
        data.amplitude.push_back(amplitude[c]);
        data.target.push_back(target[c]);
    }
    return data;
}

// The directional chart in an offscreen context view of its own, as the Directions dock shows it.
class DirectionFixture {
public:
    DirectionFixture(int width, int height) : m_window(vis::makeOffscreenWindow(width, height)) {
        m_view->SetRenderWindow(m_window);
        m_view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
        m_chart.addTo(m_view->GetScene());
        m_chart.layout(width, height);
    }
    vis::DirectionChart& chart() { return m_chart; }
    vtkRenderWindow* window() { return m_window; }

private:
    vtkSmartPointer<vtkRenderWindow> m_window;
    vtkNew<vtkContextView> m_view;
    vis::DirectionChart m_chart;
};

bool nearColour(vtkImageData* image, std::array<double, 2> at,
                const std::array<unsigned char, 3>& colour) {
    int dims[3];
    image->GetDimensions(dims);
    for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
            const int x = static_cast<int>(std::lround(at[0])) + dx;
            const int y = static_cast<int>(std::lround(at[1])) + dy;
            if (x < 0 || y < 0 || x >= dims[0] || y >= dims[1]) {
                continue;
            }
            const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
            if (std::abs(p[0] - colour[0]) < 30 && std::abs(p[1] - colour[1]) < 30 &&
                std::abs(p[2] - colour[2]) < 30) {
                return true;
            }
        }
    }
    return false;
}

} // namespace

TEST(DirectionChart, PutsEachComponentAtItsDirectionInThePlotOfItsState) {
    DirectionFixture fixture(848, 240);
    const vis::AmplitudeChartData data = fourStates(0.3);
    fixture.chart().setData(data, 0.3);
    for (std::size_t c = 0; c < 4; ++c) {
        const auto state = static_cast<vis::ComponentState>(c);
        ASSERT_EQ(vis::componentState(data.amplitude[c], data.target[c]), state);
        const int size = vis::DirectionChart::sizeClass(data.amplitude[c], 0.8);
        vtkTable* table = fixture.chart().statePlot(state, size)->GetInput();
        ASSERT_EQ(table->GetNumberOfRows(), 1) << "component " << c;
        EXPECT_NEAR(table->GetValue(0, 0).ToDouble(), data.w[c] * std::cos(data.theta[c]), 1e-12);
        // +z (south) is down the screen: the chart's y is -z.
        EXPECT_NEAR(table->GetValue(0, 1).ToDouble(), -data.w[c] * std::sin(data.theta[c]), 1e-12);
        for (int other = 0; other < vis::DirectionChart::kSizeClasses; ++other) {
            if (other != size) {
                EXPECT_EQ(fixture.chart().statePlot(state, other)->GetInput()->GetNumberOfRows(),
                          0);
            }
        }
    }
    // A "+" at each of the three components with a non-zero target, none at the dying one.
    vtkIdType targets = 0;
    for (int size = 0; size < vis::DirectionChart::kSizeClasses; ++size) {
        targets += fixture.chart().targetPlot(size)->GetInput()->GetNumberOfRows();
    }
    EXPECT_EQ(targets, 3);
    // Each "+" in the size class of its component's marker.
    EXPECT_EQ(fixture.chart().targetPlot(0)->GetInput()->GetNumberOfRows(), 1); // a = 0.2 m
    // The outer ring is the first round w at or above the largest w (1.35 rad/s).
    EXPECT_GE(fixture.chart().radius(), 1.35);
    EXPECT_LE(fixture.chart().radius(), 2.0);
}

TEST(DirectionChart, SizeClassesAreThirdsOfTheLargest) {
    EXPECT_EQ(vis::DirectionChart::sizeClass(0.1, 0.9), 0);
    EXPECT_EQ(vis::DirectionChart::sizeClass(0.3, 0.9), 0);
    EXPECT_EQ(vis::DirectionChart::sizeClass(0.31, 0.9), 1);
    EXPECT_EQ(vis::DirectionChart::sizeClass(0.6, 0.9), 1);
    EXPECT_EQ(vis::DirectionChart::sizeClass(0.61, 0.9), 2);
    EXPECT_EQ(vis::DirectionChart::sizeClass(0.9, 0.9), 2);
    EXPECT_EQ(vis::DirectionChart::sizeClass(0.0, 0.0), 0);
}

// Equal scales on a square plot that fits the view with its legend, wide or tall.
TEST(DirectionChart, HasEqualScalesOnASquarePlotAtAnySize) {
    for (const auto& [width, height] :
         std::vector<std::pair<int, int>>{{592, 200}, {848, 240}, {1592, 330}, {420, 640}}) {
        SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
        DirectionFixture fixture(width, height);
        fixture.chart().setData(fourStates(1.0), 1.0);
        fixture.window()->Render();
        vtkChartXY* chart = fixture.chart().chart();
        vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
        vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
        const double xSpan = x->GetPoint2()[0] - x->GetPoint1()[0];
        const double ySpan = y->GetPoint2()[1] - y->GetPoint1()[1];
        EXPECT_GT(xSpan, 50.0);
        EXPECT_NEAR(xSpan, ySpan, 1.0); // pixels are whole
        EXPECT_EQ(x->GetMinimum(), -fixture.chart().radius());
        EXPECT_EQ(x->GetMaximum(), fixture.chart().radius());
        EXPECT_EQ(y->GetMinimum(), x->GetMinimum());
        EXPECT_EQ(y->GetMaximum(), x->GetMaximum());
        // Tick labels left and below, the legend right and the title above all have room.
        EXPECT_GE(x->GetPoint1()[0], 45.0F);
        EXPECT_GE(y->GetPoint1()[1], 35.0F);
        EXPECT_LE(x->GetPoint2()[0], static_cast<float>(width) - 110.0F);
        EXPECT_LE(y->GetPoint2()[1], static_cast<float>(height) - 36.0F - 6.0F);
    }
}

// As seen from above (docs/directions.md): theta = 90 deg (+z, south) is drawn below the centre,
// 0 deg to its right, and the tick labels carry the signs of w cos theta and w sin theta.
TEST(DirectionChart, NinetyDegreesPointsDownAndTicksAreSigned) {
    DirectionFixture fixture(848, 240);
    vis::AmplitudeChartData data = fourStates(0.0);
    data.theta = {0.0, kPi / 2.0, kPi, -kPi / 2.0};
    fixture.chart().setData(data, kPi / 2.0);
    fixture.window()->Render();
    vtkChartXY* chart = fixture.chart().chart();
    const std::array<double, 2> centre = vis::chartPixel(chart, 0.0, 0.0);
    const auto pixelOf = [&](std::size_t c) {
        const std::array<double, 2> p = vis::DirectionChart::position(data, c);
        return vis::chartPixel(chart, p[0], p[1]);
    };
    EXPECT_GT(pixelOf(0)[0], centre[0] + 10.0); // 0 deg: right
    EXPECT_NEAR(pixelOf(0)[1], centre[1], 0.5);
    EXPECT_LT(pixelOf(1)[1], centre[1] - 10.0); // 90 deg: down (scene y is up)
    EXPECT_NEAR(pixelOf(1)[0], centre[0], 0.5);
    EXPECT_LT(pixelOf(2)[0], centre[0] - 10.0); // 180 deg: left
    EXPECT_GT(pixelOf(3)[1], centre[1] + 10.0); // -90 deg: up
    // The wind ray (the plot's second row) ends below the centre for a 90 deg wind.
    vtkTable* ray = nullptr;
    for (int p = 0; p < chart->GetNumberOfPlots(); ++p) {
        if (std::string(chart->GetPlot(p)->GetLabel()) == "wind") {
            ray = chart->GetPlot(p)->GetInput();
        }
    }
    ASSERT_NE(ray, nullptr);
    const std::array<double, 2> tip =
        vis::chartPixel(chart, ray->GetValue(1, 0).ToDouble(), ray->GetValue(1, 1).ToDouble());
    EXPECT_LT(tip[1], centre[1] - 10.0);
    // Ticks: the bottom axis reads w cos theta from -r on the left, the left axis w sin theta,
    // positive below the centre; negative values have their minus sign.
    for (const auto& [side, sign] : {std::pair{vtkAxis::BOTTOM, 1.0}, {vtkAxis::LEFT, -1.0}}) {
        vtkAxis* axis = chart->GetAxis(side);
        vtkDoubleArray* positions = axis->GetTickPositions();
        vtkStringArray* labels = axis->GetTickLabels();
        ASSERT_GE(positions->GetNumberOfTuples(), 3);
        ASSERT_EQ(labels->GetNumberOfValues(), positions->GetNumberOfTuples());
        for (vtkIdType i = 0; i < positions->GetNumberOfTuples(); ++i) {
            const double shown = sign * positions->GetValue(i);
            EXPECT_NEAR(std::stod(labels->GetValue(i)), shown, 1e-9) << labels->GetValue(i);
            EXPECT_EQ(labels->GetValue(i).find('-') == 0, shown < 0.0) << labels->GetValue(i);
        }
    }
}

TEST(DirectionChart, ShownTableHasARowPerComponent) {
    DirectionFixture fixture(848, 240);
    const vis::AmplitudeChartData data = fourStates(-2.0);
    fixture.chart().setData(data, -2.0);
    const vis::ChartTable table = fixture.chart().shownTable();
    EXPECT_EQ(table.title, "Directions");
    ASSERT_EQ(table.columns.size(), 8U);
    EXPECT_EQ(table.columns[1], "w (rad/s)");
    EXPECT_EQ(table.columns[2], "theta (deg)");
    EXPECT_EQ(table.columns[7], "state");
    bool statesNamed = false;
    for (const std::string& note : table.notes) {
        statesNamed = statesNamed || note.find("3 dying") != std::string::npos;
    }
    EXPECT_TRUE(statesNamed);
    ASSERT_EQ(table.rows.size(), 4U);
    for (std::size_t c = 0; c < 4; ++c) {
        const std::vector<double>& row = table.rows[c];
        ASSERT_EQ(row.size(), 8U);
        EXPECT_EQ(row[0], static_cast<double>(data.id[c]));
        EXPECT_EQ(row[1], data.w[c]);
        // theta in [0, 360): the same direction as data.theta.
        EXPECT_GE(row[2], 0.0);
        EXPECT_LT(row[2], 360.0);
        EXPECT_NEAR(std::remainder(row[2] - data.theta[c] * 180.0 / kPi, 360.0), 0.0, 1e-9);
        EXPECT_NEAR(row[3], data.k[c] * std::cos(data.theta[c]), 1e-12);
        EXPECT_NEAR(row[4], data.k[c] * std::sin(data.theta[c]), 1e-12);
        EXPECT_EQ(row[5], data.amplitude[c]);
        EXPECT_EQ(row[6], data.target[c]);
        EXPECT_EQ(row[7], static_cast<double>(c));
    }
}

TEST(DirectionChart, SameDataIsNotAChange) {
    DirectionFixture fixture(848, 240);
    fixture.chart().setData(fourStates(0.0), 0.0);
    const unsigned long long generation = fixture.chart().generation();
    fixture.chart().setData(fourStates(0.0), 0.0);
    EXPECT_EQ(fixture.chart().generation(), generation);
    fixture.chart().setData(fourStates(0.0), 0.1); // the wind turned
    EXPECT_GT(fixture.chart().generation(), generation);
}

// The pick finds a component at the pixel where it is drawn (its state's colour is there in the
// image) and nothing far from every marker.
TEST(ChartPicking, FindsTheComponentAtItsPixelInTheDirectionChart) {
    DirectionFixture fixture(848, 240);
    const vis::AmplitudeChartData data = fourStates(0.5);
    fixture.chart().setData(data, 0.5);
    const vtkSmartPointer<vtkImageData> image = vis::captureImage(fixture.window());
    vtkChartXY* chart = fixture.chart().chart();
    for (std::size_t c = 0; c < 4; ++c) {
        const std::array<double, 2> p = vis::DirectionChart::position(data, c);
        const std::array<double, 2> pixel = vis::chartPixel(chart, p[0], p[1]);
        EXPECT_TRUE(nearColour(image, pixel, vis::kStateColours[c])) << "component " << c;
        EXPECT_EQ(vis::pickDirectionComponent(fixture.chart(), pixel[0], pixel[1]),
                  static_cast<int>(c));
        EXPECT_EQ(vis::pickDirectionComponent(fixture.chart(), pixel[0] + 3.0, pixel[1] - 2.0),
                  static_cast<int>(c));
    }
    EXPECT_EQ(vis::pickDirectionComponent(fixture.chart(), 2.0, 2.0), -1);
    const std::array<double, 2> centre = vis::chartPixel(chart, 0.0, 0.0);
    EXPECT_EQ(vis::pickDirectionComponent(fixture.chart(), centre[0], centre[1]), -1);
    const std::string text = vis::describeComponent(data, 3);
    EXPECT_NE(text.find("id 103"), std::string::npos) << text;
    EXPECT_NE(text.find("dying"), std::string::npos) << text;
    EXPECT_NE(text.find("rad/s"), std::string::npos) << text;
}

TEST(ChartPicking, FindsTheComponentAtItsPixelInTheAmplitudeChart) {
    const auto window = vis::makeOffscreenWindow(848, 240);
    vis::ChartOverlays charts;
    charts.attach(window);
    charts.layout(848, 240);
    const vis::AmplitudeChartData data = fourStates(0.0);
    charts.setAmplitudes(data);
    const vtkSmartPointer<vtkImageData> image = vis::captureImage(window);
    vtkChartXY* chart = charts.amplitudeChart();
    for (std::size_t c = 0; c < 4; ++c) {
        const double x = vis::amplitudeChartX(data.w[c], data.dw[c], data.relative[c]);
        const std::array<double, 2> pixel = vis::chartPixel(chart, x, data.amplitude[c]);
        EXPECT_TRUE(nearColour(image, pixel, vis::kStateColours[c])) << "component " << c;
        EXPECT_EQ(vis::pickAmplitudeComponent(charts, pixel[0], pixel[1]), static_cast<int>(c));
    }
    const std::array<double, 2> empty = vis::chartPixel(chart, data.w[0], 0.0);
    EXPECT_EQ(vis::pickAmplitudeComponent(charts, empty[0], empty[1] + 1.0), -1);
    charts.setAmplitudesVisible(false); // a hidden chart shows nothing to pick
    const double x = vis::amplitudeChartX(data.w[0], data.dw[0], data.relative[0]);
    const std::array<double, 2> pixel = vis::chartPixel(chart, x, data.amplitude[0]);
    EXPECT_EQ(vis::pickAmplitudeComponent(charts, pixel[0], pixel[1]), -1);
}
