// Validation of steady sea parameters.
#include "Validate.h"

#include <seastate/core/Limits.h>
#include <seastate/core/MeasuredSpectrum.h>
#include <seastate/core/SeaParams.h>

#include <stdexcept>
#include <string>

namespace seastate::core {

void SeaParams::validate() const {
    detail::requireInRange("wind speed (m/s)", windSpeed, 0.0, 100.0, "in [0, 100]");
    detail::requireFinite("wind direction (rad)", direction);
    detail::requireInRange("gravity (m/s^2)", gravity, 1e-6, 100.0, "in (0, 100]");
    if (depth != kDeepWater) {
        detail::requireInRange("depth (m)", depth, limits::kMinDepth, limits::kMaxDepth,
                               "in [0.01, 1e5] (or infinite for deep water)");
    }
    if (directions < 1 || directions > 1024) {
        throw std::invalid_argument("directions must be in [1, 1024] (got " +
                                    std::to_string(directions) + ")");
    }
    if (spectrum == SpectrumModel::Tma && std::isinf(depth)) {
        throw std::invalid_argument("the TMA spectrum needs a finite depth (m)");
    }
    if (spectrum == SpectrumModel::Jonswap || spectrum == SpectrumModel::Tma) {
        detail::requireInRange("fetch (m)", fetch, 1.0, 1e8, "in [1, 1e8]");
    }
    if (spectrum == SpectrumModel::Measured) {
        if (!measured) {
            throw std::invalid_argument("the measured spectrum model needs a measured record");
        }
        measured->validate();
        if (static_cast<long long>(measured->bins.size()) * 2 * directions > 1000000) {
            throw std::invalid_argument("measured bins x 2 directions must be at most 1000000");
        }
    }
    if (spreading.model == SpreadingModel::Cos2s) {
        detail::requireInRange("cos-2s parameter s", spreading.s, 1e-9, 1000.0, "in (0, 1000]");
    }
    if (band) {
        // Re-derive the band from its edges: this checks edges, step and count together.
        const FrequencyBand checked = FrequencyBand::fromEdges(band->wMin, band->wMax, band->dw);
        if (checked.count != band->count) {
            throw std::invalid_argument("band count must equal (w_max - w_min) / dw");
        }
        if (static_cast<long long>(band->count) * directions > 1000000) {
            throw std::invalid_argument(
                "frequencies x directions must be at most 1000000 (got " +
                std::to_string(static_cast<long long>(band->count) * directions) + ")");
        }
    }
}

} // namespace seastate::core
