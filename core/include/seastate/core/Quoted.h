// Text checks and quoting for messages: a file name or other user text as SeaState shows it in a
// one-line message, so that no name can split a line or pass for part of the message around it.
#pragma once

#include <cstddef>
#include <string>

namespace seastate::core {

/// Offset of the first byte that breaks UTF-8 (or a NUL byte, then isNul is set), or npos when
/// the text is clean UTF-8.
std::size_t firstBadByte(const std::string& text, bool& isNul);

/// A file name as messages show it: as is when it is plain printable UTF-8 text, else in double
/// quotes with quotes, backslashes and control characters escaped (\n, \t, \r, \xHH, and \xHH
/// for every byte of a name that is not UTF-8), so that no name can split or forge a line of
/// output. quotePath("a.json") == "a.json", quotePath("a\nb") == "\"a\\nb\"".
std::string quotePath(const std::string& path);

} // namespace seastate::core
