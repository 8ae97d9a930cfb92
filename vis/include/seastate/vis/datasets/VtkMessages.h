// VTK's own error and warning text (printed by its output window, several lines, coloured).
#pragma once

namespace seastate::vis {

/// From now on, VTK's messages go nowhere: for the command line, whose contract is one line of
/// its own on stderr per error (VTK's errors still reach SeaState through exceptions, return
/// codes and error observers, which this does not change).
void discardVtkMessages();

} // namespace seastate::vis
