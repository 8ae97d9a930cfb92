// The GUI's keyboard, in one table: the keys of the shared actions (pause, steps, reset, charts,
// camera presets), which the actions take as their shortcuts, the keys handled here (viewpoint
// moves and wind changes, keyCommand), and Help > Keyboard's text, made from the same table.
#pragma once

#include <QString>

#include <array>
#include <optional>

namespace seastate::app {

/// What one key press does.
struct KeyCommand {
    double forward = 0.0;       ///< viewpoint steps along the view direction
    double right = 0.0;         ///< viewpoint steps to the right of it
    double windSpeedStep = 0.0; ///< change of the wind speed (m/s); the speed stays >= 0
    double windTurnDeg = 0.0;   ///< turn of the wind direction (deg), positive from +x toward +z

    bool movesViewpoint() const { return forward != 0.0 || right != 0.0; }
};

/// The command of a Qt::Key: W/Up, S/Down, A/Left, D/Right move the viewpoint; + and - change the
/// wind speed by 1 m/s, [ and ] turn it by -15 / +15 degrees. Nothing for other keys.
std::optional<KeyCommand> keyCommand(int key);

/// The shared actions that have a key.
enum class KeyAction {
    Pause,
    StepBack,
    StepForward,
    Reset,
    Charts,
    PresetTop,
    PresetOblique,
    PresetDownwind,
    PresetAcross,
};
inline constexpr std::size_t kKeyActions = 9;

/// One row of the keyboard table: the keys as Help shows them (alternatives for one thing split by
/// " / ", for different things by "; "), and what they do.
struct KeyRow {
    const char* keys;
    const char* does;
};

/// The Qt::Key of a shared action (its shortcut).
int actionKey(KeyAction action);
/// Every row of the keyboard table, in Help's order: the keyCommand keys, then the actions'.
const std::array<KeyRow, 12>& keyRows();
/// Help > Keyboard: keyRows() as an HTML table, with the mouse's row last.
QString keyboardHelpHtml();

} // namespace seastate::app
