// CSV lines split into fields (CsvText.h).
#include <seastate/core/common/CsvText.h>

namespace seastate::core {

std::vector<std::string> splitCsvLine(std::string_view line) {
    std::vector<std::string> fields;
    if (line.empty()) {
        return fields;
    }
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        const std::string_view field = line.substr(
            start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        const std::size_t a = field.find_first_not_of(" \t\r");
        const std::size_t b = field.find_last_not_of(" \t\r");
        fields.emplace_back(a == std::string_view::npos ? std::string_view()
                                                        : field.substr(a, b - a + 1));
        if (comma == std::string_view::npos) {
            return fields;
        }
        start = comma + 1;
    }
}

} // namespace seastate::core
