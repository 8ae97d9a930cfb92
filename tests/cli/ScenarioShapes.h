// Scenario texts of the shapes that cost a JSON reader the most (docs/limits.md): the longest
// valid schedules, and files just under the 16 MiB size cap that are flat, deep, wide or long.
// Shared by the scenario-shape regression test and bench_scenario_parse.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace seastate::test {

/// Just under the scenario file size cap (16 MiB).
inline constexpr std::size_t kShapeBytes = (std::size_t{16} << 20U) - 64;

struct ScenarioShape {
    const char* name;
    bool valid; ///< whether seastate accepts it (else it is refused with exit status 2)
};

/// Every shape, by name; makeShape(name) gives its text.
inline std::vector<ScenarioShape> scenarioShapes() {
    return {
        {"longest-wind-schedule", true},   // 50000 points with every key
        {"longest-wind-and-path", true},   // 50000 wind points and 50000 viewpoint keys
        {"long-description", true},        // one string of almost 16 MiB
        {"wind-16mib", false},             // 650000 valid wind points
        {"path-16mib", false},             // 515000 viewpoint keys
        {"empty-objects", false},          // [{},{},...]
        {"numbers", false},                // [1,1,1,...]
        {"nested-arrays-in-array", false}, // [[[[]]]],[[[[]]]],...
        {"deep-arrays", false},            // [[[[... 16 MiB deep
        {"deep-objects", false},           // {"a":{"a":...
        {"many-keys", false},              // one object of 1.4 million keys
        {"many-keys-nested", false},       // the same inside a wind point
        {"many-members", false},           // objects of 64 keys until 500000 values
        {"many-strings", false},           // short strings until 500000 values
        {"long-key", false},               // a key of almost 16 MiB
    };
}

namespace detail {

/// head + item(0) + "," + item(1) ... + tail, with as many items as fit in kShapeBytes (or
/// `count`, when smaller).
template <typename Item>
std::string fill(const std::string& head, Item item, const std::string& tail,
                 std::size_t count = static_cast<std::size_t>(-1)) {
    std::string text = head;
    for (std::size_t i = 0; i < count; ++i) {
        const std::string next = (i == 0 ? "" : ",") + item(i);
        if (text.size() + next.size() + tail.size() > kShapeBytes) {
            break;
        }
        text += next;
    }
    return text + tail;
}

inline std::string windPoint(std::size_t i) {
    return R"({"time":)" + std::to_string(i) + R"(,"speed":)" + std::to_string(8 + i % 7) +
           R"(,"direction":)" + std::to_string(i % 360) + R"(,"change":")" +
           (i == 0 ? "step" : "ramp") + "\"}";
}

inline std::string pathKey(std::size_t i) {
    return R"({"time":)" + std::to_string(i + 1) + R"(,"x":)" + std::to_string(i) + R"(,"z":0})";
}

} // namespace detail

/// The text of the shape `name` (one of scenarioShapes()); empty for an unknown name.
inline std::string makeShape(const std::string& name) {
    using detail::fill;
    const std::string oneWind = R"("wind":[{"time":0,"speed":8}])";
    const auto constant = [](const char* text) {
        return [text](std::size_t) { return std::string(text); };
    };
    if (name == "longest-wind-schedule") {
        return fill(R"({"wind":[)", detail::windPoint, "]}", 50000);
    }
    if (name == "longest-wind-and-path") {
        return fill(R"({"wind":[)", detail::windPoint, "],", 50000) +
               fill(R"("viewpoint":{"path":[)", detail::pathKey, "]}}", 50000);
    }
    if (name == "long-description") {
        return R"({"description":")" + std::string(kShapeBytes - 64, 'x') + "\"," + oneWind + "}";
    }
    if (name == "wind-16mib") {
        return fill(
            R"({"wind":[)",
            [](std::size_t i) { return R"({"time":)" + std::to_string(i) + R"(,"speed":8})"; },
            "]}");
    }
    if (name == "path-16mib") {
        return fill("{" + oneWind + R"(,"viewpoint":{"path":[)", detail::pathKey, "]}}");
    }
    if (name == "empty-objects") {
        return fill(R"({"wind":[)", constant("{}"), "]}");
    }
    if (name == "numbers") {
        return fill(R"({"wind":[)", constant("1"), "]}");
    }
    if (name == "nested-arrays-in-array") {
        return fill(R"({"wind":[)", constant("[[[[]]]]"), "]}");
    }
    if (name == "deep-arrays") {
        return std::string(kShapeBytes, '[');
    }
    if (name == "deep-objects") {
        std::string text;
        text.reserve(kShapeBytes);
        while (text.size() + 5 <= kShapeBytes) {
            text += R"({"a":)";
        }
        return text;
    }
    if (name == "many-keys") {
        return fill(
            "{", [](std::size_t i) { return "\"k" + std::to_string(i) + "\":0"; }, "}");
    }
    if (name == "many-keys-nested") {
        return fill(R"({"wind":[{"time":0,"speed":8,)",
                    [](std::size_t i) { return "\"x" + std::to_string(i) + "\":1"; }, "}]}");
    }
    if (name == "many-members") {
        std::string object = "{";
        for (int k = 0; k < 64; ++k) {
            object += (k == 0 ? "\"k" : ",\"k") + std::to_string(k) + "\":{}";
        }
        object += "}";
        return fill(
            "{" + oneWind + R"(,"zz":[)",
            [&](std::size_t) {
                return "[" + fill(
                                 "", [&](std::size_t) { return object; }, "]", 7800);
            },
            "]}", 3);
    }
    if (name == "many-strings") {
        return fill(
            "{" + oneWind + R"(,"zz":[)",
            [&](std::size_t) { return fill("[", constant(R"("abcdefghijklmnop")"), "]", 40000); },
            "]}", 20);
    }
    if (name == "long-key") {
        return "{\"" + std::string(kShapeBytes - 64, 'k') + "\":1," + oneWind + "}";
    }
    return "";
}

} // namespace seastate::test
