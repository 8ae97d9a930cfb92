// Everything that defines a steady sea: wind, spectrum, spreading, discretisation, depth, seed.
#pragma once

#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/spectra/Dispersion.h>
#include <seastate/core/spectra/SeaStateTable.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/core/spectra/Spreading.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace seastate::core {

/// Where in its frequency bin a component's frequency lies.
enum class FrequencySampling {
    Centre, ///< the bin centre (seed paper section 3.1; a point's record repeats after 4 pi / dw)
    Random, ///< one seeded uniform draw inside the bin per component (no repetition)
    /// Integer multiples of 2 pi / SeaParams::repeatPeriod inside the bin, a different one per
    /// component (seeded): the sea repeats exactly after the period and no frequency appears
    /// twice, as OpenFAST's WaveMod 7 requires (docs/interop.md).
    Periodic,
};

template <>
struct NameTable<FrequencySampling> {
    static constexpr const char* kWhat = "frequencies";
    static constexpr std::array<NamedValue<FrequencySampling>, 3> kTable{{
        {FrequencySampling::Centre, "centre", "bin centres"},
        {FrequencySampling::Random, "random", "random in each bin"},
        {FrequencySampling::Periodic, "periodic", "own multiple of 2 pi / period in each bin"},
    }};
};

/// Parameters of a steady sea state. Plain values with defaults; validate() checks them.
struct SeaParams {
    double windSpeed = 10.0; ///< wind speed at 19.5 m (m/s), >= 0; 0 is a calm sea
    double direction = 0.0;  ///< direction the wind blows toward, from +x toward +z (rad)
    SpectrumModel spectrum = SpectrumModel::PiersonMoskowitz;
    double fetch = 100.0e3;    ///< JONSWAP fetch (m), > 0
    SpreadingParams spreading; ///< model and cos-2s parameter
    int directions = 16;       ///< number of direction bins m over the half-plane, 1..1024
    double gravity = 9.8;      ///< g (m/s^2), in (0, 100]
    double depth = kDeepWater; ///< water depth (m), > 0 or kDeepWater
    std::uint64_t seed = 1;    ///< seed of the initial phases (and of in-bin frequencies)
    /// Bin centres (default) or a seeded random frequency inside each bin; amplitudes keep the
    /// bin's energy S(w_bin) dw either way (docs/model.md).
    FrequencySampling frequencies = FrequencySampling::Centre;
    /// The period T (s) of FrequencySampling::Periodic: every w is an integer multiple of
    /// 2 pi / T (OpenFAST's WaveTMax). In limits::kRepeatPeriod; ignored by the other samplings.
    double repeatPeriod = 3600.0;
    /// Frequency band override; when empty the sea-state table's band for the wind is used.
    std::optional<FrequencyBand> band;
    /// The record of SpectrumModel::Measured (required then, ignored otherwise). A measured sea
    /// takes its bins from the record instead of the table, and its directions cover the full
    /// circle (2 m bins of pi / m around `direction`); see docs/measured-spectra.md.
    std::shared_ptr<const MeasuredSpectrum> measured = nullptr;
    /// How a measured bin's four Fourier coefficients become its directional distribution:
    /// maximum entropy (default) or the clipped truncated series (docs/measured-spectra.md).
    DirectionEstimator directionEstimator = DirectionEstimator::MaximumEntropy;

    /// Throws std::invalid_argument naming the first parameter that is out of range.
    void validate() const;
    /// Spectrum parameters for this sea.
    SpectrumParams spectrumParams() const {
        return {spectrum, windSpeed, gravity, fetch, measured, depth};
    }
};

} // namespace seastate::core
