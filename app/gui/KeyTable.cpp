// The keyboard table of the GUI.
#include "KeyTable.h"

#include <Qt>

namespace seastate::app {
namespace {

constexpr double kWindSpeedStep = 1.0;    // m/s per +/- press
constexpr double kWindTurnStepDeg = 15.0; // deg per [ ] press

} // namespace

std::optional<KeyCommand> keyCommand(int key) {
    KeyCommand command;
    switch (key) {
    case Qt::Key_W:
    case Qt::Key_Up:
        command.forward = 1.0;
        break;
    case Qt::Key_S:
    case Qt::Key_Down:
        command.forward = -1.0;
        break;
    case Qt::Key_A:
    case Qt::Key_Left:
        command.right = -1.0;
        break;
    case Qt::Key_D:
    case Qt::Key_Right:
        command.right = 1.0;
        break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        command.windSpeedStep = kWindSpeedStep;
        break;
    case Qt::Key_Minus:
    case Qt::Key_Underscore:
        command.windSpeedStep = -kWindSpeedStep;
        break;
    case Qt::Key_BracketLeft:
        command.windTurnDeg = -kWindTurnStepDeg;
        break;
    case Qt::Key_BracketRight:
        command.windTurnDeg = kWindTurnStepDeg;
        break;
    default:
        return std::nullopt;
    }
    return command;
}

} // namespace seastate::app
