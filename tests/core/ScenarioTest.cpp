// Scenario values: defaults are valid, each bad value is named by its key path; the viewpoint path.
#include <seastate/core/session/Scenario.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace seastate::core;

TEST(Scenario, DefaultsAreValid) {
    EXPECT_NO_THROW(Scenario().validate());
}

TEST(Scenario, BadValuesNameTheirKeyPath) {
    const std::vector<std::pair<std::string, std::function<void(Scenario&)>>> cases{
        {"gravity", [](Scenario& s) { s.sea.gravity = -1.0; }},
        {"wind", [](Scenario& s) { s.wind.clear(); }},
        {"wind[1].speed",
         [](Scenario& s) {
             s.wind.push_back({5.0, -3.0, 0.0, WindChange::Step});
         }},
        {"wind[1].time",
         [](Scenario& s) {
             s.wind.push_back({0.0, 3.0, 0.0, WindChange::Step});
         }},
        {"wind[0].time", [](Scenario& s) { s.wind[0].time = std::nan(""); }},
        {"wind[0].direction", [](Scenario& s) { s.wind[0].directionDeg = INFINITY; }},
        {"wind[0].change", [](Scenario& s) { s.wind[0].change = WindChange::Ramp; }},
        {"transition.rate", [](Scenario& s) { s.transition.rate = 0.0; }},
        {"spreading.directions", [](Scenario& s) { s.sea.directions = 0; }},
        {"depth", [](Scenario& s) { s.sea.depth = -5.0; }},
        {"grid.cells", [](Scenario& s) { s.grid.cells = 127; }},
        {"grid.levels", [](Scenario& s) { s.grid.levels = 0; }},
        {"grid.spacing", [](Scenario& s) { s.grid.spacing = -1.0; }},
        {"viewpoint.path[1].time",
         [](Scenario& s) {
             s.viewpoint.path = {{5.0, 1.0, 1.0}, {5.0, 2.0, 2.0}};
         }},
        {"output.arrays[1]",
         [](Scenario& s) {
             s.output.arrays = {"Height", "Heigth"};
         }},
        {"output.arrays[2]",
         [](Scenario& s) {
             s.output.arrays = {"Height", "Normals", "Height"};
         }},
        {"wind",
         [](Scenario& s) {
             s.wind.clear();
             for (std::size_t i = 0; i <= kMaxWindPoints; ++i) {
                 s.wind.push_back({static_cast<double>(i), 8.0, 0.0, WindChange::Step});
             }
         }},
        {"viewpoint.path",
         [](Scenario& s) {
             for (std::size_t i = 1; i <= kMaxViewpointKeys + 1; ++i) {
                 s.viewpoint.path.push_back({static_cast<double>(i), 0.0, 0.0});
             }
         }},
        {"output.fps", [](Scenario& s) { s.output.fps = 0.0; }},
        {"output.duration", [](Scenario& s) { s.output.duration = -1.0; }},
    };
    for (const auto& [key, spoil] : cases) {
        Scenario s;
        spoil(s);
        try {
            s.validate();
            ADD_FAILURE() << key << " was accepted";
        } catch (const ScenarioValueError& error) {
            EXPECT_EQ(error.keyPath(), key);
            EXPECT_NE(std::string(error.what()).find("expected"), std::string::npos);
        }
    }
}

TEST(Scenario, ViewpointMovesLinearlyAndStopsAtTheLastKey) {
    ViewpointSettings v;
    v.startX = 0.0;
    v.startZ = 10.0;
    v.path = {{10.0, 100.0, 10.0}, {20.0, 100.0, 60.0}};
    EXPECT_DOUBLE_EQ(v.at(0.0).x, 0.0);
    EXPECT_DOUBLE_EQ(v.at(5.0).x, 50.0);
    EXPECT_DOUBLE_EQ(v.at(15.0).z, 35.0);
    EXPECT_DOUBLE_EQ(v.at(99.0).z, 60.0);
    EXPECT_DOUBLE_EQ(ViewpointSettings{}.at(7.0).x, 0.0);
}

TEST(Scenario, TheLongestSchedulesAreAcceptedAndTheirViewpointFoundByBisection) {
    Scenario s;
    s.wind.clear();
    for (std::size_t i = 0; i < kMaxWindPoints; ++i) {
        s.wind.push_back({static_cast<double>(i), 8.0, 0.0, WindChange::Step});
    }
    for (std::size_t i = 1; i <= kMaxViewpointKeys; ++i) {
        s.viewpoint.path.push_back({static_cast<double>(i), 2.0 * static_cast<double>(i), 0.0});
    }
    EXPECT_NO_THROW(s.validate());
    // Between keys i and i + 1 (times i, i + 1 s) x moves from 2i to 2i + 2 m.
    for (const double t : {0.25, 1.0, 7.5, 49999.5}) {
        EXPECT_DOUBLE_EQ(s.viewpoint.at(t).x, 2.0 * t) << "t = " << t;
    }
    EXPECT_DOUBLE_EQ(s.viewpoint.at(1e9).x, 2.0 * static_cast<double>(kMaxViewpointKeys));
    EXPECT_DOUBLE_EQ(s.viewpoint.at(std::nan("")).x, 2.0 * static_cast<double>(kMaxViewpointKeys));
}
