// The user's timed edits of a session: winds set by hand and viewpoints moved by hand. With the
// scenario they define the session (SeaSession), and a scenario file keeps them (its `edits` key).
#pragma once

#include <vector>

namespace seastate::core {

/// A wind set by hand at a moment of simulated time.
struct WindEdit {
    double time = 0.0;      ///< simulated time of the edit (s), in limits::kWindTime
    double speed = 0.0;     ///< wind speed at 19.5 m (m/s), in limits::kWindSpeed
    double direction = 0.0; ///< direction the wind blows toward (rad), finite
};

/// A wind edit's direction as a session keeps it (rad): wrapped into [-pi, pi), then made the
/// radian value of a direction in degrees (degToRad(radToDeg(.)), within an ulp of it), so that a
/// saved session, whose file gives directions in degrees, reads back to the very same bits.
double editDirection(double direction);

/// A viewpoint moved by hand at a moment of simulated time: from then on it stays there.
struct ViewpointEdit {
    double time = 0.0; ///< simulated time of the move (s), in limits::kWindTime
    double x = 0.0;    ///< (m), in limits::kViewpoint
    double z = 0.0;    ///< (m), in limits::kViewpoint
};

/// Every edit of a session, each kind in non-decreasing time order.
struct SessionEdits {
    std::vector<WindEdit> wind;
    std::vector<ViewpointEdit> viewpoint;
    bool empty() const { return wind.empty() && viewpoint.empty(); }
};

} // namespace seastate::core
