// Frequency spectra of wind seas: the interface and the two models SeaState ships
// (Pierson-Moskowitz, the seed paper's eq. 1, and fetch-limited JONSWAP).
#pragma once

#include <seastate/core/common/Names.h>
#include <seastate/core/spectra/Dispersion.h>

#include <limits>
#include <memory>
#include <string>

namespace seastate::core {

/// Which spectrum a sea uses. Measured: a record read from a file (MeasuredSpectrum.h), as a
/// TabulatedSpectrum.
enum class SpectrumModel { PiersonMoskowitz, Jonswap, Measured, Tma };

template <>
struct NameTable<SpectrumModel> {
    static constexpr const char* kWhat = "spectrum";
    static constexpr std::array<NamedValue<SpectrumModel>, 4> kTable{{
        {SpectrumModel::PiersonMoskowitz, "pm", "Pierson-Moskowitz"},
        {SpectrumModel::Jonswap, "jonswap", "JONSWAP"},
        {SpectrumModel::Measured, "measured", "measured"},
        {SpectrumModel::Tma, "tma", "TMA (finite depth)"},
    }};
};

/// A one-sided frequency spectrum S(w) of surface elevation (m^2 s/rad) for w > 0 (rad/s).
/// Implementations are immutable; every method is const and thread-safe.
class Spectrum {
public:
    virtual ~Spectrum() = default;

    /// Short model name as used on the command line and in files (its NameTable entry).
    virtual std::string name() const = 0;
    /// Spectral density S(w) (m^2 s/rad) at angular frequency w (rad/s); 0 for w <= 0.
    virtual double density(double w) const = 0;
    /// Angular frequency of the maximum of S (rad/s); +infinity for a calm sea (no wind).
    virtual double peakFrequency() const = 0;
    /// Spectral moment m_n = integral of w^n S(w) dw over (0, inf), n in {0, 1, 2}
    /// (units m^2 (rad/s)^n). Throws std::invalid_argument for other n.
    virtual double moment(int n) const = 0;
    /// Variance in the band [wLo, wHi] (m^2): integral of S(w) dw. Requires wLo <= wHi.
    virtual double bandVariance(double wLo, double wHi) const;

    /// Wind speed the spectrum was built for (m/s).
    double windSpeed() const { return m_windSpeed; }
    /// Gravitational acceleration (m/s^2).
    double gravity() const { return m_gravity; }

protected:
    Spectrum(double windSpeed, double gravity);

private:
    double m_windSpeed;
    double m_gravity;
};

/// Pierson-Moskowitz (1964), seed paper eq. 1:
///   S(w) = alpha g^2 / w^5 exp(-beta (g / (u w))^4),
/// with u the wind speed at 19.5 m above the sea. Fully developed sea, valid for u >= 0.
struct PiersonMoskowitzParams {
    double windSpeed = 10.0; ///< u at 19.5 m (m/s), >= 0
    double gravity = 9.8;    ///< g (m/s^2), > 0
    double alpha = 8.1e-3;   ///< Phillips constant (dimensionless), > 0
    double beta = 0.74;      ///< shape constant (dimensionless), > 0
};

class PiersonMoskowitz final : public Spectrum {
public:
    /// Throws std::invalid_argument naming the parameter when one is out of range or not finite.
    explicit PiersonMoskowitz(const PiersonMoskowitzParams& params);

    std::string name() const override { return toString(SpectrumModel::PiersonMoskowitz); }
    double density(double w) const override;
    /// w_p = (4 beta / 5)^(1/4) g / u (from dS/dw = 0; 8.596/u for g = 9.8, the paper
    /// prints 8.656/u).
    double peakFrequency() const override;
    /// Closed form: m_n = alpha g^2 Gamma((4 - n)/4) / (4 B^((4 - n)/4)), B = beta (g/u)^4;
    /// m0 = alpha u^4 / (4 beta g^2).
    double moment(int n) const override;
    /// Closed form: alpha g^2 / (4 B) [exp(-B / wHi^4) - exp(-B / wLo^4)].
    double bandVariance(double wLo, double wHi) const override;

private:
    PiersonMoskowitzParams m_params;
    double m_b = 0.0; ///< B = beta (g / u)^4 (rad/s)^4
};

/// JONSWAP (Hasselmann et al. 1973), fetch-limited growing sea:
///   S(w) = alpha g^2 / w^5 exp(-5/4 (w_p / w)^4) gamma^r,  r = exp(-(w - w_p)^2 / (2 sigma^2
///   w_p^2)), alpha = 0.076 (U^2 / (F g))^0.22,  w_p = 22 (g^2 / (U F))^(1/3),
/// sigma = sigmaLow for w <= w_p and sigmaHigh above. Hasselmann's fits use the wind at 10 m;
/// SeaState passes its wind speed unchanged (no height conversion). Moments by adaptive quadrature.
/// Growth stops at the fully developed sea: the dimensionless fetch X = g F / U^2 is capped at
/// the smaller of X_p = 22^3 / (4 beta_PM / 5)^(3/4) = 1.578e4, where w_p reaches
/// Pierson-Moskowitz's peak (4 beta_PM / 5)^(1/4) g / U, and the X where m0 (which grows as
/// X^(4/3 - 0.22) at fixed gamma) reaches PM's alpha_PM U^4 / (4 beta_PM g^2), so that Hs never
/// exceeds PM's for the same wind (for comparison, the Shore Protection Manual, CERC 1984, stops
/// growth at g Hm0 / U_A^2 = 0.2433, reached at g F / U_A^2 = 2.3e4 with its adjusted wind).
struct JonswapParams {
    double windSpeed = 10.0; ///< U (m/s), >= 0
    double fetch = 100.0e3;  ///< F (m), > 0
    double gravity = 9.8;    ///< g (m/s^2), > 0
    double gamma = 3.3;      ///< peak enhancement (dimensionless), >= 1
    double sigmaLow = 0.07;  ///< peak width below w_p (dimensionless), > 0
    double sigmaHigh = 0.09; ///< peak width above w_p (dimensionless), > 0
};

class Jonswap final : public Spectrum {
public:
    /// Throws std::invalid_argument naming the parameter when one is out of range or not finite.
    explicit Jonswap(const JonswapParams& params);

