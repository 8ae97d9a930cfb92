// Integral properties of a sea.
#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/Dispersion.h>

#include <cmath>
#include <limits>

namespace seastate::core {

double componentVariance(const std::vector<WaveComponent>& components) {
    double sum = 0.0;
    for (const WaveComponent& c : components) {
        sum += 0.5 * c.amplitude * c.amplitude;
    }
    return sum;
}

double significantHeight(double variance) {
    return 4.0 * std::sqrt(variance);
}

double steepnessSum(const std::vector<WaveComponent>& components) {
    double sum = 0.0;
    for (const WaveComponent& c : components) {
        sum += c.amplitude * c.k;
    }
    return sum;
}

double meanDirection(const std::vector<WaveComponent>& components) {
    double c = 0.0;
    double s = 0.0;
    for (const WaveComponent& w : components) {
        c += w.amplitude * w.amplitude * std::cos(w.theta);
        s += w.amplitude * w.amplitude * std::sin(w.theta);
    }
    if (c == 0.0 && s == 0.0) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    return wrapAngle(std::atan2(s, c));
}

DepthLimitation depthLimitation(double hs, double wPeak, double depth, double gravity) {
    DepthLimitation d;
    d.peakKh = std::numeric_limits<double>::infinity();
    if (!std::isfinite(depth) || !(depth > 0.0)) {
        return d;
    }
    d.hsOverDepth = hs / depth;
    if (std::isfinite(wPeak) && wPeak > 0.0) {
        d.peakKh = waveNumber(wPeak, gravity, depth) * depth;
    }
    d.breaking = d.hsOverDepth > kBreakingHsOverDepth;
    d.shallow = hs > 0.0 && d.peakKh < kShallowPeakKh;
    d.limited = d.breaking || d.shallow;
    return d;
}

SeaDiagnostics diagnose(const Spectrum& spectrum, const FrequencyBand& band,
                        const std::vector<WaveComponent>& components, double gravity) {
    SeaDiagnostics d;
    const double m0 = spectrum.moment(0);
    d.hsFull = significantHeight(m0);
    d.hsBand = significantHeight(spectrum.bandVariance(band.wMin, band.wMax));
    d.variance = componentVariance(components);
    d.hsComponents = significantHeight(d.variance);
    d.peakFrequency = spectrum.peakFrequency();
    if (m0 > 0.0) {
        d.tp = kTwoPi / d.peakFrequency;
        d.tm01 = kTwoPi * m0 / spectrum.moment(1);
        d.tm02 = kTwoPi * std::sqrt(m0 / spectrum.moment(2));
    }
    d.energy = kSeaWaterDensity * gravity * d.variance;
    d.steepness = steepnessSum(components);
    d.componentCount = static_cast<int>(components.size());
    return d;
}

SeaDiagnostics diagnose(const ComponentSet& set) {
    const auto spectrum = makeSpectrum(set.params.spectrumParams());
    return diagnose(*spectrum, set.band, set.components, set.params.gravity);
}

} // namespace seastate::core
