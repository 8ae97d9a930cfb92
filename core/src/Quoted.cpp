// Text checks and quoting for one-line messages.
#include <seastate/core/Quoted.h>

namespace seastate::core {

std::size_t firstBadByte(const std::string& text, bool& isNul) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
    const std::size_t n = text.size();
    for (std::size_t i = 0; i < n;) {
        const unsigned char c = bytes[i];
        isNul = c == 0;
        if (isNul) {
            return i;
        }
        std::size_t length = 0;
        unsigned minimum = 0;
        if (c < 0x80) {
            ++i;
            continue;
        }
        if ((c & 0xE0U) == 0xC0U) {
            length = 2;
            minimum = 0x80;
        } else if ((c & 0xF0U) == 0xE0U) {
            length = 3;
            minimum = 0x800;
        } else if ((c & 0xF8U) == 0xF0U) {
            length = 4;
            minimum = 0x10000;
        } else {
            return i;
        }
        if (i + length > n) {
            return i;
        }
        unsigned code = c & (0xFFU >> (length + 1));
        for (std::size_t k = 1; k < length; ++k) {
            if ((bytes[i + k] & 0xC0U) != 0x80U) {
                return i;
            }
            code = (code << 6U) | (bytes[i + k] & 0x3FU);
        }
        // Overlong forms, surrogates and values beyond U+10FFFF are not UTF-8.
        if (code < minimum || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) {
            return i;
        }
        i += length;
    }
    return std::string::npos;
}

std::string quotePath(const std::string& path) {
    bool isNul = false;
    const bool utf8 = firstBadByte(path, isNul) == std::string::npos;
    bool plain = !path.empty() && utf8;
    for (const char c : path) {
        const auto byte = static_cast<unsigned char>(c);
        plain = plain && byte > 0x20U && byte != 0x7FU && c != '"' && c != '\\' && c != '\'';
    }
    if (plain) {
        return path;
    }
    static const char* const kHex = "0123456789abcdef";
    std::string out = "\"";
    for (const char c : path) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += {'\\', c};
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else if (byte < 0x20U || byte == 0x7FU || (byte >= 0x80U && !utf8)) {
            out += {'\\', 'x', kHex[byte >> 4U], kHex[byte & 0xFU]};
        } else {
            out += c;
        }
    }
    return out + "\"";
}

} // namespace seastate::core
