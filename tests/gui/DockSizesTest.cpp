// The rule for how the main window's docks share its space (dockSizes, no display): each share of
// the window rounded and held to its bounds; the shown window's docks are DockLayoutTest's.
#include <seastate/app/gui/docks/DockLayout.h>

#include <gtest/gtest.h>

using namespace seastate;

TEST(DockSizes, theRuleIsAShareWithinBounds) {
    const app::DockSizes small = app::dockSizes(QSize(1024, 700));
    EXPECT_EQ(small.sideWidth, app::kSideMin); // 24 % of 1024 is under the minimum
    EXPECT_EQ(small.bottomHeight, 224);        // 32 % of 700
    EXPECT_EQ(small.controlsHeight, 392);      // 56 % of 700
    EXPECT_EQ(small.controlsHeight + small.infoHeight, 700);
    const app::DockSizes wide = app::dockSizes(QSize(1920, 1080));
    EXPECT_EQ(wide.sideWidth, app::kSideMax);
    EXPECT_EQ(wide.bottomHeight, 346);                          // 345.6
    EXPECT_EQ(app::dockSizes(QSize(1280, 800)).sideWidth, 307); // 307.2
    EXPECT_EQ(app::dockSizes(QSize(1280, 800)).bottomHeight, 256);
    // The bottom docks' bounds: 32 % of 500 is under the minimum, of 1400 over the maximum.
    EXPECT_EQ(app::dockSizes(QSize(1024, 500)).bottomHeight, app::kBottomMin);
    EXPECT_EQ(app::dockSizes(QSize(2560, 1400)).bottomHeight, app::kBottomMax);
}
