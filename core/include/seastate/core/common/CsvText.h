// The one splitter of CSV lines SeaState reads (the sea-state table, spectrum tables, `seastate
// stats` records): plain comma-separated fields, no quoting, as SeaState and the GUI write them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace seastate::core {

/// The fields of one CSV line, each trimmed of spaces, tabs and a carriage return; a trailing
/// comma gives a last, empty field ("a,b," has three). An empty line has no field.
std::vector<std::string> splitCsvLine(std::string_view line);

} // namespace seastate::core
