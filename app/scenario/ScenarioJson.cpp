// Reading and writing scenario JSON with nlohmann::json: every key is checked for being known and
// of the right type here; value ranges are checked once, by core::Scenario::validate().
#include "ScenarioJson.h"

#include "measured/MeasuredFiles.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <set>
#include <sstream>
#include <vector>

namespace seastate::app {
namespace {

using nlohmann::json;

/// Scenario files are a few kilobytes; anything this big is a mistake (docs/limits.md).
constexpr std::size_t kMaxScenarioBytes = 16U << 20U;

std::string composeMessage(const std::string& source, const std::string& keyPath,
                           const std::string& message) {
    return source + ": " + (keyPath.empty() ? std::string() : keyPath + ": ") + message;
}

/// A short description of a JSON value for "found ..." (strings and numbers are quoted in full
/// up to 40 characters).
std::string describe(const json& value) {
    switch (value.type()) {
    case json::value_t::null:
        return "null";
    case json::value_t::boolean:
        return value.get<bool>() ? "true" : "false";
    case json::value_t::string: {
        std::string text = value.get<std::string>();
        if (text.size() > 40) {
            text = text.substr(0, 37) + "...";
        }
        return "the string \"" + text + "\"";
    }
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
        return "the number " + value.dump();
    case json::value_t::array:
        return "an array";
    case json::value_t::object:
        return "an object";
    default:
        return "a value of another kind";
    }
}

/// Offset of the first byte that breaks UTF-8 (or a NUL byte), or npos when the text is clean.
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

/// Walks the document, checking keys and types, and fills a core::Scenario.
class Reader {
public:
    explicit Reader(std::string source) : m_source(std::move(source)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& expected,
                           const json& found) const {
        throw ScenarioError(m_source, path, "expected " + expected + ", found " + describe(found));
    }

    /// Rejects keys of `object` outside `allowed`, naming the first unknown one.
    void requireKeys(const json& object, const std::string& path,
                     std::initializer_list<const char*> allowed) const {
        for (auto it = object.begin(); it != object.end(); ++it) {
            bool known = false;
            std::string list;
            for (const char* key : allowed) {
                known = known || it.key() == key;
                list += (list.empty() ? "" : ", ") + std::string(key);
            }
            if (!known) {
                throw ScenarioError(m_source, join(path, it.key()),
                                    "unknown key (expected one of: " + list + ")");
            }
        }
    }

    const json& object(const json& value, const std::string& path) const {
        if (!value.is_object()) {
            fail(path, "an object", value);
        }
        return value;
    }

    double number(const json& value, const std::string& path) const {
        if (!value.is_number()) {
            fail(path, "a number", value);
        }
        const double x = value.get<double>();
        if (!std::isfinite(x)) {
            fail(path, "a finite number", value);
        }
        return x;
    }

    long long integer(const json& value, const std::string& path) const {
        if (!value.is_number_integer()) {
            fail(path, "an integer", value);
        }
        if (value.is_number_unsigned() && value.get<std::uint64_t>() > 1000000000ULL) {
            return 1000000001LL; // out of every range; validate() names the key
        }
        return value.get<long long>();
    }

    std::string string(const json& value, const std::string& path) const {
        if (!value.is_string()) {
            fail(path, "a string", value);
        }
        return value.get<std::string>();
    }

    /// Calls f(name) and turns its std::invalid_argument into a ScenarioError at path.
    template <typename F>
    auto named(const json& value, const std::string& path, const std::string& choices, F f) const {
        const std::string name = string(value, path);
        try {
            return f(name);
        } catch (const std::invalid_argument&) {
            fail(path, "one of " + choices, value);
        }
    }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }
    static std::string index(const std::string& path, std::size_t i) {
        return path + "[" + std::to_string(i) + "]";
    }

