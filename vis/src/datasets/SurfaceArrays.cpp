// Names of the surface point arrays and parsing of the --arrays selection.
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/session/Scenario.h>
#include <seastate/vis/datasets/SurfaceArrays.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace seastate::vis {
namespace {

// The flags in the order of core's array names (core::kOutputArrayNames), which they take.
constexpr std::array<SurfaceArray, 6> kFlags{
    kArrayDisplacement, kArrayHeight,  kArrayHorizontalDisplacement,
    kArrayJacobian,     kArrayNormals, kArrayRestPosition};
static_assert(kFlags.size() == core::kOutputArrayNames.size());

struct NamedFlag {
    SurfaceArray flag;
    const char* name;
};

constexpr std::array<NamedFlag, kFlags.size()> namedFlags() {
    std::array<NamedFlag, kFlags.size()> named{};
    for (std::size_t i = 0; i < kFlags.size(); ++i) {
        named[i] = NamedFlag{kFlags[i], core::kOutputArrayNames[i]};
    }
    return named;
}
constexpr auto kNames = namedFlags();

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::string trim(const std::string& text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos) {
        return {};
    }
    return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

} // namespace

std::string surfaceArrayName(SurfaceArray array) {
    for (const auto& [flag, name] : kNames) {
        if (flag == array) {
            return name;
        }
    }
    throw std::invalid_argument("surface array: not a single array flag (" +
                                std::to_string(static_cast<unsigned>(array)) + ")");
}

std::vector<std::string> surfaceArrayNames(unsigned arrays) {
    std::vector<std::string> names;
    for (const auto& [flag, name] : kNames) {
        if ((arrays & flag) != 0U) {
            names.emplace_back(name);
        }
    }
    return names;
}

unsigned parseSurfaceArrays(const std::string& list) {
    unsigned arrays = 0;
    std::istringstream in(list);
    std::string entry;
    bool any = false;
    while (std::getline(in, entry, ',')) {
        const std::string key = lower(trim(entry));
        if (key.empty()) {
            continue;
        }
        any = true;
        if (key == "all") {
            arrays |= kAllSurfaceArrays;
            continue;
        }
        if (key == "none") {
            continue;
        }
        const auto match = std::find_if(kNames.begin(), kNames.end(),
                                        [&](const auto& item) { return lower(item.name) == key; });
        if (match == kNames.end()) {
            std::string known;
            for (const auto& item : kNames) {
                known += std::string(known.empty() ? "" : ", ") + item.name;
            }
            throw std::invalid_argument("arrays: unknown array '" + trim(entry) +
                                        "' (known: " + known + ", all, none)");
        }
        arrays |= match->flag;
    }
    if (!any) {
        throw std::invalid_argument("arrays: empty list (give array names, 'all' or 'none')");
    }
    return arrays;
}

unsigned evaluatorFieldsFor(unsigned arrays) {
    unsigned fields = core::kDisplacement;
    if ((arrays & kArrayNormals) != 0U) {
        fields |= core::kNormals;
    }
    if ((arrays & kArrayJacobian) != 0U) {
        fields |= core::kJacobian;
    }
    return fields;
}

} // namespace seastate::vis
