// Validation of steady sea parameters.
#include "common/Validate.h"

#include <seastate/core/common/Limits.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/spectra/SeaParams.h>

#include <stdexcept>
#include <string>

namespace seastate::core {

void SeaParams::validate() const {
    detail::requireIn("wind speed (m/s)", windSpeed, limits::kWindSpeed);
    detail::requireFinite("wind direction (rad)", direction);
    detail::requireIn("gravity (m/s^2)", gravity, limits::kGravity);
    if (depth != kDeepWater) {
        detail::requireIn("depth (m)", depth, limits::kDepth, " (or infinite for deep water)");
    }
    detail::requireIn("directions", directions, limits::kDirections);
    if (spectrum == SpectrumModel::Tma && depth == kDeepWater) {
        throw std::invalid_argument("the TMA spectrum needs a finite depth (m)");
    }
    if (spectrum == SpectrumModel::Jonswap || spectrum == SpectrumModel::Tma) {
        detail::requireIn("fetch (m)", fetch, limits::kFetch);
    }
    if (spectrum == SpectrumModel::Measured) {
        if (!measured) {
            throw std::invalid_argument("the measured spectrum model needs a measured record");
        }
        measured->validate();
        if (static_cast<long long>(measured->bins.size()) * 2 * directions >
            limits::kMaxSeaComponents) {
            throw std::invalid_argument("measured bins x 2 directions must be at most " +
                                        std::to_string(limits::kMaxSeaComponents));
        }
    }
    if (frequencies == FrequencySampling::Periodic) {
        detail::requireIn("frequency period (s)", repeatPeriod, limits::kRepeatPeriod);
    }
    if (spreading.model == SpreadingModel::Cos2s) {
        detail::requireIn("cos-2s parameter s", spreading.s, limits::kSpreadingS);
    }
    if (band) {
        // Re-derive the band from its edges: this checks edges, step and count together.
        const FrequencyBand checked = FrequencyBand::fromEdges(band->wMin, band->wMax, band->dw);
        if (checked.count != band->count) {
            throw std::invalid_argument("band count must equal (w_max - w_min) / dw");
        }
        if (static_cast<long long>(band->count) * directions > limits::kMaxSeaComponents) {
            throw std::invalid_argument(
                "frequencies x directions must be at most " +
                std::to_string(limits::kMaxSeaComponents) + " (got " +
                std::to_string(static_cast<long long>(band->count) * directions) + ")");
        }
    }
}

} // namespace seastate::core
