// Pierson-Moskowitz and JONSWAP spectra (see Spectrum.h for the formulas and sources).
#include "common/Validate.h"

#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/spectra/Quadrature.h>
#include <seastate/core/spectra/Spectrum.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace seastate::core {

Spectrum::Spectrum(double windSpeed, double gravity) : m_windSpeed(windSpeed), m_gravity(gravity) {
    detail::requireNonNegative("wind speed (m/s)", windSpeed);
    detail::requireIn("gravity (m/s^2)", gravity, limits::kGravity);
}

double Spectrum::bandVariance(double wLo, double wHi) const {
    if (!(wLo <= wHi)) {
        throw std::invalid_argument("bandVariance: wLo must not exceed wHi");
    }
    return integrate([this](double w) { return density(w); }, wLo, wHi, 1e-12);
}

namespace {
void requireMomentOrder(int n) {
    if (n < 0 || n > 2) {
        throw std::invalid_argument("spectral moment order must be 0, 1 or 2 (got " +
                                    std::to_string(n) + ")");
    }
}
} // namespace

// ---- Pierson-Moskowitz --------------------------------------------------------------------

PiersonMoskowitz::PiersonMoskowitz(const PiersonMoskowitzParams& params)
    : Spectrum(params.windSpeed, params.gravity), m_params(params) {
    detail::requirePositive("Pierson-Moskowitz alpha", params.alpha);
    detail::requirePositive("Pierson-Moskowitz beta", params.beta);
    if (params.windSpeed > 0.0) {
        m_b = params.beta * std::pow(params.gravity / params.windSpeed, 4);
    }
}

double PiersonMoskowitz::density(double w) const {
    if (w <= 0.0 || m_params.windSpeed == 0.0) {
        return 0.0;
    }
    const double g = m_params.gravity;
    return m_params.alpha * g * g / std::pow(w, 5) * std::exp(-m_b / std::pow(w, 4));
}

double PiersonMoskowitz::peakFrequency() const {
    if (m_params.windSpeed == 0.0) {
        return std::numeric_limits<double>::infinity();
    }
    return std::pow(0.8 * m_params.beta, 0.25) * m_params.gravity / m_params.windSpeed;
}

double PiersonMoskowitz::moment(int n) const {
    requireMomentOrder(n);
    if (m_params.windSpeed == 0.0) {
        return 0.0;
    }
    // Substituting x = B / w^4 turns integral w^(n-5) exp(-B / w^4) dw into
    // Gamma((4 - n)/4) / (4 B^((4 - n)/4)).
    const double g = m_params.gravity;
    const double order = (4.0 - n) / 4.0;
    return m_params.alpha * g * g * std::tgamma(order) / (4.0 * std::pow(m_b, order));
}

double PiersonMoskowitz::bandVariance(double wLo, double wHi) const {
    if (!(wLo <= wHi)) {
        throw std::invalid_argument("bandVariance: wLo must not exceed wHi");
    }
    if (m_params.windSpeed == 0.0 || wHi <= 0.0) {
        return 0.0;
    }
    // d/dw exp(-B / w^4) = 4 B w^-5 exp(-B / w^4), so the antiderivative of S is
    // alpha g^2 / (4 B) exp(-B / w^4).
    const double g = m_params.gravity;
    const auto primitive = [this](double w) {
        return w <= 0.0 ? 0.0 : std::exp(-m_b / std::pow(w, 4));
    };
    return m_params.alpha * g * g / (4.0 * m_b) * (primitive(wHi) - primitive(wLo));
}

// ---- JONSWAP --------------------------------------------------------------------------------

