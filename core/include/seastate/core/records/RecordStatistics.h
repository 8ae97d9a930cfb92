// Statistics of a surface-elevation record eta(t) (a wave gauge or a probe): Hs from the
// variance and from a Welch spectrum, zero up-crossing periods and wave heights against the
// Rayleigh distribution, crest heights, and how strongly the record repeats itself.
// Pure functions on vectors; reading files is the application's.
#pragma once

#include <vector>

namespace seastate::core {

/// Options of analyseRecord.
struct RecordOptions {
    /// Welch segment length (samples), a power of two in [16, 65536]; 0 = the largest power of
    /// two not above n / 4 (at least 16, at most 65536): about seven half-overlapping segments
    /// whatever the record's length, so the resolution df = 1 / (segment dt) follows the record.
    int segment = 0;
    /// The shortest lag (s) searched for a repetition; 0 = 20 Tz (the autocorrelation of a sea
    /// has decayed long before).
    double minimumRepeatLag = 0.0;
};

/// One level of the exceedance table: the share of waves (crests) above level x Hs (x Hs / 2).
struct Exceedance {
    double level = 0.0;    ///< H / Hs (for crests C / (Hs / 2)) (dimensionless)
    double observed = 0.0; ///< share of the waves above it
    double rayleigh = 0.0; ///< exp(-2 level^2), the Rayleigh (narrow-band linear) prediction
};

struct RecordStatistics {
    int samples = 0;
    double dt = 0.0;       ///< sample interval (s)
    double duration = 0.0; ///< (n - 1) dt (s)
    double mean = 0.0;     ///< removed before everything else (m)
    double sigma = 0.0;    ///< standard deviation of eta (m)
    double hs = 0.0;       ///< 4 sigma (m)
    double hm0 = 0.0;      ///< 4 sqrt(m0) of the Welch spectrum (m)
    double tp = 0.0;       ///< 1 / f of the Welch spectrum's maximum (s); see tpResolved
    /// Whether the record is long enough to resolve Tp and the spectrum: duration of at least
    /// limits::kResolvedRecordPeakPeriods times tp, and the peak above the lowest two bins. When
    /// false, tp is where the segment's resolution put the maximum, not the sea's peak.
    bool tpResolved = false;
    double df = 0.0;       ///< frequency resolution of the Welch spectrum, 1 / (segment dt) (Hz)
    int segment = 0;       ///< Welch segment length used (samples)
    int segments = 0;      ///< Welch segments averaged
    double dof = 0.0;      ///< equivalent degrees of freedom of each density value (chi-square)
    double tm02 = 0.0;     ///< sqrt(m0 / m2) of the Welch spectrum (s)
    double tz = 0.0;       ///< mean zero up-crossing period (s); 0 with fewer than 2 crossings
    int waves = 0;         ///< zero up-crossing waves (between successive up-crossings)
    double hmax = 0.0;     ///< highest wave, crest to trough (m)
    double hThird = 0.0;   ///< H1/3, mean of the highest third (m)
    double hrms = 0.0;     ///< sqrt(mean H^2) (m); Rayleigh: sqrt(8) sigma
    double crestMax = 0.0; ///< highest crest above the mean (m)
    std::vector<Exceedance> heights; ///< P(H > x Hs) for x = 0.5, 1, 1.5, 2
    std::vector<Exceedance> crests;  ///< P(C > x Hs / 2) for x = 0.5, 1, 1.5, 2
    double repeatLag = 0.0;         ///< lag (s) of the autocorrelation's maximum beyond the minimum
    double repeatCorrelation = 0.0; ///< that maximum, normalised (1 = the record repeats exactly)
    std::vector<double> frequency;  ///< Welch frequencies (Hz)
    std::vector<double> density;    ///< Welch one-sided spectral density (m^2/Hz)
    /// The limits::kSpectrumConfidence chi-square band of each density value (m^2/Hz): the true
    /// density lies in [densityLow, densityHigh] with that confidence, dof S / chi2(dof, 1 - a/2)
    /// to dof S / chi2(dof, a/2).
    std::vector<double> densityLow;
    std::vector<double> densityHigh;
    std::vector<double> waveHeights;  ///< every zero up-crossing wave's height, highest first (m)
    std::vector<double> crestHeights; ///< every wave's crest above the mean, highest first (m)
};

/// The p quantile of the chi-square distribution with nu > 0 degrees of freedom (p in (0, 1)),
/// by bisection on the regularised incomplete gamma function P(nu / 2, x / 2) to 1e-12 relative.
/// Throws std::invalid_argument outside those ranges.
double chiSquareQuantile(double p, double nu);

/// Analyses eta (m) sampled at times t (s). Requires n >= 64 samples, t increasing evenly (each
/// step within 1e-6 of the mean step) and finite values. Welch: Hann windows, 50 % overlap,
/// one-sided density normalised so that its integral is the windowed variance (Welch 1967),
/// with its equivalent degrees of freedom from the window's overlap correlation (Percival and
/// Walden 1993, eq. 292b) and the chi-square band they give.
/// Waves are cut at zero up-crossings (linear interpolation of the crossing time); H = max - min
/// between crossings, the crest its max. Throws std::invalid_argument naming the problem.
RecordStatistics analyseRecord(const std::vector<double>& t, const std::vector<double>& eta,
                               const RecordOptions& options = {});

} // namespace seastate::core
