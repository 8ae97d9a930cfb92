// The GUI's logic that needs no display (seastate_gui_logic): the keyboard table's commands.
#include <seastate/app/gui/view/KeyTable.h>

#include <Qt>
#include <gtest/gtest.h>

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
