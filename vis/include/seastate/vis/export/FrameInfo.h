// Plain data describing one exported frame: the sea's state (for VTK field data) and the rows of
// the component and spectrum tables. vis takes these as given; core and app compute them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace seastate::vis {

/// Scalar facts about the sea at one instant, stored as field data of each surface frame.
struct FrameInfo {
    double time = 0.0;             ///< simulation time t (s)
    double windSpeed = 0.0;        ///< wind speed at 19.5 m (m/s)
    double windDirectionDeg = 0.0; ///< direction the wind blows toward, from +x toward +z (deg)
    int seaStateClass = 0;         ///< class of the sea-state table for the wind (1..6, 0 = calm)
    double hsNow = 0.0;            ///< Hs of the live components, 4 sqrt(sum a^2 / 2) (m)
    double hsTarget = 0.0;         ///< Hs the components approach, from their targets (m)
    std::uint64_t seed = 0;        ///< seed of the initial phases
    int componentCount = 0;        ///< live components
    std::string version;           ///< SeaState version that wrote the frame
    /// Finite depth only (else the fields are not written): whether the sea is depth-limited
    /// (core::depthLimitation: Hs / h > 0.42 or k_p h < pi / 10), and Hs / h.
    bool finiteDepth = false;
    bool depthLimited = false;
    double hsOverDepth = 0.0; ///< (dimensionless)
    /// The grid's finest spacing (m) and the time (s) it was chosen at: a frame whose
    /// gridSpacingTime is later than the previous frame's time starts a new spacing (the grid
    /// follows the sea, docs/grid.md). Written only when gridSpacing > 0.
    double gridSpacing = 0.0;
    double gridSpacingTime = 0.0;
};

/// One wave component at one instant (a row of components.csv and a point of components.pvd).
struct ComponentRow {
    long long id = 0;       ///< stable identifier of the component over the run
    double w = 0.0;         ///< angular frequency (rad/s)
    double theta = 0.0;     ///< propagation direction from +x toward +z (rad)
    double kx = 0.0;        ///< wave-vector x component k cos(theta) (rad/m)
    double kz = 0.0;        ///< wave-vector z component k sin(theta) (rad/m)
    double amplitude = 0.0; ///< live amplitude a (m)
    double target = 0.0;    ///< amplitude a' the component approaches (m)
};

/// One frequency of the spectrum at one instant (a row of spectrum.csv).
struct SpectrumRow {
    double w = 0.0;         ///< bin-centre angular frequency (rad/s)
    double target = 0.0;    ///< S(w) of the current wind (m^2 s)
    double effective = 0.0; ///< sum over the bin's live components of a^2 / (2 dw) (m^2 s)
};

} // namespace seastate::vis
