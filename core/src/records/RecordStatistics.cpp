// Statistics of an elevation record (see RecordStatistics.h).
#include "common/Validate.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/records/RecordStatistics.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/FFT>
#include <vector>

namespace seastate::core {
namespace {

using Complex = std::complex<double>;

/// The discrete Fourier transform of `a` in place: forward X_k = sum_n x_n e^{-2 pi i k n / N}, or
/// inverse with the 1/N factor (Eigen's FFT module, its kissfft backend).
void fft(std::vector<Complex>& a, bool inverse) {
    Eigen::FFT<double> transform;
    std::vector<Complex> out(a.size());
    if (inverse) {
        transform.inv(out, a);
    } else {
        transform.fwd(out, a);
    }
    a.swap(out);
}

bool powerOfTwo(int n) {
    return n > 0 && (n & (n - 1)) == 0;
}

std::vector<Exceedance> exceedances(const std::vector<double>& values, double reference) {
    std::vector<Exceedance> out;
    for (double level : {0.5, 1.0, 1.5, 2.0}) {
        Exceedance e;
        e.level = level;
        e.rayleigh = std::exp(-2.0 * level * level);
        const auto above = std::count_if(values.begin(), values.end(),
                                         [&](double v) { return v > level * reference; });
        e.observed =
            values.empty() ? 0.0 : static_cast<double>(above) / static_cast<double>(values.size());
        out.push_back(e);
    }
    return out;
}

/// Checks the record and sets samples, duration and dt. Throws std::invalid_argument.
void checkRecord(const std::vector<double>& t, const std::vector<double>& eta,
                 RecordStatistics& s) {
    const std::size_t n = eta.size();
    if (t.size() != n) {
        throw std::invalid_argument("record: t and eta must have the same length (got " +
                                    std::to_string(t.size()) + " and " + std::to_string(n) + ")");
    }
    if (n < 64) {
        throw std::invalid_argument("record: at least 64 samples are needed (got " +
                                    std::to_string(n) + ")");
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(t[i]) || !std::isfinite(eta[i])) {
            throw std::invalid_argument("record: sample " + std::to_string(i + 1) +
                                        " is not a finite number");
        }
    }
    s.samples = static_cast<int>(n);
    s.duration = t.back() - t.front();
    s.dt = s.duration / static_cast<double>(n - 1);
    if (!(s.dt > 0.0)) {
        throw std::invalid_argument("record: times must increase");
    }
    for (std::size_t i = 1; i < n; ++i) {
        if (std::abs((t[i] - t[i - 1]) - s.dt) > 1e-6 * s.dt) {
            throw std::invalid_argument(
                "record: times must be evenly spaced (sample " + std::to_string(i + 1) + " is " +
                detail::formatValue(t[i] - t[i - 1]) + " s after the " +
                "previous one, the mean step is " + detail::formatValue(s.dt) + " s)");
        }
    }
}

/// The Welch segment length: the one asked for, or about a quarter of the record (a power of two
/// in [16, 65536]). Throws std::invalid_argument for a segment that is not a power of two in
/// [16, 65536] or is longer than the record of n samples.
int welchSegment(int asked, std::size_t n) {
    int segment = asked;
    if (segment == 0) {
        segment = 16;
        while (segment * 2 <= static_cast<int>(n / 4) && segment < 65536) {
            segment *= 2;
        }
    }
    if (!powerOfTwo(segment) || segment < 16 || segment > 65536 || segment > static_cast<int>(n)) {
        throw std::invalid_argument("record: the Welch segment must be a power of two in [16, "
                                    "65536] and at most the record length (got " +
                                    std::to_string(segment) + ")");
    }
    return segment;
}

/// Sets mean, sigma and hs; returns the record with its mean removed.
std::vector<double> removeMean(const std::vector<double>& eta, RecordStatistics& s) {
    const std::size_t n = eta.size();
    double sum = 0.0;
    for (double v : eta) {
        sum += v;
    }
    s.mean = sum / static_cast<double>(n);
    std::vector<double> x(n);
    double sq = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = eta[i] - s.mean;
        sq += x[i] * x[i];
    }
    s.sigma = std::sqrt(sq / static_cast<double>(n));
    s.hs = 4.0 * s.sigma;
    return x;
}

