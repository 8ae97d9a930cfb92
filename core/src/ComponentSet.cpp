// The steady-state component set of seed paper section 3.1.
#include <seastate/core/Angles.h>
#include <seastate/core/ComponentSet.h>

#include <cmath>
#include <stdexcept>

namespace seastate::core {

DirectionBins directionBins(const Spreading& spreading, int directions) {
    if (directions < 1) {
        throw std::invalid_argument("directions must be >= 1 (got " + std::to_string(directions) +
                                    ")");
    }
    DirectionBins bins;
    bins.dtheta = kPi / directions; // eq. 7
    double sum = 0.0;
    for (int j = 1; j <= directions; ++j) {
        const double relative = -0.5 * kPi + bins.dtheta * (j - 0.5); // eq. 7
        const double weight = spreading.density(relative) * bins.dtheta;
        bins.relative.push_back(relative);
        bins.weights.push_back(weight);
        sum += weight;
    }
    if (spreading.normaliseDiscrete() && sum > 0.0) {
        bins.normalisation = 1.0 / sum;
        for (double& weight : bins.weights) {
            weight *= bins.normalisation;
        }
    }
    return bins;
}

double componentAmplitude(const Spectrum& spectrum, double w, double dw, double directionWeight) {
    return std::sqrt(2.0 * spectrum.density(w) * dw * directionWeight); // eq. 6
}

ComponentSet buildComponents(const SeaParams& params) {
    params.validate();
    ComponentSet set;
    set.params = params;
    set.seaStateClass = SeaStateTable::builtin().lookup(params.windSpeed).number;
    set.band = params.band ? *params.band : SeaStateTable::builtin().lookup(params.windSpeed).band;

    const auto spectrum = makeSpectrum(params.spectrumParams());
    const auto spreading = makeSpreading(params.spreading);
    const DirectionBins bins = directionBins(*spreading, params.directions);
    PhaseSource phases(params.seed);

    set.components.reserve(static_cast<std::size_t>(set.band.count) * params.directions);
    for (int i = 0; i < set.band.count; ++i) {
        const double w = set.band.centre(i);
        const double k = waveNumber(w, params.gravity, params.depth);
        for (int j = 0; j < params.directions; ++j) {
            WaveComponent c;
            c.w = w;
            c.theta = wrapAngle(params.direction + bins.relative[j]);
            c.k = k;
            c.phase = phases.next();
            c.amplitude = componentAmplitude(*spectrum, w, set.band.dw, bins.weights[j]);
            c.dw = set.band.dw;
            c.dtheta = bins.dtheta;
            set.components.push_back(c);
        }
    }
    return set;
}

} // namespace seastate::core