Jonswap::Jonswap(const JonswapParams& params)
    : Spectrum(params.windSpeed, params.gravity), m_params(params),
      m_peak(std::numeric_limits<double>::infinity()) {
    detail::requireIn("JONSWAP fetch (m)", params.fetch, limits::kFetch);
    detail::requireInRange("JONSWAP gamma", params.gamma, 1.0, 20.0, "in [1, 20]");
    detail::requireInRange("JONSWAP sigma below the peak", params.sigmaLow, 1e-3, 1.0,
                           "in [0.001, 1]");
    detail::requireInRange("JONSWAP sigma above the peak", params.sigmaHigh, 1e-3, 1.0,
                           "in [0.001, 1]");
    m_effectiveFetch = params.fetch;
    if (params.windSpeed > 0.0) {
        const double g = params.gravity;
        const double u = params.windSpeed;
        const double fetch = std::min(params.fetch, fullyDevelopedFetch(params) * u * u / g);
        m_effectiveFetch = fetch;
        m_alpha = 0.076 * std::pow(u * u / (fetch * g), 0.22);
        m_peak = 22.0 * std::cbrt(g * g / (u * fetch));
    }
}

double Jonswap::fullyDevelopedFetch(const JonswapParams& params) {
    // Pierson-Moskowitz's constants (PiersonMoskowitzParams defaults).
    const double alphaPm = 8.1e-3;
    const double betaPm = 0.74;
    // The peaks meet: 22 (g / U) X^(-1/3) = (4 beta / 5)^(1/4) g / U.
    const double peakFetch = std::pow(22.0, 3) / std::pow(0.8 * betaPm, 0.75);
    // m0 = alpha g^2 w_p^-4 I with I = integral of x^-5 exp(-5/4 x^-4) gamma^r(x) dx (x = w / w_p),
    // so m0 g^2 / U^4 = 0.076 I 22^-4 X^(4/3 - 0.22); PM's is alpha_PM / (4 beta_PM).
    const auto shape = [&params](double x) {
        const double sigma = x <= 1.0 ? params.sigmaLow : params.sigmaHigh;
        const double r = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
        return std::pow(x, -5.0) * std::exp(-1.25 * std::pow(x, -4.0)) * std::pow(params.gamma, r);
    };
    const double tail = std::pow(40.0, -4.0) / 4.0; // beyond x = 40 the shape is x^-5
    const double shapeIntegral = integrate(shape, 0.25, 40.0, 1e-12) + tail;
    const double energyFetch =
        std::pow(alphaPm / (4.0 * betaPm) * std::pow(22.0, 4) / (0.076 * shapeIntegral),
                 1.0 / (4.0 / 3.0 - 0.22));
    return std::min(peakFetch, energyFetch);
}

double Jonswap::density(double w) const {
    if (w <= 0.0 || m_params.windSpeed == 0.0) {
        return 0.0;
    }
    const double g = m_params.gravity;
    const double sigma = w <= m_peak ? m_params.sigmaLow : m_params.sigmaHigh;
    const double r = std::exp(-std::pow(w - m_peak, 2) / (2.0 * sigma * sigma * m_peak * m_peak));
    return m_alpha * g * g / std::pow(w, 5) * std::exp(-1.25 * std::pow(m_peak / w, 4)) *
           std::pow(m_params.gamma, r);
}

double Jonswap::peakFrequency() const {
    return m_peak;
}

double Jonswap::moment(int n) const {
    requireMomentOrder(n);
    if (m_params.windSpeed == 0.0) {
        return 0.0;
    }
    // Below w_p / 4 the factor exp(-1.25 (w_p/w)^4) is below e^-320: nothing to integrate.
    // Above 40 w_p the peak factor is 1 to double precision and exp(-1.25 (w_p/w)^4) differs
    // from 1 by < 5e-7, so the tail is alpha g^2 W^(n-4) / (4 - n) times that factor.
    const double lo = 0.25 * m_peak;
    const double hi = 40.0 * m_peak;
    const double body =
        integrate([this, n](double w) { return std::pow(w, n) * density(w); }, lo, hi, 1e-13);
    const double g = m_params.gravity;
    const double tail = m_alpha * g * g * std::pow(hi, n - 4) / (4.0 - n) *
                        std::exp(-1.25 * std::pow(m_peak / hi, 4));
    return body + tail;
}

// ---- TMA ------------------------------------------------------------------------------------