    std::string name() const override { return toString(SpectrumModel::Jonswap); }
    double density(double w) const override;
    /// w_p = 22 (g^2 / (U F))^(1/3) (the peak enhancement keeps the maximum at w_p).
    double peakFrequency() const override;
    double moment(int n) const override;

    /// Phillips parameter alpha = 0.076 (U^2 / (F g))^0.22 (dimensionless), of the capped fetch.
    double alpha() const { return m_alpha; }
    /// The fetch the fits use (m): min(F, X_max U^2 / g); F itself for a calm sea.
    double effectiveFetch() const { return m_effectiveFetch; }
    /// X_max, the dimensionless fetch g F / U^2 of the fully developed sea for this gamma and
    /// these sigmas (see the class comment); about 1.5e4 for the defaults.
    static double fullyDevelopedFetch(const JonswapParams& params);

private:
    JonswapParams m_params;
    double m_alpha = 0.0;
    double m_peak;                 ///< +inf for a calm sea
    double m_effectiveFetch = 0.0; ///< (m)
};

/// TMA (Bouws, Guenther, Rosenthal and Vincent 1985): JONSWAP on water of finite depth h,
///   S_TMA(w) = S_JONSWAP(w) phi(w_h),  w_h = w sqrt(h / g),
/// with Kitaigorodskii et al. (1975)'s depth function phi in Thompson and Vincent (1983)'s form:
/// phi = w_h^2 / 2 for w_h <= 1, 1 - (2 - w_h)^2 / 2 for 1 < w_h < 2, 1 above (deep water).
/// The JONSWAP part keeps its parameters and its fully developed limit.
class Tma final : public Spectrum {
public:
    /// Throws std::invalid_argument for invalid JONSWAP parameters or a depth that is not finite
    /// and > 0 (m).
    Tma(const JonswapParams& params, double depth);

    std::string name() const override { return toString(SpectrumModel::Tma); }
    double density(double w) const override;
    /// The maximum of S_TMA (rad/s), by golden-section search around JONSWAP's peak (phi <= 1
    /// shifts it up by at most a few per cent).
    double peakFrequency() const override;
    double moment(int n) const override;
    /// phi(w_h) (dimensionless) at w (rad/s), Thompson and Vincent (1983)'s approximation.
    double depthFactor(double w) const;
    /// Kitaigorodskii et al. (1975)'s exact phi = (k^-3 dk/dw) / (k_deep^-3 dk_deep/dw) =
    /// tanh^2(k h) / (1 + 2 k h / sinh(2 k h)) at w (rad/s), k from the finite-depth dispersion
    /// relation. The approximation depthFactor is within 0.025 of it; a TMA sea's Hs is up to
    /// 1.1 % higher with the approximation (docs/model.md).
    double exactDepthFactor(double w) const;

private:
    Jonswap m_jonswap;
    double m_depth;
    double m_peak;
};

struct MeasuredSpectrum;

/// The chosen spectrum with every model's parameters (only the chosen one's are read).
struct SpectrumParams {
    SpectrumModel model = SpectrumModel::PiersonMoskowitz;
    double windSpeed = 10.0; ///< (m/s)
    double gravity = 9.8;    ///< (m/s^2)
    double fetch = 100.0e3;  ///< JONSWAP fetch (m)
    /// The record of the Measured model (immutable, shared between copies); null otherwise.
    std::shared_ptr<const MeasuredSpectrum> measured = nullptr;
    /// Water depth (m), read by the TMA model only; kDeepWater for deep water.
    double depth = kDeepWater;
};

/// Builds the chosen spectrum. Throws std::invalid_argument for out-of-range parameters.
std::unique_ptr<Spectrum> makeSpectrum(const SpectrumParams& params);

} // namespace seastate::core
