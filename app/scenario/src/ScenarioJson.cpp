// Reading and writing scenario JSON with nlohmann::json: every key is checked for being known and
// of the right type here; value ranges are checked once, by core::Scenario::validate().
#include <seastate/app/input/CappedFile.h>
#include <seastate/app/measured/MeasuredFiles.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Quoted.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace seastate::app {
namespace {

using nlohmann::json;

/// Scenario files are a few kilobytes; anything this big is a mistake (docs/limits.md).
constexpr std::size_t kMaxScenarioBytes = 16U << 20U;

/// Caps on the shape of a scenario document (docs/limits.md), checked while it is parsed, so that
/// a file of any shape under kMaxScenarioBytes is read in linear time and bounded memory. A
/// scenario nests 4 deep, has at most 11 keys per object and about 5 values per wind point.
constexpr std::size_t kMaxDepth = 32;
constexpr std::size_t kMaxObjectKeys = 64;
constexpr std::size_t kMaxArrayEntries = core::kMaxWindPoints;
constexpr std::size_t kMaxValues = 500000;

std::string composeMessage(const std::string& source, const std::string& keyPath,
                           const std::string& message) {
    return core::quotePath(source) + ": " + (keyPath.empty() ? std::string() : keyPath + ": ") +
           message;
}

/// `text` as a JSON string literal, cut to 40 bytes (37 and "..."), with control characters
/// escaped, so that it cannot break a one-line message.
std::string quotedText(const std::string& text) {
    if (text.size() <= 40) {
        return json(text).dump(-1, ' ', false, json::error_handler_t::replace);
    }
    std::size_t cut = 37;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0U) == 0x80U) {
        --cut; // do not split a UTF-8 sequence
    }
    const std::string shown =
        json(text.substr(0, cut)).dump(-1, ' ', false, json::error_handler_t::replace);
    return shown.substr(0, shown.size() - 1) + "...\"";
}

