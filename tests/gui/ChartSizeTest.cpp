// The size typed in the save-chart dialog (parseChartSize, no display): pixels "WxH" or a scale
// of the chart on screen "2x", each side in [kChartPageMin, kChartPageMax] = [16, 8192].
#include <seastate/app/gui/files/ChartSaving.h>

#include <gtest/gtest.h>

using namespace seastate;

TEST(ChartSize, sizesAreTypedAsPixelsOrAsAScale) {
    EXPECT_EQ(app::parseChartSize("1200x800", QSize()), QSize(1200, 800));
    EXPECT_EQ(app::parseChartSize(" 640 X 480 ", QSize()), QSize(640, 480));
    EXPECT_EQ(app::parseChartSize("2x", QSize(300, 200)), QSize(600, 400));
    EXPECT_EQ(app::parseChartSize("x1.5", QSize(300, 200)), QSize(450, 300));
    EXPECT_FALSE(app::parseChartSize("2x", QSize()).isValid()); // no chart on screen to scale
    EXPECT_FALSE(app::parseChartSize("0.1x", QSize(300, 200)).isValid());
    EXPECT_FALSE(app::parseChartSize("9000x100", QSize()).isValid());
    EXPECT_FALSE(app::parseChartSize("10x800", QSize()).isValid());
    EXPECT_FALSE(app::parseChartSize("big", QSize()).isValid());
    EXPECT_FALSE(app::parseChartSize("1200x800x3", QSize()).isValid());
}

TEST(ChartSize, theBoundsAreInclusive) {
    EXPECT_EQ(app::parseChartSize("16x8192", QSize()), QSize(16, 8192));
    EXPECT_FALSE(app::parseChartSize("15x100", QSize()).isValid());
    EXPECT_FALSE(app::parseChartSize("100x8193", QSize()).isValid());
    // Scales from 0.25 to 16, the scaled size held to the same bounds.
    EXPECT_EQ(app::parseChartSize("0.25x", QSize(300, 200)), QSize(75, 50));
    EXPECT_EQ(app::parseChartSize("16x", QSize(300, 200)), QSize(4800, 3200));
    EXPECT_FALSE(app::parseChartSize("17x", QSize(300, 200)).isValid());
    EXPECT_FALSE(app::parseChartSize("0.25x", QSize(60, 200)).isValid()); // 15 px wide
}
