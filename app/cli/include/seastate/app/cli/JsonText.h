// JSON text written piece by piece into a string, for the commands that stream their JSON output:
// a document held as nlohmann::json costs many times its text, and nlohmann's destructor allocates,
// which ends the program (std::terminate) when it runs while a std::bad_alloc unwinds.
#pragma once

#include <string>

namespace seastate::app {

/// Appends `value` as a JSON number, the shortest text that reads back as the same double ("0.1",
/// "2.0", "1e-05"). Throws std::runtime_error (exit status 1) for NaN or an infinity, which JSON
/// cannot hold and SeaState never writes.
void appendJsonNumber(std::string& out, double value);
/// Appends `value`, or null for +inf where the quantity is documented to be infinite (the peak
/// frequency of a calm sea, deep water's depth); NaN still throws.
void appendJsonNumberOrInfinity(std::string& out, double value);
/// Appends an integer.
void appendJsonInteger(std::string& out, long long value);
/// Appends `text` as a JSON string: quoted, with quotes, backslashes and control characters
/// escaped; in text that is not UTF-8, every byte from 0x80 up is written as \u00XX, so that the
/// output is always valid JSON.
void appendJsonString(std::string& out, const std::string& text);
/// Appends `"key": ` (with the key escaped).
void appendJsonKey(std::string& out, const std::string& key);

/// The `  "key": value` lines of a JSON object, appended to a string as they come (streamed):
/// the first one opens the object, close() ends it.
class JsonFields {
public:
    explicit JsonFields(std::string& out) : m_out(out) {}
    void number(const char* key, double value);
    /// The number, or null for +inf (appendJsonNumberOrInfinity).
    void numberOrNull(const char* key, double value);
    void integer(const char* key, long long value);
    void text(const char* key, const std::string& value);
    /// Opens `key` and leaves the value to the caller.
    void open(const char* key);
    /// Ends the object ("\n}\n"; "{}\n" when it has no field).
    void close();

private:
    std::string& m_out;
    bool m_first = true;
};

} // namespace seastate::app
