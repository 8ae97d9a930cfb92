// The range texts of the limits' messages.
#include <seastate/core/common/Limits.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace seastate::core::limits {

std::string bound(double value) {
    char text[32];
    const double magnitude = std::abs(value);
    if (magnitude >= 1.0e4 || (magnitude > 0.0 && magnitude <= 1.0e-3)) {
        std::snprintf(text, sizeof text, "%.0e", value);
        if (std::strtod(text, nullptr) == value) {
            const std::string s = text; // "1e+08", "1e-09"
            const std::size_t e = s.find('e');
            const bool negative = s[e + 1] == '-';
            const std::size_t digits = s.find_first_not_of('0', e + 2);
            return s.substr(0, e + 1) + (negative ? "-" : "") + s.substr(digits);
        }
    }
    std::snprintf(text, sizeof text, "%.10g", value);
    return text;
}

std::string toString(const RealRange& range) {
    // The real bounds, also for a range that stands for "> 0": "(0, 1000]" would call 1e-300 valid.
    return "[" + bound(range.lo) + ", " + bound(range.hi) + "]";
}

std::string toString(const IntRange& range) {
    return "[" + std::to_string(range.lo) + ", " + std::to_string(range.hi) + "]";
}

} // namespace seastate::core::limits
