// Argument checks shared by core's constructors: each throws std::invalid_argument with a message
// naming the parameter, its allowed range and the value found.
#pragma once

#include <seastate/core/common/Limits.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace seastate::core::detail {

inline std::string formatValue(double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

[[noreturn]] inline void fail(const std::string& name, const std::string& range, double value) {
    throw std::invalid_argument(name + " must be " + range + " (got " + formatValue(value) + ")");
}

/// Requires lo <= value <= hi (and finite unless hi is infinite).
inline void requireInRange(const std::string& name, double value, double lo, double hi,
                           const std::string& range) {
    if (std::isnan(value) || value < lo || value > hi || (std::isinf(value) && !std::isinf(hi))) {
        fail(name, range, value);
    }
}

/// Requires value in `range`; the message gives the range, then `more` ("in [0, 100] m/s").
inline void requireIn(const std::string& name, double value, const limits::RealRange& range,
                      const std::string& more = "") {
    requireInRange(name, value, range.lo, range.hi, "in " + limits::toString(range) + more);
}

/// Requires an integer in `range`: "directions must be in [1, 1024] (got 0)".
inline void requireIn(const std::string& name, long long value, const limits::IntRange& range) {
    if (!range.contains(value)) {
        throw std::invalid_argument(name + " must be in " + limits::toString(range) + " (got " +
                                    std::to_string(value) + ")");
    }
}

inline void requirePositive(const std::string& name, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) {
        fail(name, "a finite number > 0", value);
    }
}

inline void requireNonNegative(const std::string& name, double value) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
        fail(name, "a finite number >= 0", value);
    }
}

inline void requireFinite(const std::string& name, double value) {
    if (!std::isfinite(value)) {
        fail(name, "a finite number", value);
    }
}

} // namespace seastate::core::detail
