// JSON text appended piece by piece (JsonText.h).
#include "JsonText.h"

#include <seastate/core/Quoted.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace seastate::app {

void appendJsonNumber(std::string& out, double value) {
    if (!std::isfinite(value)) {
        throw std::runtime_error("the output would hold a non-finite number; nothing more was "
                                 "written");
    }
    char buffer[32];
    const std::to_chars_result end = std::to_chars(buffer, buffer + sizeof buffer, value);
    const std::string_view text(buffer, static_cast<std::size_t>(end.ptr - buffer));
    out += text;
    if (text.find_first_of(".e") == std::string_view::npos) {
        out += ".0"; // a double stays a double for JSON readers that tell 2 from 2.0
    }
}

void appendJsonNumberOrInfinity(std::string& out, double value) {
    if (std::isinf(value) && value > 0.0) {
        out += "null";
        return;
    }
    appendJsonNumber(out, value);
}

void appendJsonInteger(std::string& out, long long value) {
    out += std::to_string(value);
}

void appendJsonString(std::string& out, const std::string& text) {
    static const char* const kHex = "0123456789abcdef";
    bool isNul = false;
    const bool utf8 = core::firstBadByte(text, isNul) == std::string::npos;
    out += '"';
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += {'\\', c};
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else if (byte < 0x20U || (byte >= 0x80U && !utf8)) {
            out += {'\\', 'u', '0', '0', kHex[byte >> 4U], kHex[byte & 0xFU]};
        } else {
            out += c;
        }
    }
    out += '"';
}

void appendJsonKey(std::string& out, const std::string& key) {
    appendJsonString(out, key);
    out += ": ";
}

} // namespace seastate::app
