// What the info panel shows about the current sea of a session, read from core's session.
#pragma once

#include <seastate/core/session/SeaSession.h>

#include <cstddef>
#include <string>

namespace seastate::app {

/// What the info panel shows about the current sea.
struct SeaInfo {
    int seaStateClass = 0; ///< 0 for a measured sea (className then names its record)
    std::string className;
    double bandMin = 0.0;      ///< (rad/s)
    double bandMax = 0.0;      ///< (rad/s)
    double dw = 0.0;           ///< (rad/s); 0 when the bins are uneven (a measured sea)
    int frequencies = 0;       ///< n
    int directions = 0;        ///< m
    int components = 0;        ///< K, live components (dying ones included)
    double hsFull = 0.0;       ///< 4 sqrt(m0) of the current wind's full spectrum (m)
    double hsBand = 0.0;       ///< 4 sqrt(band integral of S) of the current wind (m)
    double hsTarget = 0.0;     ///< Hs of the components' targets (m)
    double hsComponents = 0.0; ///< Hs of the live components (m)
    double tp = 0.0;           ///< peak period (s); 0 for a calm sea
    double wPeak = 0.0;        ///< peak frequency (rad/s); 0 for a calm sea
    std::size_t vertices = 0;
    double spacing = 0.0;        ///< finest grid spacing (m)
    bool settled = true;         ///< no transition running
    double gridSide = 0.0;       ///< side of the grid's outer square (m)
    double peakWavelength = 0.0; ///< the peak wavelength the grid follows (m); 0 calm
    /// A measured sea: the record, not the wind, makes it. recordFacts is "Hs .. Tp .. from ..",
    /// meanDirection the direction its waves travel toward (rad, NaN without directional data;
    /// assumedDirections then says what was assumed) and arrowDirection what the arrow shows.
    bool measured = false;
    std::string recordTime;
    std::string recordFacts;
    double meanDirection = 0.0;
    std::string assumedDirections;
    double arrowDirection = 0.0; ///< (rad, toward)
};

/// The info panel's facts of `session` at its time.
SeaInfo seaInfo(const core::SeaSession& session);

} // namespace seastate::app