Tma::Tma(const JonswapParams& params, double depth)
    : Spectrum(params.windSpeed, params.gravity), m_jonswap(params), m_depth(depth),
      m_peak(std::numeric_limits<double>::infinity()) {
    detail::requirePositive("TMA depth (m)", depth);
    const double wp = m_jonswap.peakFrequency();
    if (std::isfinite(wp)) {
        // Golden-section search for the maximum on [0.5 w_p, 1.5 w_p]: S is unimodal there.
        const double r = 0.5 * (std::sqrt(5.0) - 1.0);
        double a = 0.5 * wp;
        double b = 1.5 * wp;
        double c = b - r * (b - a);
        double d = a + r * (b - a);
        for (int i = 0; i < 200 && b - a > 1e-12 * wp; ++i) {
            if (density(c) > density(d)) {
                b = d;
            } else {
                a = c;
            }
            c = b - r * (b - a);
            d = a + r * (b - a);
        }
        m_peak = 0.5 * (a + b);
    }
}

double Tma::depthFactor(double w) const {
    const double wh = w * std::sqrt(m_depth / gravity());
    if (wh <= 1.0) {
        return 0.5 * wh * wh;
    }
    if (wh < 2.0) {
        return 1.0 - 0.5 * (2.0 - wh) * (2.0 - wh);
    }
    return 1.0;
}

double Tma::exactDepthFactor(double w) const {
    if (!(w > 0.0)) {
        return 0.0;
    }
    const double kh = waveNumber(w, gravity(), m_depth) * m_depth;
    if (kh > 20.0) {
        return 1.0; // deep water to 1e-16
    }
    const double t = std::tanh(kh);
    return t * t / (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
}

double Tma::density(double w) const {
    return m_jonswap.density(w) * depthFactor(w);
}

double Tma::peakFrequency() const {
    return m_peak;
}

double Tma::moment(int n) const {
    requireMomentOrder(n);
    if (!std::isfinite(m_peak)) {
        return 0.0;
    }
    // As for JONSWAP; above w_h = 2 the factor is 1, so the tail formula holds from there on.
    const double wp = m_jonswap.peakFrequency();
    const double lo = 0.25 * wp;
    const double hi = std::max(40.0 * wp, 2.0 * 2.0 * std::sqrt(gravity() / m_depth));
    const double body =
        integrate([this, n](double w) { return std::pow(w, n) * density(w); }, lo, hi, 1e-13);
    const double g = gravity();
    const double tail = m_jonswap.alpha() * g * g * std::pow(hi, n - 4) / (4.0 - n) *
                        std::exp(-1.25 * std::pow(wp / hi, 4));
    return body + tail;
}

// ---- factory --------------------------------------------------------------------------------

std::unique_ptr<Spectrum> makeSpectrum(const SpectrumParams& params) {
    switch (params.model) {
    case SpectrumModel::PiersonMoskowitz:
        return std::make_unique<PiersonMoskowitz>(
            PiersonMoskowitzParams{params.windSpeed, params.gravity, 8.1e-3, 0.74});
    case SpectrumModel::Jonswap: {
        JonswapParams jonswap;
        jonswap.windSpeed = params.windSpeed;
        jonswap.gravity = params.gravity;
        jonswap.fetch = params.fetch;
        return std::make_unique<Jonswap>(jonswap);
    }
    case SpectrumModel::Tma: {
        JonswapParams jonswap;
        jonswap.windSpeed = params.windSpeed;
        jonswap.gravity = params.gravity;
        jonswap.fetch = params.fetch;
        if (!std::isfinite(params.depth)) {
            throw std::invalid_argument("the TMA spectrum needs a finite depth (m)");
        }
        return std::make_unique<Tma>(jonswap, params.depth);
    }
    case SpectrumModel::Measured:
        if (!params.measured) {
            throw std::invalid_argument("the measured spectrum model needs a measured record");
        }
        return std::make_unique<TabulatedSpectrum>(*params.measured, params.gravity);
    }
    throw std::invalid_argument("unknown spectrum model");
}

} // namespace seastate::core
