// The keyboard table of the GUI.
#include <seastate/app/gui/view/KeyTable.h>

#include <QStringList>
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

int actionKey(KeyAction action) {
    static constexpr std::array<int, kKeyActions> kKeys{
        Qt::Key_Space, Qt::Key_Comma, Qt::Key_Period, Qt::Key_R, Qt::Key_F,
        Qt::Key_1,     Qt::Key_2,     Qt::Key_3,      Qt::Key_4};
    return kKeys.at(static_cast<std::size_t>(action));
}

const std::array<KeyRow, 12>& keyRows() {
    static constexpr std::array<KeyRow, 12> kRows{{
        {"W / Up", "move the viewpoint forward (the grid follows, snapped)"},
        {"S / Down", "move the viewpoint back"},
        {"A / Left; D / Right", "move the viewpoint left / right"},
        {"+ / -", "wind speed up / down by 1 m/s"},
        {"[ / ]", "turn the wind by -15 / +15 degrees"},
        {"Space", "pause / play"},
        {", / .", "pause and step back / forward by 0.05 s (the timeline)"},
        {"R", "reset the sea to t = 0 and the camera"},
        {"1 / 2", "top view / oblique view (the default)"},
        {"3 / 4", "looking downwind / across the wind"},
        {"F", "show / hide the Charts dock"},
        {"mouse", "left drag orbits, right drag or wheel zooms, middle drag pans"},
    }};
    return kRows;
}

QString keyboardHelpHtml() {
    QString html = QStringLiteral("<table cellpadding=\"3\">\n");
    for (const KeyRow& row : keyRows()) {
        const QString keys = QString::fromLatin1(row.keys).toHtmlEscaped();
        // Each key bold, the separators plain: "<b>W</b> / <b>Up</b>".
        QStringList parts;
        for (const QString& alternative : keys.split(QStringLiteral("; "))) {
            QStringList names;
            for (const QString& name : alternative.split(QStringLiteral(" / "))) {
                names << (QString::fromLatin1(row.keys) == QStringLiteral("mouse")
                              ? name
                              : QStringLiteral("<b>%1</b>").arg(name));
            }
            parts << names.join(QStringLiteral(" / "));
        }
        html += QStringLiteral("<tr><td>%1</td><td>%2</td></tr>\n")
                    .arg(parts.join(QStringLiteral(", ")),
                         QString::fromLatin1(row.does).toHtmlEscaped());
    }
    return html + QStringLiteral("</table>");
}

} // namespace seastate::app
