// A file name or other user text as SeaState shows it in a one-line message: in double quotes,
// with control characters, quotes and backslashes escaped, so that no name can split a line or
// pass for part of the message around it.
#pragma once

#include <string>
#include <string_view>

namespace seastate::core {

/// `text` in double quotes; '"' and '\' get a backslash, \n \r \t are spelled so, and every other
/// byte below 0x20 or equal to 0x7f becomes \xNN. Other bytes (UTF-8 included) pass unchanged.
/// quoted("a\nb") == "\"a\\nb\"".
std::string quoted(std::string_view text);

} // namespace seastate::core
