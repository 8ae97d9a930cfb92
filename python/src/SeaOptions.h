// The sea options of the Python module, read by the command line's ModelOptions so that a call
// accepts, rejects and defaults exactly as the same options of `seastate summary` do.
#pragma once

#include <seastate/core/spectra/SeaParams.h>

#include <optional>
#include <string>

namespace seastate::python {

/// The model options of the command line as Python keywords; an empty field is an option not
/// given (the CLI's default). Units as on the command line: direction in degrees from +x toward
/// +z (the direction the wind blows toward), everything else SI.
struct SeaOptions {
    std::optional<double> wind, direction, fetch, s, depth, gravity, frequencyPeriod, wMin, wMax,
        dw;
    /// Integers as decimal text (Python's ints are unbounded: the CLI's parse checks them).
    std::optional<std::string> directions, seed;
    std::optional<std::string> spectrum, spreading, frequencies, spectrumFile, record;

    /// The sea these options describe, as `seastate summary` builds it (a measured record is
    /// read from spectrumFile). Throws seastate::app::UsageError or CLI::ParseError with the
    /// command line's message.
    core::SeaParams toSeaParams() const;
};

} // namespace seastate::python
