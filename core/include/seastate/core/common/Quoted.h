// Text checks and quoting for messages: a file name or other user text as SeaState shows it in a
// one-line message, so that no name can split a line or pass for part of the message around it.
#pragma once

#include <cstddef>
#include <string>

namespace seastate::core {

/// Offset of the first byte that breaks UTF-8 (or a NUL byte, then isNul is set), or npos when
/// the text is clean UTF-8.
std::size_t firstBadByte(const std::string& text, bool& isNul);

/// How appendEscaped() writes what it escapes.
enum class EscapeStyle {
    Message,  ///< `"` `\` as \" \\, \n \t \r, other controls, DEL and bytes of non-UTF-8 text as
              ///< \xHH
    Json,     ///< the same as JSON spells it: other controls and non-UTF-8 bytes as \u00XX
    Controls, ///< only line breaks, tabs, other controls and DEL, as Message does
};

/// Appends `text` to `out` with what `style` escapes escaped: the one escaper of quoted text
/// (file names in messages, JSON strings, the last guard of one-line messages). "Non-UTF-8
/// bytes": every byte from 0x80 up when the text as a whole is not UTF-8.
void appendEscaped(std::string& out, const std::string& text, EscapeStyle style);

/// A file name as messages show it: as is when it is plain printable UTF-8 text, else in double
/// quotes with quotes, backslashes and control characters escaped (\n, \t, \r, \xHH, and \xHH
/// for every byte of a name that is not UTF-8), so that no name can split or forge a line of
/// output. quotePath("a.json") == "a.json", quotePath("a\nb") == "\"a\\nb\"".
std::string quotePath(const std::string& path);

/// A token of user text (a number, a string, a record time) as a message shows it: in double
/// quotes, escaped like quotePath(), and cut to its first `maxBytes` bytes (at a UTF-8 boundary)
/// followed by "..." when longer, so that a 16 MiB token makes a short message.
std::string quoteToken(const std::string& text, std::size_t maxBytes = 40);

/// `message` with every span between two `quote` characters longer than `maxBytes` cut to its
/// first maxBytes - 3 bytes and "..." (for library messages that quote a whole token, such as
/// nlohmann's "last read: '...'").
std::string cutQuotedSpans(const std::string& message, char quote, std::size_t maxBytes = 40);

/// `message` cut to at most `maxBytes` bytes (at a UTF-8 boundary, ending in "...") and with
/// line breaks and other control characters escaped: the last guard of every one-line message.
std::string boundedLine(const std::string& message, std::size_t maxBytes = 1000);

} // namespace seastate::core
