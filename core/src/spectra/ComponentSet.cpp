// The steady-state component set of seed paper section 3.1.
#include <seastate/core/common/Angles.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <algorithm>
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

std::vector<double> periodicFrequencies(double wLow, double wHigh, int count, double period,
                                        PhaseSource& draws) {
    const double step = 2.0 * kPi / period;
    // Multiples n step in [wLow, wHigh): bins that share an edge never share a multiple. The
    // tolerance keeps an edge that is a multiple up to rounding on one side only.
    const auto first = static_cast<long long>(std::ceil(wLow / step - 1e-9));
    const auto end = static_cast<long long>(std::ceil(wHigh / step - 1e-9));
    const long long available = end - first;
    if (available < count) {
        const double needed = 2.0 * kPi * count / (wHigh - wLow);
        throw std::invalid_argument(
            "periodic frequencies: the bin [" + std::to_string(wLow) + ", " +
            std::to_string(wHigh) + ") rad/s holds " + std::to_string(std::max(available, 0LL)) +
            " multiples of 2 pi / " + std::to_string(period) + " s for its " +
            std::to_string(count) + " components; the frequency period must be at least " +
            std::to_string(static_cast<long long>(std::ceil(needed))) + " s");
    }
    std::vector<long long> free;
    free.reserve(static_cast<std::size_t>(available));
    for (long long n = first; n < end; ++n) {
        free.push_back(n);
    }
    std::vector<double> w;
    w.reserve(static_cast<std::size_t>(count));
    for (int j = 0; j < count; ++j) {
        // One draw per component picks among the multiples still free (without replacement).
        auto pick = static_cast<std::size_t>(draws.nextUnit() * static_cast<double>(free.size()));
        pick = std::min(pick, free.size() - 1);
        w.push_back(static_cast<double>(free[pick]) * step);
        free.erase(free.begin() + static_cast<std::ptrdiff_t>(pick));
    }
    return w;
}

namespace {

/// Points per direction cell at which a maximum entropy distribution is averaged.
constexpr int kMemSubsamples = 8;

/// A measured sea: the record's bins, 2 m directions of pi / m over the full circle around the
/// sea's direction, each bin's own distribution (maximum entropy, or the Fourier series clipped
/// at 0) renormalised over the cells (or the sea's
/// spreading for bins without directions), amplitudes by eq. 6 with the bin's width. Every cell
/// draws a phase in order, so a cell keeps its phase from record to record; cells without energy
/// are left out.
ComponentSet buildMeasured(const SeaParams& params) {
    const MeasuredSpectrum& record = *params.measured;
    ComponentSet set;
    set.params = params;
    set.seaStateClass = 0; // not from the table
    const double wMin = record.bins.front().wLow;
    const double wMax = record.bins.back().wHigh;
    const int n = static_cast<int>(record.bins.size());
    set.band = {wMin, wMax, (wMax - wMin) / n, n};

    const int cells = 2 * params.directions;
    const double dtheta = kPi / params.directions;
    std::vector<double> thetas(cells);
    for (int j = 0; j < cells; ++j) {
        thetas[j] = wrapAngle(params.direction - kPi + dtheta * (j + 0.5));
    }
    const auto spreading = makeSpreading(params.spreading);
    PhaseSource phases(params.seed);
    PhaseSource frequencies(frequencySeed(params.seed));
    const bool random = params.frequencies == FrequencySampling::Random;
    std::vector<double> weights(cells);
    const bool periodic = params.frequencies == FrequencySampling::Periodic;
    for (const MeasuredBin& bin : record.bins) {
        const double k = waveNumber(bin.w, params.gravity, params.depth);
        const std::vector<double> multiples =
            periodic
                ? periodicFrequencies(bin.wLow, bin.wHigh, cells, params.repeatPeriod, frequencies)
                : std::vector<double>();
        double sum = 0.0;
        const bool mem = bin.directional == BinDirectional::Fourier &&
                         params.directionEstimator == DirectionEstimator::MaximumEntropy;
        for (int j = 0; j < cells; ++j) {
            double d = 0.0;
            if (bin.directional == BinDirectional::None) {
                d = spreading->density(thetas[j] - params.direction);
            } else if (mem) {
                // The cell's mean of the maximum entropy estimate, which can be narrower than
                // a cell: kMemSubsamples midpoints across it.
                for (int q = 0; q < kMemSubsamples; ++q) {
                    d += bin.estimatedDensity(thetas[j] +
                                                  dtheta * ((q + 0.5) / kMemSubsamples - 0.5),
                                              DirectionEstimator::MaximumEntropy) /
                         kMemSubsamples;
                }
            } else {
                d = bin.directionDensity(thetas[j]);
            }
            weights[j] = std::max(d, 0.0) * dtheta; // the truncated series is clipped at 0
            sum += weights[j];
        }
        const bool normalise =
            bin.directional != BinDirectional::None || spreading->normaliseDiscrete();
        for (int j = 0; j < cells; ++j) {
            const double phase = phases.next();
            const double w = periodic ? multiples[static_cast<std::size_t>(j)]
                             : random ? bin.wLow + frequencies.nextUnit() * bin.dw()
                                      : bin.w;
            const double weight = normalise && sum > 0.0 ? weights[j] / sum : weights[j];
            const double amplitude = std::sqrt(2.0 * bin.density * bin.dw() * weight); // eq. 6
            if (!(amplitude > 0.0)) {
                continue;
            }
            WaveComponent c;
            c.w = w;
            c.wBin = bin.w;
            c.theta = thetas[j];
            c.k = random || periodic ? waveNumber(w, params.gravity, params.depth) : k;
            c.horizontalScale = orbitHorizontalScale(c.k, params.depth);
            c.phase = phase;
            c.amplitude = amplitude;
            c.dw = bin.dw();
            c.dtheta = dtheta;
            set.components.push_back(c);
        }
    }
    return set;
}

} // namespace

