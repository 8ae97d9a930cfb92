// Text checks and quoting for one-line messages.
#include <seastate/core/common/Quoted.h>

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

void appendEscaped(std::string& out, const std::string& text, EscapeStyle style) {
    static const char* const kHex = "0123456789abcdef";
    const bool quotes = style != EscapeStyle::Controls;
    bool isNul = false;
    const bool utf8 = !quotes || firstBadByte(text, isNul) == std::string::npos;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (quotes && (c == '"' || c == '\\')) {
            out += {'\\', c};
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else if (byte < 0x20U || (byte == 0x7FU && style != EscapeStyle::Json) ||
                   (byte >= 0x80U && !utf8)) {
            out += style == EscapeStyle::Json ? std::string{'\\', 'u', '0', '0'} : "\\x";
            out += {kHex[byte >> 4U], kHex[byte & 0xFU]};
        } else {
            out += c;
        }
    }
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
    std::string out = "\"";
    appendEscaped(out, path, EscapeStyle::Message);
    return out + "\"";
}

namespace {

/// The longest prefix of `text` of at most `bytes` bytes that does not split a UTF-8 sequence.
std::size_t utf8Cut(const std::string& text, std::size_t bytes) {
    if (bytes >= text.size()) {
        return text.size();
    }
    std::size_t cut = bytes;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0U) == 0x80U) {
        --cut;
    }
    return cut;
}

/// Control characters escaped as quotePath() does, everything else as it is.
std::string escapeControls(const std::string& text) {
    std::string out;
    appendEscaped(out, text, EscapeStyle::Controls);
    return out;
}

} // namespace

std::string quoteToken(const std::string& text, std::size_t maxBytes) {
    const bool cut = text.size() > maxBytes;
    const std::string shown = cut ? text.substr(0, utf8Cut(text, maxBytes)) : text;
    std::string quoted = quotePath(shown);
    if (quoted.empty() || quoted.front() != '"') {
        quoted = "\"" + quoted + "\"";
    }
    if (cut) {
        quoted.insert(quoted.size() - 1, "...");
    }
    return quoted;
}

std::string cutQuotedSpans(const std::string& message, char quote, std::size_t maxBytes) {
    std::string out;
    std::size_t at = 0;
    while (at < message.size()) {
        const std::size_t open = message.find(quote, at);
        const std::size_t close =
            open == std::string::npos ? std::string::npos : message.find(quote, open + 1);
        if (close == std::string::npos) {
            const std::string rest = message.substr(at);
            // An unclosed quote: cut what follows it too.
            if (open != std::string::npos && message.size() - open - 1 > maxBytes) {
                const std::string span = message.substr(open + 1);
                return out + message.substr(at, open + 1 - at) +
                       span.substr(0, utf8Cut(span, maxBytes - 3)) + "...";
            }
            return out + rest;
        }
        const std::string span = message.substr(open + 1, close - open - 1);
        out += message.substr(at, open + 1 - at);
        out += span.size() > maxBytes ? span.substr(0, utf8Cut(span, maxBytes - 3)) + "..." : span;
        out += quote;
        at = close + 1;
    }
    return out;
}

std::string boundedLine(const std::string& message, std::size_t maxBytes) {
    std::string line = escapeControls(message);
    if (line.size() > maxBytes) {
        line = line.substr(0, utf8Cut(line, maxBytes - 3)) + "...";
    }
    return line;
}

} // namespace seastate::core