    core::Scenario read(const json& root) const {
        object(root, "");
        requireKeys(root, "",
                    {"description", "seed", "gravity", "spectrum", "spreading", "depth", "wind",
                     "transition", "grid", "viewpoint", "output"});
        core::Scenario s;
        if (root.contains("description")) {
            s.description = string(root["description"], "description");
        }
        if (root.contains("seed")) {
            const json& seed = root["seed"];
            if (!seed.is_number_unsigned()) { // JSON integers >= 0 parse as unsigned
                fail("seed", "an integer in [0, 18446744073709551615]", seed);
            }
            s.seed = seed.get<std::uint64_t>();
        }
        if (root.contains("gravity")) {
            s.gravity = number(root["gravity"], "gravity");
        }
        if (root.contains("spectrum")) {
            readSpectrum(root["spectrum"], s);
        }
        if (root.contains("spreading")) {
            readSpreading(root["spreading"], s);
        }
        if (root.contains("depth") && !root["depth"].is_null()) {
            s.depth = number(root["depth"], "depth");
        }
        if (!root.contains("wind")) {
            throw ScenarioError(m_source, "wind",
                                "missing (expected a wind schedule: an array of "
                                "{time, speed, direction})");
        }
        readWind(root["wind"], s);
        if (s.spectrum == core::SpectrumModel::Measured) {
            loadMeasured(s);
        }
        if (root.contains("transition")) {
            readTransition(root["transition"], s);
        }
        if (root.contains("grid")) {
            readGrid(root["grid"], s);
        }
        if (root.contains("viewpoint")) {
            readViewpoint(root["viewpoint"], s);
        }
        if (root.contains("output")) {
            readOutput(root["output"], s);
        }
        try {
            s.validate();
        } catch (const core::ScenarioValueError& error) {
            throw ScenarioError(m_source, error.keyPath(),
                                "expected " + error.expected() + ", found " + error.found());
        } catch (const std::invalid_argument& error) {
            throw ScenarioError(m_source, "", error.what());
        }
        return s;
    }

private:
    void readSpectrum(const json& value, core::Scenario& s) const {
        object(value, "spectrum");
        requireKeys(value, "spectrum", {"model", "fetch", "file", "frequencies"});
        if (value.contains("model")) {
            s.spectrum = named(value["model"], "spectrum.model",
                               R"("pm", "jonswap", "measured", "tma")", core::parseSpectrumModel);
        }
        if (value.contains("fetch")) {
            s.fetch = number(value["fetch"], "spectrum.fetch");
        }
        if (value.contains("file")) {
            s.measured.file = string(value["file"], "spectrum.file");
        }
        if (value.contains("frequencies")) {
            s.frequencies = named(value["frequencies"], "spectrum.frequencies",
                                  R"("centre", "random")", core::parseFrequencySampling);
        }
        if (s.spectrum == core::SpectrumModel::Measured && s.measured.file.empty()) {
            throw ScenarioError(m_source, "spectrum.file",
                                "missing (expected the measured spectrum's file)");
        }
    }

    /// Reads the measured file (relative to the scenario's folder) and the records the schedule
    /// names; wind[i].record becomes the record's own time.
    void loadMeasured(core::Scenario& s) const {
        std::filesystem::path file(s.measured.file);
        if (file.is_relative()) {
            file = std::filesystem::path(m_source).parent_path() / file;
        }
        std::unique_ptr<MeasuredSource> source;
        try {
            source = std::make_unique<MeasuredSource>(file.string());
        } catch (const std::invalid_argument& error) {
            throw ScenarioError(m_source, "spectrum.file", error.what());
        }
        for (std::size_t i = 0; i < s.wind.size(); ++i) {
            core::WindPoint& point = s.wind[i];
            std::shared_ptr<const core::MeasuredSpectrum> record;
            try {
                record = source->record(point.record);
            } catch (const std::invalid_argument& error) {
                throw ScenarioError(m_source, index("wind", i) + ".record", error.what());
            }
            point.record = record->time;
            if (!s.measured.find(record->time)) { // a CSV table's one record has no time
                s.measured.records.push_back(record);
            }
        }
    }

    void readSpreading(const json& value, core::Scenario& s) const {
        object(value, "spreading");
        requireKeys(value, "spreading", {"model", "directions", "s"});
        if (value.contains("model")) {
            s.spreading.model =
                named(value["model"], "spreading.model", R"("ittc", "paper-literal", "cos2s")",
                      core::parseSpreadingModel);
        }
        if (value.contains("directions")) {
            s.directions = clampInt(integer(value["directions"], "spreading.directions"));
        }
        if (value.contains("s")) {
            s.spreading.s = number(value["s"], "spreading.s");
        }
    }

    void readWind(const json& value, core::Scenario& s) const {
        if (!value.is_array()) {
            fail("wind", "an array of wind points", value);
        }
        if (value.empty()) {
            throw ScenarioError(m_source, "wind",
                                "expected at least one wind point, found an empty schedule");
        }
        s.wind.clear();
        for (std::size_t i = 0; i < value.size(); ++i) {
            const std::string path = index("wind", i);
            const json& p = object(value[i], path);
            requireKeys(p, path, {"time", "speed", "direction", "change", "record"});
            core::WindPoint point;
            const bool measured = s.spectrum == core::SpectrumModel::Measured;
            for (const char* required : {"time", "speed"}) {
                if (!p.contains(required) && !(measured && std::string(required) == "speed")) {
                    throw ScenarioError(m_source, join(path, required),
                                        "missing (expected a number)");
                }
            }
            point.time = number(p["time"], join(path, "time"));
            if (p.contains("speed")) {
                point.speed = number(p["speed"], join(path, "speed"));
            }
            if (p.contains("record")) {
                if (!measured) {
                    throw ScenarioError(m_source, join(path, "record"),
                                        "expected no record (the spectrum is not measured)");
                }
                point.record = string(p["record"], join(path, "record"));
            }
            if (p.contains("direction")) {
                point.directionDeg = number(p["direction"], join(path, "direction"));
            }
            if (p.contains("change")) {
                point.change = named(p["change"], join(path, "change"), R"("step", "ramp")",
                                     core::parseWindChange);
            }
            s.wind.push_back(point);
        }
    }