/// Welch (1967): Hann-windowed segments of `segment` samples, 50 % overlap, averaged
/// periodograms. Sets frequency, density, hm0, tp and tm02.
void welchSpectrum(const std::vector<double>& x, int segment, RecordStatistics& s) {
    const std::size_t n = x.size();
    const auto m = static_cast<std::size_t>(segment);
    std::vector<double> window(m);
    double windowPower = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
        window[i] =
            0.5 * (1.0 - std::cos(kTwoPi * static_cast<double>(i) / static_cast<double>(m)));
        windowPower += window[i] * window[i];
    }
    const double fs = 1.0 / s.dt;
    std::vector<double> psd(m / 2 + 1, 0.0);
    int segments = 0;
    std::vector<Complex> buffer(m);
    for (std::size_t start = 0; start + m <= n; start += m / 2) {
        for (std::size_t i = 0; i < m; ++i) {
            buffer[i] = x[start + i] * window[i];
        }
        fft(buffer, false);
        for (std::size_t k = 0; k <= m / 2; ++k) {
            const double one = (k == 0 || k == m / 2) ? 1.0 : 2.0; // one-sided
            psd[k] += one * std::norm(buffer[k]) / (fs * windowPower);
        }
        ++segments;
    }
    const double df = fs / static_cast<double>(m);
    s.df = df;
    s.segment = segment;
    s.segments = segments;
    // Equivalent degrees of freedom (Percival and Walden 1993, eq. 292b): 2 K / (1 + 2 sum over
    // lags j of (1 - j / K) rho(j)^2), rho(j) the window's correlation with itself shifted by j
    // half-segments (only j = 1 overlaps at 50 %).
    double rho = 0.0;
    for (std::size_t i = 0; i + m / 2 < m; ++i) {
        rho += window[i] * window[i + m / 2];
    }
    rho /= windowPower;
    const double count = segments;
    s.dof = 2.0 * count / (1.0 + 2.0 * (1.0 - 1.0 / count) * rho * rho);
    const double tail = (1.0 - limits::kSpectrumConfidence) / 2.0;
    const double lowFactor = s.dof / chiSquareQuantile(1.0 - tail, s.dof);
    const double highFactor = s.dof / chiSquareQuantile(tail, s.dof);
    double m0 = 0.0;
    double m2 = 0.0;
    double best = -1.0;
    std::size_t peakBin = 0;
    for (std::size_t k = 0; k <= m / 2; ++k) {
        psd[k] /= segments;
        const double f = static_cast<double>(k) * df;
        s.frequency.push_back(f);
        s.density.push_back(psd[k]);
        s.densityLow.push_back(lowFactor * psd[k]);
        s.densityHigh.push_back(highFactor * psd[k]);
        m0 += psd[k] * df;
        m2 += f * f * psd[k] * df;
        if (k > 0 && psd[k] > best) {
            best = psd[k];
            s.tp = 1.0 / f;
            peakBin = k;
        }
    }
    s.tpResolved = peakBin >= 3 && s.duration >= limits::kResolvedRecordPeakPeriods * s.tp;
    s.hm0 = 4.0 * std::sqrt(m0);
    s.tm02 = m2 > 0.0 ? std::sqrt(m0 / m2) : 0.0;
}

/// Height statistics of the waves (m): hmax, hThird, hrms, crestMax and the exceedances.
void waveHeights(const std::vector<double>& heights, const std::vector<double>& crests,
                 RecordStatistics& s) {
    s.waves = static_cast<int>(heights.size());
    if (!heights.empty()) {
        std::vector<double> sorted = heights;
        std::sort(sorted.begin(), sorted.end(), std::greater<>());
        s.hmax = sorted.front();
        const std::size_t third = std::max<std::size_t>(1, sorted.size() / 3);
        double top = 0.0;
        double squares = 0.0;
        for (std::size_t i = 0; i < sorted.size(); ++i) {
            top += i < third ? sorted[i] : 0.0;
            squares += sorted[i] * sorted[i];
        }
        s.hThird = top / static_cast<double>(third);
        s.hrms = std::sqrt(squares / static_cast<double>(sorted.size()));
        s.crestMax = *std::max_element(crests.begin(), crests.end());
        s.waveHeights = sorted;
        s.crestHeights = crests;
        std::sort(s.crestHeights.begin(), s.crestHeights.end(), std::greater<>());
    }
    s.heights = exceedances(heights, s.hs);
    s.crests = exceedances(crests, 0.5 * s.hs);
}

/// Zero up-crossing waves of the mean-free record x at times t: tz and the height statistics.
void zeroCrossingWaves(const std::vector<double>& t, const std::vector<double>& x,
                       RecordStatistics& s) {
    std::vector<double> crossings;
    std::vector<std::size_t> crossingIndex;
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        if (x[i] < 0.0 && x[i + 1] >= 0.0) {
            const double f = -x[i] / (x[i + 1] - x[i]);
            crossings.push_back(t[i] + f * s.dt);
            crossingIndex.push_back(i + 1);
        }
    }
    std::vector<double> heights;
    std::vector<double> crests;
    for (std::size_t c = 0; c + 1 < crossingIndex.size(); ++c) {
        double hi = x[crossingIndex[c]];
        double lo = hi;
        for (std::size_t i = crossingIndex[c]; i < crossingIndex[c + 1]; ++i) {
            hi = std::max(hi, x[i]);
            lo = std::min(lo, x[i]);
        }
        heights.push_back(hi - lo);
        crests.push_back(hi);
    }
    if (crossings.size() >= 2) {
        s.tz = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    }
    waveHeights(heights, crests, s);
}

