// The gauges' markers: a numbered staff per gauge standing out of the sea, in the gauge's colour,
// never the red of the folded crests.
#include <seastate/vis/charts/GaugeCharts.h>
#include <seastate/vis/scene/GaugeMarkers.h>

#include <gtest/gtest.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include <string>

using namespace seastate::vis;

TEST(GaugeMarkers, EachGaugeIsANumberedStaffAboveTheSea) {
    vtkNew<vtkRenderer> renderer;
    GaugeMarkers markers;
    markers.attach(renderer);
    const double half = 2.0;
    markers.setGauges({{10.0, -5.0}, {30.0, 4.0}}, half);
    vtkPolyData* staffs = markers.polyData();
    ASSERT_EQ(staffs->GetNumberOfLines(), 2);
    double bottom[3], top[3];
    staffs->GetPoints()->GetPoint(2, bottom);
    staffs->GetPoints()->GetPoint(3, top);
    EXPECT_DOUBLE_EQ(bottom[0], 30.0);
    EXPECT_DOUBLE_EQ(bottom[1], -half);
    EXPECT_DOUBLE_EQ(top[1], GaugeMarkers::kStaffTop * half); // well above the crests (~Hs / 2)
    ASSERT_EQ(markers.labels().size(), 2U);
    EXPECT_EQ(std::string(markers.labels()[1]->GetInput()), "2");
    EXPECT_DOUBLE_EQ(markers.labels()[1]->GetPosition()[1], GaugeMarkers::kStaffTop * half);
    // Staffs plus their numbers are in the scene; removing the gauges removes the numbers.
    EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 3);
    markers.setGauges({}, half);
    EXPECT_TRUE(markers.labels().empty());
    EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 1);
}

TEST(GaugeMarkers, NoGaugeColourIsTheCrestsRed) {
    for (std::size_t i = 0; i < 8; ++i) {
        const auto c = gaugeColour(i);
        const bool red = c[0] > 150 && c[1] < 100 && c[2] < 100;
        EXPECT_FALSE(red) << "gauge " << i + 1;
    }
}
