// Measured spectra: bin checks, directional distributions and the tabulated Spectrum.
#include "common/Validate.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/spectra/Spreading.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

namespace seastate::core {
namespace {

/// cos-2s parameter of a circular spread sigma (rad): r1 = s / (s + 1) and sigma^2 = 2 (1 - r1)
/// (Kuik et al. 1988) give s = 2 / sigma^2 - 1.
double cos2sParameter(double spread) {
    return 2.0 / (spread * spread) - 1.0;
}

std::string binName(std::size_t i) {
    return "measured spectrum bin " + std::to_string(i + 1);
}

} // namespace

double MeasuredBin::directionDensity(double theta) const {
    switch (directional) {
    case BinDirectional::Fourier:
        return (0.5 + r1 * std::cos(theta - alpha1) + r2 * std::cos(2.0 * (theta - alpha2))) / kPi;
    case BinDirectional::MeanSpread:
        return Cos2sSpreading(cos2sParameter(spread)).density(theta - alpha1);
    case BinDirectional::None:
        break;
    }
    throw std::logic_error("a bin without directional data has no direction density");
}

bool MaximumEntropyDistribution::realisable() const {
    // Positive definite Toeplitz matrix [[1, c1*, c2*], [c1, 1, c1*], [c2, c1, 1]]: |c1| < 1 and
    // the prediction error 1 - phi1 c1* - phi2 c2* > 0.
    const std::complex<double> c1(a1, b1), c2(a2, b2);
    const double d = 1.0 - std::norm(c1);
    if (!(d > 1e-12)) {
        return false;
    }
    const std::complex<double> phi1 = (c1 - c2 * std::conj(c1)) / d;
    const std::complex<double> phi2 = c2 - c1 * phi1;
    return (1.0 - phi1 * std::conj(c1) - phi2 * std::conj(c2)).real() > 1e-12;
}

double MaximumEntropyDistribution::density(double theta) const {
    const std::complex<double> c1(a1, b1), c2(a2, b2);
    const std::complex<double> phi1 = (c1 - c2 * std::conj(c1)) / (1.0 - std::norm(c1));
    const std::complex<double> phi2 = c2 - c1 * phi1;
    const double numerator = (1.0 - phi1 * std::conj(c1) - phi2 * std::conj(c2)).real();
    const std::complex<double> e1 = std::polar(1.0, -theta);
    const double denominator = std::norm(1.0 - phi1 * e1 - phi2 * e1 * e1);
    return numerator / (kTwoPi * denominator);
}

MaximumEntropyDistribution MeasuredBin::mem() const {
    if (directional != BinDirectional::Fourier) {
        throw std::logic_error("only a bin of Fourier coefficients has a maximum entropy estimate");
    }
    return {r1 * std::cos(alpha1), r1 * std::sin(alpha1), r2 * std::cos(2.0 * alpha2),
            r2 * std::sin(2.0 * alpha2)};
}

double MeasuredBin::estimatedDensity(double theta, DirectionEstimator estimator) const {
    if (directional == BinDirectional::Fourier && estimator == DirectionEstimator::MaximumEntropy) {
        const MaximumEntropyDistribution m = mem();
        if (m.realisable()) {
            return m.density(theta);
        }
    }
    return std::max(directionDensity(theta), 0.0);
}

void MeasuredBin::firstMoment(double& a1, double& b1) const {
    double r = 0.0;
    switch (directional) {
    case BinDirectional::Fourier:
        r = r1;
        break;
    case BinDirectional::MeanSpread: {
        const double s = cos2sParameter(spread);
        r = s / (s + 1.0);
        break;
    }
    case BinDirectional::None:
        throw std::logic_error("a bin without directional data has no first moment");
    }
    a1 = r * std::cos(alpha1);
    b1 = r * std::sin(alpha1);
}

void MeasuredSpectrum::validate() const {
    if (bins.empty()) {
        throw std::invalid_argument("measured spectrum must have at least one frequency bin");
    }
    for (std::size_t i = 0; i < bins.size(); ++i) {
        const MeasuredBin& b = bins[i];
        const std::string name = binName(i);
        detail::requireIn(name + " frequency (rad/s)", b.w, limits::kMeasuredFrequency);
        detail::requireNonNegative(name + " lower edge (rad/s)", b.wLow);
        detail::requireInRange(
            name + " upper edge (rad/s)", b.wHigh, 0.0, 2.0 * limits::kMeasuredFrequency.hi,
            "in (0, " + limits::bound(2.0 * limits::kMeasuredFrequency.hi) + "]");
        if (!(b.wLow <= b.w && b.w <= b.wHigh && b.wLow < b.wHigh)) {
            throw std::invalid_argument(name + ": edges must satisfy w_low <= w <= w_high and " +
                                        "w_low < w_high (got " + detail::formatValue(b.wLow) +
                                        ", " + detail::formatValue(b.w) + ", " +
                                        detail::formatValue(b.wHigh) + ")");
        }
        if (i > 0 && !(b.w > bins[i - 1].w && b.wLow >= bins[i - 1].wHigh * (1.0 - 1e-12))) {
            throw std::invalid_argument(name + ": frequencies must increase and bins must not " +
                                        "overlap");
        }
        detail::requireIn(name + " density (m^2 s/rad)", b.density, limits::kMeasuredDensity);
        if (b.directional == BinDirectional::Fourier) {
            detail::requireFinite(name + " alpha1 (rad)", b.alpha1);
            detail::requireFinite(name + " alpha2 (rad)", b.alpha2);
            detail::requireInRange(name + " r1", b.r1, 0.0, 1.0, "in [0, 1]");
            detail::requireInRange(name + " r2", b.r2, 0.0, 1.0, "in [0, 1]");
        } else if (b.directional == BinDirectional::MeanSpread) {
            detail::requireFinite(name + " mean direction (rad)", b.alpha1);
            // sigma -> sqrt(2) is isotropic (s -> 0); cos-2s needs s in (0, 1000].
            detail::requireInRange(name + " spread (rad)", b.spread, std::sqrt(2.0 / 1001.0),
                                   std::sqrt(2.0) * (1.0 - 1e-9), "in [0.045, 1.414) rad");
        }
    }
}

double MeasuredSpectrum::variance() const {
    double sum = 0.0;
    for (const MeasuredBin& b : bins) {
        sum += b.variance();
    }
    return sum;
}

bool MeasuredSpectrum::directional() const {
    for (const MeasuredBin& b : bins) {
        if (b.density > 0.0 && b.directional == BinDirectional::None) {
            return false;
        }
    }
    return !bins.empty();
}

double MeasuredSpectrum::meanDirection() const {
    double a = 0.0;
    double b = 0.0;
    for (const MeasuredBin& bin : bins) {
        if (bin.directional == BinDirectional::None || bin.density <= 0.0) {
            continue;
        }
        double a1 = 0.0;
        double b1 = 0.0;
        bin.firstMoment(a1, b1);
        a += bin.variance() * a1;
        b += bin.variance() * b1;
    }
    if (a == 0.0 && b == 0.0) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    return wrapAngle(std::atan2(b, a));
}

// ---- TabulatedSpectrum ----------------------------------------------------------------------

TabulatedSpectrum::TabulatedSpectrum(MeasuredSpectrum record, double gravity)
    : Spectrum(0.0, gravity), m_record(std::move(record)) {
    m_record.validate();
}

double TabulatedSpectrum::density(double w) const {
    for (const MeasuredBin& b : m_record.bins) {
        if (w >= b.wLow && w < b.wHigh) {
            return b.density;
        }
    }
    return 0.0;
}

double TabulatedSpectrum::peakFrequency() const {
    double best = 0.0;
    double peak = std::numeric_limits<double>::infinity();
    for (const MeasuredBin& b : m_record.bins) {
        if (b.density > best) {
            best = b.density;
            peak = b.w;
        }
    }
    return peak;
}

double TabulatedSpectrum::moment(int n) const {
    if (n < 0 || n > 2) {
        throw std::invalid_argument("spectral moment order must be 0, 1 or 2 (got " +
                                    std::to_string(n) + ")");
    }
    double sum = 0.0;
    for (const MeasuredBin& b : m_record.bins) {
        sum += std::pow(b.w, n) * b.variance();
    }
    return sum;
}

double TabulatedSpectrum::bandVariance(double wLo, double wHi) const {
    if (!(wLo <= wHi)) {
        throw std::invalid_argument("bandVariance: wLo must not exceed wHi");
    }
    double sum = 0.0;
    for (const MeasuredBin& b : m_record.bins) {
        const double lo = std::max(wLo, b.wLow);
        const double hi = std::min(wHi, b.wHigh);
        if (hi > lo) {
            sum += b.density * (hi - lo);
        }
    }
    return sum;
}

} // namespace seastate::core