    void readTransition(const json& value, core::Scenario& s) const {
        object(value, "transition");
        requireKeys(value, "transition", {"mode", "rate", "speedup"});
        if (value.contains("mode")) {
            s.transition.mode =
                named(value["mode"], "transition.mode", R"("paper", "synchronized", "relaxation")",
                      core::parseTransitionMode);
        }
        if (value.contains("rate")) {
            s.transition.rate = number(value["rate"], "transition.rate");
        }
        if (value.contains("speedup")) {
            s.transition.speedup = number(value["speedup"], "transition.speedup");
        }
    }

    void readGrid(const json& value, core::Scenario& s) const {
        object(value, "grid");
        requireKeys(value, "grid", {"cells", "levels", "spacing"});
        if (value.contains("cells")) {
            s.grid.cells = clampInt(integer(value["cells"], "grid.cells"));
        }
        if (value.contains("levels")) {
            s.grid.levels = clampInt(integer(value["levels"], "grid.levels"));
        }
        if (value.contains("spacing")) {
            s.grid.spacing = number(value["spacing"], "grid.spacing");
        }
    }

    void readViewpoint(const json& value, core::Scenario& s) const {
        object(value, "viewpoint");
        requireKeys(value, "viewpoint", {"start", "path"});
        if (value.contains("start")) {
            const json& start = value["start"];
            if (!start.is_array() || start.size() != 2) {
                fail("viewpoint.start", "an array [x, z] of two numbers (m)", start);
            }
            s.viewpoint.startX = number(start[0], "viewpoint.start[0]");
            s.viewpoint.startZ = number(start[1], "viewpoint.start[1]");
        }
        if (value.contains("path")) {
            const json& path = value["path"];
            if (!path.is_array()) {
                fail("viewpoint.path", "an array of {time, x, z}", path);
            }
            for (std::size_t i = 0; i < path.size(); ++i) {
                const std::string at = index("viewpoint.path", i);
                const json& k = object(path[i], at);
                requireKeys(k, at, {"time", "x", "z"});
                core::ViewpointKey key;
                for (const char* required : {"time", "x", "z"}) {
                    if (!k.contains(required)) {
                        throw ScenarioError(m_source, join(at, required),
                                            "missing (expected a number)");
                    }
                }
                key.time = number(k["time"], join(at, "time"));
                key.x = number(k["x"], join(at, "x"));
                key.z = number(k["z"], join(at, "z"));
                s.viewpoint.path.push_back(key);
            }
        }
    }

    void readOutput(const json& value, core::Scenario& s) const {
        object(value, "output");
        requireKeys(value, "output", {"arrays", "fps", "duration", "compression"});
        if (value.contains("arrays")) {
            const json& arrays = value["arrays"];
            if (!arrays.is_array()) {
                fail("output.arrays", "an array of array names", arrays);
            }
            s.output.arrays.clear();
            for (std::size_t i = 0; i < arrays.size(); ++i) {
                s.output.arrays.push_back(string(arrays[i], index("output.arrays", i)));
            }
        }
        if (value.contains("fps")) {
            s.output.fps = number(value["fps"], "output.fps");
        }
        if (value.contains("duration")) {
            s.output.duration = number(value["duration"], "output.duration");
        }
        if (value.contains("compression")) {
            s.output.compression = named(value["compression"], "output.compression",
                                         R"("zlib", "lz4", "none")", core::parseCompression);
        }
    }

    /// Integers beyond int's range become values validate() rejects, with the true value lost
    /// only in the unlikely case of more than 2^31.
    static int clampInt(long long value) {
        if (value > 1000000000LL) {
            return 1000000000;
        }
        if (value < -1000000000LL) {
            return -1000000000;
        }
        return static_cast<int>(value);
    }

    std::string m_source;
};

/// nlohmann's message without its "[json.exception.x.n] " prefix.
std::string withoutPrefix(const std::string& what) {
    const std::size_t cut = what.find("] ");
    return cut == std::string::npos ? what : what.substr(cut + 2);
}

} // namespace

