// The GUI's logic that needs no display (seastate_gui_logic): the keyboard table's commands and
// the gauges' records (sample times, caps, the window of kept samples).
#include "GaugeRecords.h"
#include "KeyTable.h"

#include <Qt>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace seastate;

TEST(KeyTable, viewpointKeysMoveAndWindKeysChangeTheWind) {
    for (const int key : {Qt::Key_W, Qt::Key_Up}) {
        ASSERT_TRUE(app::keyCommand(key));
        EXPECT_EQ(app::keyCommand(key)->forward, 1.0);
        EXPECT_TRUE(app::keyCommand(key)->movesViewpoint());
    }
    EXPECT_EQ(app::keyCommand(Qt::Key_S)->forward, -1.0);
    EXPECT_EQ(app::keyCommand(Qt::Key_Left)->right, -1.0);
    EXPECT_EQ(app::keyCommand(Qt::Key_D)->right, 1.0);
    for (const int key : {Qt::Key_Plus, Qt::Key_Equal}) {
        EXPECT_EQ(app::keyCommand(key)->windSpeedStep, 1.0);
        EXPECT_FALSE(app::keyCommand(key)->movesViewpoint());
    }
    EXPECT_EQ(app::keyCommand(Qt::Key_Minus)->windSpeedStep, -1.0);
    EXPECT_EQ(app::keyCommand(Qt::Key_BracketLeft)->windTurnDeg, -15.0);
    EXPECT_EQ(app::keyCommand(Qt::Key_BracketRight)->windTurnDeg, 15.0);
    // Keys of shared actions (Space, R, F, 1 to 4) and others are not in this table.
    for (const int key : {Qt::Key_Space, Qt::Key_R, Qt::Key_F, Qt::Key_1, Qt::Key_Q}) {
        EXPECT_FALSE(app::keyCommand(key)) << key;
    }
}

TEST(GaugeRecords, sampleTimesAreOnTheGridAndATimeOnItKeepsItsSample) {
    EXPECT_EQ(app::GaugeRecords::firstSampleAt(0.0), 0);
    EXPECT_EQ(app::GaugeRecords::firstSampleAt(0.05), 1);
    EXPECT_EQ(app::GaugeRecords::firstSampleAt(1.5), 15);
    // 0.1 + 0.2 is a hair above 0.3: still sample 3.
    EXPECT_EQ(app::GaugeRecords::firstSampleAt(0.1 + 0.2), 3);
    EXPECT_EQ(app::GaugeRecords::firstSampleAt(0.31), 4);
    EXPECT_DOUBLE_EQ(app::GaugeRecords::sampleTime(15), 1.5);
}

TEST(GaugeRecords, gaugesAndTheirRecordsAreCapped) {
    app::GaugeRecords records;
    for (std::size_t i = 0; i < app::GaugeRecords::kMaxGauges; ++i) {
        EXPECT_EQ(records.add(static_cast<double>(i), 0.0), i);
    }
    EXPECT_THROW(records.add(99.0, 0.0), std::invalid_argument);
    while (records.gauges().size() > 1) {
        records.remove(records.gauges().size() - 1);
    }
    EXPECT_THROW(records.add(std::nan(""), 0.0), std::invalid_argument);
    // A calm sea (no components): every sample reads 0; the record keeps its last kMaxSeconds.
    const std::vector<core::WaveComponent> calm;
    const long long last = app::GaugeRecords::firstSampleAt(app::GaugeRecords::kMaxSeconds + 50.0);
    for (long long n = 0; n <= last; ++n) {
        records.sample(calm, app::GaugeRecords::sampleTime(n), 1.0);
    }
    const app::GaugeRecord& record = records.gauges().front();
    const auto kept =
        static_cast<std::size_t>(app::GaugeRecords::kMaxSeconds / app::GaugeRecords::kInterval) + 1;
    EXPECT_EQ(record.t.size(), kept);
    EXPECT_NEAR(record.t.back(), app::GaugeRecords::kMaxSeconds + 50.0, 1e-6);
    EXPECT_NEAR(record.t.front(), 50.0, 1e-6);
    EXPECT_EQ(record.eta.back(), 0.0);
}

TEST(KeyTable, theActionsKeysAndTheHelpComeFromOneTable) {
    // Each shared action's key, and Help shows each under the same name.
    const std::vector<std::pair<app::KeyAction, const char*>> named{
        {app::KeyAction::Pause, "<b>Space</b>"},   {app::KeyAction::StepBack, "<b>,</b>"},
        {app::KeyAction::StepForward, "<b>.</b>"}, {app::KeyAction::Reset, "<b>R</b>"},
        {app::KeyAction::Charts, "<b>F</b>"},      {app::KeyAction::PresetTop, "<b>1</b>"},
        {app::KeyAction::PresetAcross, "<b>4</b>"}};
    const QString help = app::keyboardHelpHtml();
    EXPECT_EQ(app::actionKey(app::KeyAction::Pause), Qt::Key_Space);
    EXPECT_EQ(app::actionKey(app::KeyAction::StepBack), Qt::Key_Comma);
    EXPECT_EQ(app::actionKey(app::KeyAction::PresetTop), Qt::Key_1);
    EXPECT_EQ(app::actionKey(app::KeyAction::PresetAcross), Qt::Key_4);
    for (const auto& [action, name] : named) {
        EXPECT_TRUE(help.contains(QString::fromLatin1(name))) << name;
        // No action's key is also a keyCommand key.
        EXPECT_FALSE(app::keyCommand(app::actionKey(action))) << name;
    }
    EXPECT_EQ(help.count(QStringLiteral("<tr>")), static_cast<int>(app::keyRows().size()));
    EXPECT_TRUE(help.contains(QStringLiteral("<b>W</b> / <b>Up</b>")));
    EXPECT_TRUE(help.contains(QStringLiteral("<b>A</b> / <b>Left</b>, <b>D</b> / <b>Right</b>")));
    EXPECT_TRUE(help.contains(QStringLiteral("<td>mouse</td>")));
}