/// Repetition: the correlation of the record with itself L samples later over their overlap,
/// r(L) = sum x_i x_(i+L) / sqrt(sum x_i^2 sum x_(i+L)^2) (i < n - L; the products from a
/// zero-padded FFT, the sums of squares from prefix sums; at most 1 by Cauchy-Schwarz), its maximum
/// over lags from the minimum to half the record. Needs sigma > 0.
void repetition(const std::vector<double>& x, double minimumRepeatLag, RecordStatistics& s) {
    const std::size_t n = x.size();
    std::size_t size = 1;
    while (size < 2 * n) {
        size <<= 1U;
    }
    std::vector<Complex> spectrum(size, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        spectrum[i] = x[i];
    }
    fft(spectrum, false);
    for (Complex& c : spectrum) {
        c = std::norm(c);
    }
    fft(spectrum, true);
    const double minimumLag = minimumRepeatLag > 0.0 ? minimumRepeatLag : 20.0 * s.tz;
    const auto first = static_cast<std::size_t>(std::ceil(minimumLag / s.dt));
    std::vector<double> squares(n + 1, 0.0); // squares[i] = sum of x_j^2 for j < i
    for (std::size_t i = 0; i < n; ++i) {
        squares[i + 1] = squares[i] + x[i] * x[i];
    }
    for (std::size_t lag = std::max<std::size_t>(first, 1); lag <= n / 2; ++lag) {
        const double head = squares[n - lag];
        const double tail = squares[n] - squares[lag];
        if (!(head > 0.0 && tail > 0.0)) {
            continue;
        }
        const double r = std::min(1.0, spectrum[lag].real() / std::sqrt(head * tail));
        if (r > s.repeatCorrelation) {
            s.repeatCorrelation = r;
            s.repeatLag = static_cast<double>(lag) * s.dt;
        }
    }
}

/// The regularised lower incomplete gamma function P(a, x) (Numerical Recipes, 2nd ed., 6.2):
/// its series below x = a + 1, Lentz's continued fraction for Q = 1 - P above.
double lowerGammaRatio(double a, double x) {
    if (x <= 0.0) {
        return 0.0;
    }
    const double logPrefactor = a * std::log(x) - x - std::lgamma(a);
    if (x < a + 1.0) {
        double term = 1.0 / a;
        double sum = term;
        for (int n = 1; n < 10000 && std::abs(term) > 1e-17 * std::abs(sum); ++n) {
            term *= x / (a + n);
            sum += term;
        }
        return sum * std::exp(logPrefactor);
    }
    constexpr double kTiny = 1e-300;
    double b = x + 1.0 - a;
    double c = 1.0 / kTiny;
    double d = 1.0 / b;
    double h = d;
    for (int i = 1; i < 10000; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        d = std::abs(d) < kTiny ? kTiny : d;
        c = b + an / c;
        c = std::abs(c) < kTiny ? kTiny : c;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < 1e-16) {
            break;
        }
    }
    return 1.0 - std::exp(logPrefactor) * h;
}

} // namespace

double chiSquareQuantile(double p, double nu) {
    if (!(p > 0.0 && p < 1.0) || !(nu > 0.0) || !std::isfinite(nu)) {
        throw std::invalid_argument("chi-square quantile: p must be in (0, 1) and nu > 0 (got p " +
                                    detail::formatValue(p) + ", nu " + detail::formatValue(nu) +
                                    ")");
    }
    double lo = 0.0;
    double hi = nu + 10.0 * std::sqrt(2.0 * nu) + 100.0;
    while (lowerGammaRatio(nu / 2.0, hi / 2.0) < p) {
        hi *= 2.0;
    }
    for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (lowerGammaRatio(nu / 2.0, mid / 2.0) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

RecordStatistics analyseRecord(const std::vector<double>& t, const std::vector<double>& eta,
                               const RecordOptions& options) {
    RecordStatistics s;
    checkRecord(t, eta, s);
    const int segment = welchSegment(options.segment, eta.size());
    const std::vector<double> x = removeMean(eta, s);
    welchSpectrum(x, segment, s);
    zeroCrossingWaves(t, x, s);
    if (s.sigma > 0.0) { // a flat record has no correlation to speak of
        repetition(x, options.minimumRepeatLag, s);
    }
    return s;
}

} // namespace seastate::core
