// Argument checks shared by core's constructors: each throws std::invalid_argument with a message
// naming the parameter, its allowed range and the value found.
#pragma once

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
