// Plain decimal numbers read from text (NumberText.h).
#include <seastate/core/common/NumberText.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace seastate::core {
namespace {

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

/// Whether `text` is [+-]?(D+(.D*)?|.D+)([eE][+-]?D+)?, D a decimal digit.
bool isDecimal(std::string_view text) {
    std::size_t i = 0;
    const std::size_t n = text.size();
    if (i < n && (text[i] == '+' || text[i] == '-')) {
        ++i;
    }
    std::size_t digits = 0;
    while (i < n && isDigit(text[i])) {
        ++i;
        ++digits;
    }
    if (i < n && text[i] == '.') {
        ++i;
        while (i < n && isDigit(text[i])) {
            ++i;
            ++digits;
        }
    }
    if (digits == 0) {
        return false;
    }
    if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        if (i < n && (text[i] == '+' || text[i] == '-')) {
            ++i;
        }
        std::size_t exponent = 0;
        while (i < n && isDigit(text[i])) {
            ++i;
            ++exponent;
        }
        if (exponent == 0) {
            return false;
        }
    }
    return i == n;
}

} // namespace

bool readDecimal(std::string_view text, double& value) {
    if (!isDecimal(text)) {
        return false;
    }
    // from_chars takes no leading '+'; its general format reads exactly the grammar above.
    if (text.front() == '+') {
        text.remove_prefix(1);
    }
    double read = 0.0;
    const std::from_chars_result result =
        std::from_chars(text.data(), text.data() + text.size(), read, std::chars_format::general);
    if (result.ec != std::errc() || result.ptr != text.data() + text.size() ||
        !std::isfinite(read)) {
        return false;
    }
    value = read;
    return true;
}

std::string formatDecimal(double value, int significant) {
    if (std::isnan(value)) {
        return "nan"; // not "-nan"
    }
    // std::to_chars is %g in the C locale whatever the program's locale (Qt sets the user's).
    char text[40];
    const std::to_chars_result end =
        std::to_chars(text, text + sizeof text, value, std::chars_format::general,
                      std::clamp(significant, 1, 17));
    return {text, end.ptr};
}

} // namespace seastate::core
