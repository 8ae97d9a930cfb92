// A session's timed edits: checked by key path as a scenario's values are, and replayed.
#include <seastate/core/common/Limits.h>
#include <seastate/core/session/Scenario.h>
#include <seastate/core/session/SeaSession.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace seastate::core {
namespace {

std::string keyOfError(const SessionEdits& edits) {
    Scenario scenario;
    scenario.edits = edits;
    try {
        scenario.validate();
    } catch (const ScenarioValueError& error) {
        return error.keyPath();
    }
    return "";
}

TEST(SessionEdits, BadEditsAreNamedByKeyPath) {
    EXPECT_EQ(keyOfError({{{1.0, 9.0, 0.0}}, {{2.0, 5.0, 5.0}}}), "");
    EXPECT_EQ(keyOfError({{{1.0, 9.0, 0.0}, {0.5, 9.0, 0.0}}, {}}), "edits.wind[1].time");
    EXPECT_EQ(keyOfError({{{-1.0, 9.0, 0.0}}, {}}), "edits.wind[0].time");
    EXPECT_EQ(keyOfError({{{1.0, 101.0, 0.0}}, {}}), "edits.wind[0].speed");
    EXPECT_EQ(keyOfError({{{1.0, 9.0, std::nan("")}}, {}}), "edits.wind[0].direction");
    EXPECT_EQ(keyOfError({{}, {{1.0, 2e9, 0.0}}}), "edits.viewpoint[0].x");
    EXPECT_EQ(keyOfError({{}, {{2.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}}), "edits.viewpoint[1].time");
    SessionEdits many;
    many.viewpoint.assign(static_cast<std::size_t>(limits::kMaxSessionEdits) + 1, {});
    EXPECT_EQ(keyOfError(many), "edits");
}

// A viewpoint moved by hand is an edit: a replay stands on the scenario's path before it and
// where the user put it after it, and a second move at the same time replaces the first.
TEST(SessionEdits, ViewpointMovesReplay) {
    Scenario scenario;
    scenario.viewpoint.path = {{10.0, 100.0, 0.0}};
    SeaSession live(scenario);
    live.advanceTo(2.0);
    live.setViewpoint(5.0, 6.0);
    live.setViewpoint(7.0, 8.0);
    ASSERT_EQ(live.viewpointEdits().size(), 1U);
    live.advanceTo(4.0);
    SeaSession replayed = live.replay();
    replayed.advanceTo(1.0);
    EXPECT_FALSE(replayed.viewpointSetByUser());
    EXPECT_EQ(replayed.viewX(), scenario.viewpoint.at(1.0).x);
    replayed.advanceTo(4.0);
    EXPECT_TRUE(replayed.viewpointSetByUser());
    EXPECT_EQ(replayed.viewX(), 7.0);
    EXPECT_EQ(replayed.viewZ(), 8.0);
    EXPECT_EQ(replayed.scenario().edits.viewpoint.size(), 1U);
    // The session's scenario holds its edits: a new session of it is the same session.
    SeaSession again(live.scenario());
    again.advanceTo(4.0);
    EXPECT_EQ(again.viewX(), 7.0);
    EXPECT_THROW(live.setViewpoint(2e9, 0.0), std::invalid_argument);
}

// Holding the viewpoint (an export's fixed grid) is not an edit: the wind edits stay, the held
// position wins over the path and the moves, and a replay holds it too.
TEST(SessionEdits, AHeldViewpointKeepsTheEdits) {
    Scenario scenario;
    scenario.edits.wind = {{1.0, 12.0, 0.0}};
    scenario.edits.viewpoint = {{0.5, 9.0, 9.0}};
    SeaSession session(scenario);
    session.holdViewpoint(-4.0, 2.0);
    EXPECT_EQ(session.edits().size(), 1U);
    EXPECT_EQ(session.viewpointEdits().size(), 1U);
    session.advanceTo(2.0);
    EXPECT_EQ(session.model().windSpeed(), 12.0);
    EXPECT_EQ(session.viewX(), -4.0);
    SeaSession replayed = session.replay();
    EXPECT_EQ(replayed.viewZ(), 2.0);
}

} // namespace
} // namespace seastate::core