/// A key as a key path shows it: plain when it is a short identifier, else quoted and escaped.
std::string pathKey(const std::string& key) {
    bool plain = !key.empty() && key.size() <= 40;
    for (const char c : key) {
        plain = plain && (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-');
    }
    return plain ? key : quotedText(key);
}

/// A short description of a JSON value for "found ..." (strings and numbers are quoted in full
/// up to 40 characters).
std::string describe(const json& value) {
    switch (value.type()) {
    case json::value_t::null:
        return "null";
    case json::value_t::boolean:
        return value.get<bool>() ? "true" : "false";
    case json::value_t::string:
        return "the string " + quotedText(value.get_ref<const std::string&>());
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

/// nlohmann's message without its "[json.exception.x.n] " prefix.
std::string withoutPrefix(const std::string& what) {
    const std::size_t cut = what.find("] ");
    return cut == std::string::npos ? what : what.substr(cut + 2);
}

/// Builds the document through nlohmann's SAX interface, checking the caps above and that no
/// object repeats a key as it goes; errors name the key path. (nlohmann::json::parse with a
/// callback rescans the parent container at every object's end, which is quadratic in an array of
/// objects, and its document of a deep or huge file is unbounded: hence this builder.)
class DocumentBuilder {
public:
    DocumentBuilder(json& root, std::string source) : m_root(root), m_source(std::move(source)) {}

    bool null() { return add(json(nullptr)) != nullptr; }
    bool boolean(bool value) { return add(json(value)) != nullptr; }
    // NOLINTNEXTLINE(readability-identifier-naming): nlohmann's SAX interface
    bool number_integer(json::number_integer_t value) { return add(json(value)) != nullptr; }
    // NOLINTNEXTLINE(readability-identifier-naming): nlohmann's SAX interface
    bool number_unsigned(json::number_unsigned_t value) { return add(json(value)) != nullptr; }
    // NOLINTNEXTLINE(readability-identifier-naming): nlohmann's SAX interface
    bool number_float(json::number_float_t value, const json::string_t& /*text*/) {
        return add(json(value)) != nullptr;
    }
    bool string(json::string_t& value) { return add(json(std::move(value))) != nullptr; }
    bool binary(json::binary_t& value) { return add(json::binary(std::move(value))) != nullptr; }
    // NOLINTNEXTLINE(readability-identifier-naming): nlohmann's SAX interface
    bool start_object(std::size_t /*size*/) { return open(json::object()); }
    // NOLINTNEXTLINE(readability-identifier-naming): nlohmann's SAX interface
    bool start_array(std::size_t /*size*/) { return open(json::array()); }
    // NOLINTNEXTLINE(readability-identifier-naming): nlohmann's SAX interface
    bool end_object() { return close(); }
    // NOLINTNEXTLINE(readability-identifier-naming): nlohmann's SAX interface
    bool end_array() { return close(); }

    bool key(json::string_t& name) {
        Frame& frame = m_frames.back();
        auto& members = frame.value->get_ref<json::object_t&>();
        if (members.size() >= kMaxObjectKeys) {
            fail(m_frames.size(), "expected an object of at most " +
                                      std::to_string(kMaxObjectKeys) + " keys, found more");
        }
        const auto inserted = members.emplace(std::move(name), nullptr);
        frame.key = &inserted.first->first;
        m_slot = &inserted.first->second;
        if (!inserted.second) {
            fail(m_frames.size() + 1, "expected each key once per object, found it repeated");
        }
        return true;
    }

    // NOLINTNEXTLINE(readability-identifier-naming): nlohmann's SAX interface
    bool parse_error(std::size_t /*position*/, const std::string& /*token*/,
                     const json::exception& error) {
        // 1xx: syntax; 406: a number too large for a double.
        throw ScenarioError(m_source, "",
                            (error.id / 100 == 1 ? "expected JSON, found a "
                                                 : "expected JSON with finite numbers, found a ") +
                                core::cutQuotedSpans(withoutPrefix(error.what()), '\''));
    }

private:
    struct Frame {
        json* value = nullptr;            ///< the open array or object
        std::size_t entries = 0;          ///< array entries so far
        const std::string* key = nullptr; ///< object: the key being read
    };

    /// Places a value in the open container (or as the root); returns where it lives.
    json* add(json&& value) {
        if (++m_values > kMaxValues) { // named by the container it would go into
            fail(m_frames.size(), "expected a scenario of at most " + std::to_string(kMaxValues) +
                                      " JSON values, found more");
        }
        if (m_frames.empty()) {
            m_root = std::move(value);
            return &m_root;
        }
        Frame& frame = m_frames.back();
        if (!frame.value->is_array()) {
            *m_slot = std::move(value);
            return m_slot;
        }
        if (++frame.entries > kMaxArrayEntries) {
            fail(m_frames.size(), "expected an array of at most " +
                                      std::to_string(kMaxArrayEntries) + " entries, found more");
        }
        auto& entries = frame.value->get_ref<json::array_t&>();
        entries.push_back(std::move(value));
        return &entries.back();
    }

    bool open(json&& container) {
        json* placed = add(std::move(container)); // first, so the path names its entry
        if (m_frames.size() >= kMaxDepth) {
            fail(m_frames.size() + 1, "expected JSON nested at most " + std::to_string(kMaxDepth) +
                                          " levels deep, found deeper nesting");
        }
        m_frames.push_back({placed, 0, nullptr});
        return true;
    }

    bool close() {
        m_frames.pop_back();
        return true;
    }

    /// The key path of the first `depth` levels: the open containers' current entries.
    std::string path(std::size_t depth) const {
        std::string out;
        for (std::size_t i = 0; i + 1 < depth && i < m_frames.size(); ++i) {
            const Frame& frame = m_frames[i];
            if (frame.value->is_array()) {
                out += "[" + std::to_string(frame.entries == 0 ? 0 : frame.entries - 1) + "]";
            } else if (frame.key != nullptr) {
                out += (out.empty() ? "" : ".") + pathKey(*frame.key);
            }
        }
        return out;
    }

    [[noreturn]] void fail(std::size_t depth, const std::string& message) const {
        throw ScenarioError(m_source, path(depth), message);
    }

    json& m_root;
    std::string m_source;
    std::vector<Frame> m_frames;
    json* m_slot = nullptr; ///< where the value of the object key just read goes
    std::size_t m_values = 0;
};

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

    /// The value of enum E named by the string at path; an unknown name is a ScenarioError that
    /// lists E's names.
    template <typename E>
    E named(const json& value, const std::string& path) const {
        const std::string name = string(value, path);
        try {
            return core::parseName<E>(name);
        } catch (const std::invalid_argument&) {
            fail(path, "one of " + core::joinedNames<E>("\""), value);
        }
    }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? pathKey(key) : path + "." + pathKey(key);
    }
    static std::string index(const std::string& path, std::size_t i) {
        return path + "[" + std::to_string(i) + "]";
    }

    core::Scenario read(const json& root) const {
        object(root, "");
        requireKeys(root, "",
                    {"description", "seed", "gravity", "spectrum", "spreading", "depth", "wind",
                     "transition", "grid", "viewpoint", "output", "edits"});
        core::Scenario s;
        if (root.contains("description")) {
            s.description = string(root["description"], "description");
        }
        if (root.contains("seed")) {
            const json& seed = root["seed"];
            // JSON integers >= 0 parse as unsigned, except -0, which is 0 too.
            const bool minusZero = seed.is_number_integer() && seed.get<std::int64_t>() == 0;
            if (!seed.is_number_unsigned() && !minusZero) {
                fail("seed", "an integer in [0, 18446744073709551615]", seed);
            }
            s.sea.seed = minusZero ? 0 : seed.get<std::uint64_t>();
        }
        if (root.contains("gravity")) {
            s.sea.gravity = number(root["gravity"], "gravity");
        }
        if (root.contains("spectrum")) {
            readSpectrum(root["spectrum"], s);
        }
        if (root.contains("spreading")) {
            readSpreading(root["spreading"], s);
        }
        if (root.contains("depth") && !root["depth"].is_null()) {
            s.sea.depth = number(root["depth"], "depth");
        }
        if (!root.contains("wind")) {
            throw ScenarioError(m_source, "wind",
                                "missing (expected a wind schedule: an array of "
                                "{time, speed, direction})");
        }
        readWind(root["wind"], s);
        if (s.sea.spectrum == core::SpectrumModel::Measured) {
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
        if (root.contains("edits")) {
            readEdits(root["edits"], s);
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
        requireKeys(
            value, "spectrum",
            {"model", "fetch", "file", "frequencies", "frequency_period", "estimator", "edges"});
        if (value.contains("model")) {
            s.sea.spectrum = named<core::SpectrumModel>(value["model"], "spectrum.model");
        }
        if (value.contains("fetch")) {
            s.sea.fetch = number(value["fetch"], "spectrum.fetch");
        }
        if (value.contains("file")) {
            s.measured.file = string(value["file"], "spectrum.file");
        }
        if (value.contains("frequencies")) {
            s.sea.frequencies =
                named<core::FrequencySampling>(value["frequencies"], "spectrum.frequencies");
        }
        if (value.contains("frequency_period")) {
            s.sea.repeatPeriod = number(value["frequency_period"], "spectrum.frequency_period");
        }
        if (value.contains("estimator")) {
            s.sea.directionEstimator =
                named<core::DirectionEstimator>(value["estimator"], "spectrum.estimator");
        }
        if (value.contains("edges")) {
            s.measured.edges = named<core::BinEdges>(value["edges"], "spectrum.edges");
        }
        if (s.sea.spectrum == core::SpectrumModel::Measured && s.measured.file.empty()) {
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
        s.measured.textBytes = source->textBytes();
        for (std::size_t i = 0; i < s.wind.size(); ++i) {
            core::WindPoint& point = s.wind[i];
            std::shared_ptr<const core::MeasuredSpectrum> record;
            try {
                record = source->record(point.record, s.measured.edges);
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
            s.sea.spreading.model = named<core::SpreadingModel>(value["model"], "spreading.model");
        }
        if (value.contains("directions")) {
            s.sea.directions = clampInt(integer(value["directions"], "spreading.directions"));
        }
        if (value.contains("s")) {
            s.sea.spreading.s = number(value["s"], "spreading.s");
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
            const bool measured = s.sea.spectrum == core::SpectrumModel::Measured;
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
                point.change = named<core::WindChange>(p["change"], join(path, "change"));
            }
            s.wind.push_back(point);
        }
    }

    void readTransition(const json& value, core::Scenario& s) const {
        object(value, "transition");
        requireKeys(value, "transition", {"mode", "rate", "speedup"});
        if (value.contains("mode")) {
            s.transition.mode = named<core::TransitionMode>(value["mode"], "transition.mode");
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

    /// The entries of edits.<kind>: objects with every one of `fields`, each a number, given to
    /// `take` in order.
    template <typename Take>
    void readEditList(const json& value, const char* kind,
                      std::initializer_list<const char*> fields, Take take) const {
        const std::string path = std::string("edits.") + kind;
        if (!value.is_array()) {
            fail(path, "an array of edits", value);
        }
        for (std::size_t i = 0; i < value.size(); ++i) {
            const std::string at = index(path, i);
            const json& e = object(value[i], at);
            requireKeys(e, at, fields);
            std::vector<double> numbers;
            for (const char* field : fields) {
                if (!e.contains(field)) {
                    throw ScenarioError(m_source, join(at, field), "missing (expected a number)");
                }
                numbers.push_back(number(e[field], join(at, field)));
            }
            take(numbers);
        }
    }

    /// The user's timed edits (docs/scenarios.md): winds set and viewpoints moved by hand.
    void readEdits(const json& value, core::Scenario& s) const {
        object(value, "edits");
        requireKeys(value, "edits", {"wind", "viewpoint"});
        if (value.contains("wind")) {
            readEditList(value["wind"], "wind", {"time", "speed", "direction"},
                         [&](const std::vector<double>& n) {
                             s.edits.wind.push_back({n[0], n[1], core::degToRad(n[2])});
                         });
        }
        if (value.contains("viewpoint")) {
            readEditList(value["viewpoint"], "viewpoint", {"time", "x", "z"},
                         [&](const std::vector<double>& n) {
                             s.edits.viewpoint.push_back({n[0], n[1], n[2]});
                         });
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
            s.output.compression =
                named<core::Compression>(value["compression"], "output.compression");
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

} // namespace

ScenarioError::ScenarioError(const std::string& source, const std::string& keyPath,
                             const std::string& message)
    : std::runtime_error(composeMessage(source, keyPath, message)), m_source(source),
      m_keyPath(keyPath) {}

Scenario parseScenarioText(const std::string& text, const std::string& sourceName) {
    bool isNul = false;
    const std::size_t bad = core::firstBadByte(text, isNul);
    if (bad != std::string::npos) {
        throw ScenarioError(sourceName, "",
                            std::string("expected UTF-8 JSON text, found ") +
                                (isNul ? "binary data (a NUL byte)" : "invalid UTF-8") +
                                " at byte " + std::to_string(bad));
    }
    // JSON allows repeated keys and keeps the last; in a scenario a repeat is a mistake, which the
    // builder reports with the other shape errors.
    json root;
    DocumentBuilder builder(root, sourceName);
    json::sax_parse(text, &builder);
    return Reader(sourceName).read(root);
}

namespace {

/// The whole content of a regular file of at most kMaxScenarioBytes (readCappedFile).
std::string readScenarioBytes(const std::string& path) {
    try {
        return readCappedFile(path, kMaxScenarioBytes);
    } catch (const CappedFileError& error) {
        switch (error.problem()) {
        case FileProblem::Missing:
            throw ScenarioError(path, "", "expected a scenario file, found no such file");
        case FileProblem::LinkLoop:
            throw ScenarioError(path, "",
                                "expected a scenario file, found too many levels of symbolic "
                                "links (a symbolic link loop)");
        case FileProblem::Unopenable:
            throw ScenarioError(path, "", "cannot open the file (" + error.reason() + ")");
        case FileProblem::Directory:
        case FileProblem::Special:
            throw ScenarioError(path, "", "expected a scenario file, found " + error.kind());
        case FileProblem::TooLarge:
            throw ScenarioError(path, "",
                                "expected a scenario file of at most 16 MiB, found a larger one");
        case FileProblem::Unreadable:
            break;
        }
        throw ScenarioError(path, "", "cannot read the file (" + error.reason() + ")");
    }
}

/// The direction (deg) whose degToRad is `direction` (rad) exactly, when one lies within a few
/// ulps of radToDeg(direction): so a saved session's edits read back to the same bits.
double exactDegrees(double direction) {
    const double deg = core::radToDeg(direction);
    double up = deg;
    double down = deg;
    for (int step = 0; step < 8; ++step) {
        if (core::degToRad(up) == direction) {
            return up;
        }
        if (core::degToRad(down) == direction) {
            return down;
        }
        up = std::nextafter(up, std::numeric_limits<double>::infinity());
        down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    }
    return deg;
}

json editsJson(const core::SessionEdits& edits) {
    json wind = json::array();
    for (const core::WindEdit& e : edits.wind) {
        wind.push_back(
            {{"time", e.time}, {"speed", e.speed}, {"direction", exactDegrees(e.direction)}});
    }
    json viewpoint = json::array();
    for (const core::ViewpointEdit& e : edits.viewpoint) {
        viewpoint.push_back({{"time", e.time}, {"x", e.x}, {"z", e.z}});
    }
    return {{"wind", wind}, {"viewpoint", viewpoint}};
}

} // namespace

Scenario measuredScenario(const std::string& file, const std::string& record) {
    const std::string absolute = std::filesystem::absolute(file).lexically_normal().string();
    const json text = {
        {"description",
         "Measured spectrum " + absolute +
             (record.empty() ? std::string(", first record") : ", record " + record)},
        {"spectrum",
         {{"model", core::toString(core::SpectrumModel::Measured)}, {"file", absolute}}},
        {"wind", json::array({{{"time", 0}, {"record", record}}})}};
    return parseScenarioText(text.dump(), file);
}

Scenario loadScenarioFile(const std::string& path) {
    return parseScenarioText(readScenarioBytes(path), path);
}

std::string scenarioToJson(const core::Scenario& s) {
    s.validate();
    json wind = json::array();
    for (const core::WindPoint& p : s.wind) {
        wind.push_back({{"time", p.time},
                        {"speed", p.speed},
                        {"direction", p.directionDeg},
                        {"change", core::toString(p.change)}});
        if (s.sea.spectrum == core::SpectrumModel::Measured) {
            wind.back()["record"] = p.record;
        }
    }
    json path = json::array();
    for (const core::ViewpointKey& k : s.viewpoint.path) {
        path.push_back({{"time", k.time}, {"x", k.x}, {"z", k.z}});
    }
    json root;
    root["description"] = s.description;
    root["seed"] = s.sea.seed;
    root["gravity"] = s.sea.gravity;
    root["spectrum"] = {{"model", core::toString(s.sea.spectrum)}, {"fetch", s.sea.fetch}};
    if (s.sea.spectrum == core::SpectrumModel::Measured) {
        root["spectrum"]["file"] = s.measured.file;
        root["spectrum"]["estimator"] = core::toString(s.sea.directionEstimator);
        root["spectrum"]["edges"] = core::toString(s.measured.edges);
    }
    root["spectrum"]["frequencies"] = core::toString(s.sea.frequencies);
    if (s.sea.frequencies == core::FrequencySampling::Periodic) {
        root["spectrum"]["frequency_period"] = s.sea.repeatPeriod;
    }
    root["spreading"] = {{"model", core::toString(s.sea.spreading.model)},
                         {"directions", s.sea.directions},
                         {"s", s.sea.spreading.s}};
    root["depth"] = s.sea.depth == core::kDeepWater ? json(nullptr) : json(s.sea.depth);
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
    if (!s.edits.empty()) {
        root["edits"] = editsJson(s.edits);
    }
    return root.dump(2) + "\n";
}

} // namespace seastate::app
