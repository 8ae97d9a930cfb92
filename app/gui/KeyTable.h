// The GUI's keyboard table (Help > Keyboard) for the keys that are not shortcuts of a shared
// action: viewpoint moves and wind changes.
#pragma once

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

} // namespace seastate::app
