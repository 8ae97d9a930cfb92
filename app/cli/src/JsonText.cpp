// JSON text appended piece by piece (JsonText.h).
#include <seastate/app/cli/JsonText.h>
#include <seastate/core/common/Quoted.h>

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
    out += '"';
    core::appendEscaped(out, text, core::EscapeStyle::Json);
    out += '"';
}

void appendJsonKey(std::string& out, const std::string& key) {
    appendJsonString(out, key);
    out += ": ";
}

void JsonFields::number(const char* key, double value) {
    open(key);
    appendJsonNumber(m_out, value);
}

void JsonFields::numberOrNull(const char* key, double value) {
    open(key);
    appendJsonNumberOrInfinity(m_out, value);
}

void JsonFields::integer(const char* key, long long value) {
    open(key);
    appendJsonInteger(m_out, value);
}

void JsonFields::text(const char* key, const std::string& value) {
    open(key);
    appendJsonString(m_out, value);
}

void JsonFields::open(const char* key) {
    m_out += m_first ? "{\n  " : ",\n  ";
    m_first = false;
    appendJsonKey(m_out, key);
}

void JsonFields::close() {
    m_out += m_first ? "{}\n" : "\n}\n";
    m_first = false;
}

} // namespace seastate::app
