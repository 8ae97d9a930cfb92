// Measured (tabulated) directional wave spectra: one record of a buoy or of a table, as uneven
// frequency bins each with its density and its directional distribution, and the Spectrum that
// reads it. Parsing the files' text lives in SpectrumText.h; reading files is the application's.
#pragma once

#include <seastate/core/common/Names.h>
#include <seastate/core/spectra/Spectrum.h>

#include <array>
#include <string>
#include <vector>

namespace seastate::core {

/// How one bin's energy spreads over directions.
enum class BinDirectional {
    None,       ///< no directional data: the sea's spreading model around the sea's direction
    Fourier,    ///< first two Fourier coefficients (Longuet-Higgins et al. 1963), as NDBC publishes
    MeanSpread, ///< a mean direction and a circular spread (Kuik et al. 1988), as cos-2s
};

/// How a bin's directional distribution is estimated from its four Fourier coefficients
/// (r1, alpha1, r2, alpha2: a1, b1, a2, b2).
enum class DirectionEstimator {
    /// Lygre and Krogstad (1986)'s maximum entropy estimate: non-negative, and its first two
    /// Fourier coefficients are the bin's (where the four are realisable by any distribution).
    MaximumEntropy,
    /// The Fourier series truncated after the second harmonic (Longuet-Higgins et al. 1963),
    /// negative lobes clipped at 0 and the rest renormalised (broader than the data say).
    Fourier,
};

template <>
struct NameTable<DirectionEstimator> {
    static constexpr const char* kWhat = "direction estimator";
    static constexpr std::array<NamedValue<DirectionEstimator>, 2> kTable{{
        {DirectionEstimator::MaximumEntropy, "mem", "maximum entropy (Lygre and Krogstad 1986)"},
        {DirectionEstimator::Fourier, "fourier", "truncated Fourier series, clipped at 0"},
    }};
};

/// The maximum entropy directional distribution (Lygre and Krogstad 1986) of the circular
/// Fourier coefficients c1 = a1 + i b1 = r1 exp(i alpha1), c2 = a2 + i b2 = r2 exp(2 i alpha2):
///   phi1 = (c1 - c2 conj(c1)) / (1 - |c1|^2),  phi2 = c2 - c1 phi1,
///   D(theta) = (1 / 2 pi) (1 - phi1 conj(c1) - phi2 conj(c2)) /
///              |1 - phi1 exp(-i theta) - phi2 exp(-2 i theta)|^2   (1/rad).
/// Defined when the coefficients are realisable (the Toeplitz matrix of 1, c1, c2 is positive
/// definite: |c1| < 1 and a positive numerator); memRealisable says whether they are.
struct MaximumEntropyDistribution {
    double a1 = 0.0, b1 = 0.0, a2 = 0.0, b2 = 0.0;
    bool realisable() const;
    double density(double theta) const;
};

/// One frequency bin of a measured spectrum. Directions are SeaState's: the direction the waves
/// travel toward, from +x toward +z (rad); docs/measured-spectra.md gives the compass mapping.
struct MeasuredBin {
    double w = 0.0;       ///< the bin's frequency as tabulated (rad/s), > 0
    double wLow = 0.0;    ///< lower edge (rad/s)
    double wHigh = 0.0;   ///< upper edge (rad/s); wLow <= w <= wHigh
    double density = 0.0; ///< S(w) (m^2 s/rad), >= 0, constant over the bin
    BinDirectional directional = BinDirectional::None;
    double alpha1 = 0.0; ///< Fourier: mean direction alpha1; MeanSpread: the mean (rad)
    double alpha2 = 0.0; ///< Fourier: principal direction alpha2 (rad)
    double r1 = 0.0;     ///< Fourier: first normalised coefficient, in [0, 1]
    double r2 = 0.0;     ///< Fourier: second normalised coefficient, in [0, 1]
    double spread = 0.0; ///< MeanSpread: circular spread sigma (rad), in (0, sqrt(2))

    /// Width wHigh - wLow (rad/s).
    double dw() const { return wHigh - wLow; }
    /// Variance carried by the bin, S dw (m^2).
    double variance() const { return density * dw(); }
    /// The directional distribution D(theta) (1/rad) at absolute direction theta (rad), before
    /// clipping: Fourier (NDBC's estimate, Longuet-Higgins et al. 1963)
    ///   D = (1/pi) [1/2 + r1 cos(theta - alpha1) + r2 cos(2 (theta - alpha2))],
    /// which integrates to 1 over 2 pi and may be negative; MeanSpread: cos-2s around alpha1
    /// with s = 2 / sigma^2 - 1 (so that its circular spread sqrt(2 (1 - r1)) equals sigma).
    /// Not defined for None (throws std::logic_error).
    double directionDensity(double theta) const;
    /// The distribution the sea uses, per `estimator`: for Fourier bins the maximum entropy
    /// estimate of their four coefficients (the clipped series where those are not realisable:
    /// see mem()), or the truncated series clipped at 0 (not renormalised here); MeanSpread
    /// bins are cos-2s either way. Not defined for None (throws std::logic_error).
    double estimatedDensity(double theta, DirectionEstimator estimator) const;
    /// The maximum entropy distribution of a Fourier bin's coefficients.
    MaximumEntropyDistribution mem() const;
    /// First circular moment (a1, b1) = integral of D(theta) (cos, sin)(theta) dtheta of the
    /// unclipped distribution: r1 (cos, sin)(alpha1) for Fourier, s/(s+1) (cos, sin) for
    /// MeanSpread. Not defined for None (throws std::logic_error).
    void firstMoment(double& a1, double& b1) const;
};

/// One record: where and when it was measured, and its bins in increasing frequency.
struct MeasuredSpectrum {
    std::string source; ///< file name (for messages and output)
    std::string time;   ///< record time "YYYY-MM-DD hh:mm" (UTC); empty for a plain table
    std::vector<MeasuredBin> bins;

    /// Throws std::invalid_argument unless there is at least one bin, frequencies increase,
    /// edges are ordered and do not overlap, densities are finite and >= 0, coefficients are in
    /// [0, 1] and spreads in (0, sqrt(2)) rad.
    void validate() const;
    /// Total variance m0 = sum S dw over the bins (m^2).
    double variance() const;
    /// Whether every bin with energy carries its own directions (Fourier or MeanSpread).
    bool directional() const;
    /// Energy-weighted mean direction atan2(sum S dw b1, sum S dw a1) of the directional bins
    /// (rad, in [-pi, pi)), Kuik et al. (1988)'s mean direction of the whole record. NaN when no
    /// directional bin carries energy.
    double meanDirection() const;
};

/// A measured record as a Spectrum: S(w) piecewise constant over its bins (0 outside them).
/// Moments are the file's own sums over its bins, m_n = sum w_i^n S_i dw_i, so that Hs = 4
/// sqrt(m0) is the record's Hs computed from its bins (NDBC computes WVHT the same way).
class TabulatedSpectrum final : public Spectrum {
public:
    /// Throws std::invalid_argument when the record does not validate.
    TabulatedSpectrum(MeasuredSpectrum record, double gravity);

    std::string name() const override { return toString(SpectrumModel::Measured); }
    double density(double w) const override;
    /// The tabulated frequency of the bin with the largest density (rad/s); +inf if all are 0.
    double peakFrequency() const override;
    double moment(int n) const override;
    /// Exact integral of the piecewise-constant density over [wLo, wHi] (m^2).
    double bandVariance(double wLo, double wHi) const override;
    const MeasuredSpectrum& record() const { return m_record; }

private:
    MeasuredSpectrum m_record;
};

} // namespace seastate::core