FrequencyBand simulatedBand(const SeaParams& params) {
    if (params.band) {
        return *params.band;
    }
    const FrequencyBand table = SeaStateTable::builtin().lookup(params.windSpeed).band;
    if ((params.spectrum != SpectrumModel::Jonswap && params.spectrum != SpectrumModel::Tma) ||
        params.windSpeed == 0.0) {
        return table;
    }
    const auto spectrum = makeSpectrum(params.spectrumParams());
    const double m0 = spectrum->moment(0);
    // What the components would carry: the midpoint sum over the bins (a narrow peak between
    // coarse bins loses energy even inside the band).
    const auto carried = [&spectrum](const FrequencyBand& band) {
        double sum = 0.0;
        for (int i = 0; i < band.count; ++i) {
            sum += spectrum->density(band.centre(i)) * band.dw;
        }
        return sum;
    };
    if (!(m0 > 0.0) || carried(table) >= kMinBandEnergyShare * m0) {
        return table;
    }
    // Around the peak, with bins of at most w_p / 20 (JONSWAP's peak is 0.07 w_p wide).
    const double wp = spectrum->peakFrequency();
    const double dw = std::max(std::min(table.dw, 0.05 * wp), 2.3 * wp / 200.0);
    const double lo = 0.7 * wp;
    const int n = static_cast<int>(std::ceil(2.3 * wp / dw - 1e-9));
    return FrequencyBand::fromEdges(lo, lo + n * dw, dw, 1000);
}

ComponentSet buildComponents(const SeaParams& params) {
    params.validate();
    if (params.spectrum == SpectrumModel::Measured) {
        return buildMeasured(params);
    }
    ComponentSet set;
    set.params = params;
    set.seaStateClass = SeaStateTable::builtin().lookup(params.windSpeed).number;
    set.band = simulatedBand(params);

    const auto spectrum = makeSpectrum(params.spectrumParams());
    const auto spreading = makeSpreading(params.spreading);
    const DirectionBins bins = directionBins(*spreading, params.directions);
    PhaseSource phases(params.seed);
    PhaseSource frequencies(frequencySeed(params.seed));
    const bool random = params.frequencies == FrequencySampling::Random;

    const bool periodic = params.frequencies == FrequencySampling::Periodic;

    set.components.reserve(static_cast<std::size_t>(set.band.count) * params.directions);
    for (int i = 0; i < set.band.count; ++i) {
        const double w = set.band.centre(i);
        const double k = waveNumber(w, params.gravity, params.depth);
        const std::vector<double> multiples =
            periodic ? periodicFrequencies(w - 0.5 * set.band.dw, w + 0.5 * set.band.dw,
                                           params.directions, params.repeatPeriod, frequencies)
                     : std::vector<double>();
        for (int j = 0; j < params.directions; ++j) {
            WaveComponent c;
            // Random: a uniform draw in [w - dw/2, w + dw/2); periodic: the bin's own multiple
            // of 2 pi / T for this component. The amplitude keeps the bin's energy S(w) dw
            // (eq. 6 at the centre), so Hs does not depend on the sampling.
            c.w = periodic ? multiples[static_cast<std::size_t>(j)]
                  : random ? w + (frequencies.nextUnit() - 0.5) * set.band.dw
                           : w;
            c.wBin = w;
            c.theta = wrapAngle(params.direction + bins.relative[j]);
            c.k = random || periodic ? waveNumber(c.w, params.gravity, params.depth) : k;
            c.horizontalScale = orbitHorizontalScale(c.k, params.depth);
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