ScenarioError::ScenarioError(const std::string& source, const std::string& keyPath,
                             const std::string& message)
    : std::runtime_error(composeMessage(source, keyPath, message)), m_source(source),
      m_keyPath(keyPath) {}

Scenario parseScenarioText(const std::string& text, const std::string& sourceName) {
    bool isNul = false;
    const std::size_t bad = firstBadByte(text, isNul);
    if (bad != std::string::npos) {
        throw ScenarioError(sourceName, "",
                            std::string("expected UTF-8 JSON text, found ") +
                                (isNul ? "binary data (a NUL byte)" : "invalid UTF-8") +
                                " at byte " + std::to_string(bad));
    }
    // JSON allows repeated keys and keeps the last; in a scenario a repeat is a mistake.
    std::vector<std::set<std::string>> keys;
    std::string duplicate;
    const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
        if (event == json::parse_event_t::object_start) {
            keys.emplace_back();
        } else if (event == json::parse_event_t::object_end && !keys.empty()) {
            keys.pop_back();
        } else if (event == json::parse_event_t::key && !keys.empty() &&
                   !keys.back().insert(parsed.get<std::string>()).second && duplicate.empty()) {
            duplicate = parsed.get<std::string>();
        }
        return true;
    };
    json root;
    try {
        root = json::parse(text, callback);
    } catch (const json::parse_error& error) {
        throw ScenarioError(sourceName, "",
                            "expected JSON, found a " + withoutPrefix(error.what()));
    } catch (const json::exception& error) {
        throw ScenarioError(sourceName, "",
                            "expected JSON with finite numbers, found a " +
                                withoutPrefix(error.what()));
    }
    if (!duplicate.empty()) {
        throw ScenarioError(sourceName, duplicate,
                            "expected each key once per object, found it repeated");
    }
    return Reader(sourceName).read(root);
}

Scenario loadScenarioFile(const std::string& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) {
        throw ScenarioError(path, "", "expected a scenario file, found no such file");
    }
    if (std::filesystem::is_directory(status)) {
        throw ScenarioError(path, "", "expected a scenario file, found a directory");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw ScenarioError(path, "",
                            std::string("cannot open the file (") + std::strerror(errno) + ")");
    }
    // Read at most one byte past the cap, so /dev/zero or a huge file cannot exhaust memory.
    std::string content(kMaxScenarioBytes + 1, '\0');
    in.read(content.data(), static_cast<std::streamsize>(content.size()));
    if (in.bad()) {
        throw ScenarioError(path, "", "cannot read the file");
    }
    content.resize(static_cast<std::size_t>(in.gcount()));
    if (content.size() > kMaxScenarioBytes) {
        throw ScenarioError(path, "",
                            "expected a scenario file of at most 16 MiB, found a larger one");
    }
    return parseScenarioText(content, path);
}

std::string scenarioToJson(const core::Scenario& s) {
    s.validate();
    json wind = json::array();
    for (const core::WindPoint& p : s.wind) {
        wind.push_back({{"time", p.time},
                        {"speed", p.speed},
                        {"direction", p.directionDeg},
                        {"change", core::toString(p.change)}});
        if (s.spectrum == core::SpectrumModel::Measured) {
            wind.back()["record"] = p.record;
        }
    }
    json path = json::array();
    for (const core::ViewpointKey& k : s.viewpoint.path) {
        path.push_back({{"time", k.time}, {"x", k.x}, {"z", k.z}});
    }
    json root;
    root["description"] = s.description;
    root["seed"] = s.seed;
    root["gravity"] = s.gravity;
    root["spectrum"] = {{"model", core::toString(s.spectrum)}, {"fetch", s.fetch}};
    if (s.spectrum == core::SpectrumModel::Measured) {
        root["spectrum"]["file"] = s.measured.file;
    }
    root["spectrum"]["frequencies"] = core::toString(s.frequencies);
    root["spreading"] = {{"model", core::toString(s.spreading.model)},
                         {"directions", s.directions},
                         {"s", s.spreading.s}};
    root["depth"] = std::isinf(s.depth) ? json(nullptr) : json(s.depth);
    root["wind"] = wind;
    root["transition"] = {{"mode", core::toString(s.transition.mode)},
                          {"rate", s.transition.rate},
                          {"speedup", s.transition.speedup}};
    root["grid"] = {
        {"cells", s.grid.cells}, {"levels", s.grid.levels}, {"spacing", s.grid.spacing}};
    root["viewpoint"] = {{"start", {s.viewpoint.startX, s.viewpoint.startZ}}, {"path", path}};
    root["output"] = {{"arrays", s.output.arrays},
                      {"fps", s.output.fps},
                      {"duration", s.output.duration},
                      {"compression", core::toString(s.output.compression)}};
    return root.dump(2) + "\n";
}

} // namespace seastate::app
