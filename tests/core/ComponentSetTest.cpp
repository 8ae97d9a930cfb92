// The steady component set: frequencies, directions, amplitudes (eq. 6), wave numbers, phases.
#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace seastate::core;

namespace {
SeaParams seaAt(double wind, int directions = 16) {
    SeaParams p;
    p.windSpeed = wind;
    p.directions = directions;
    return p;
}
} // namespace

TEST(ComponentSet, LayoutFollowsTheTableAndEquationSeven) {
    SeaParams p = seaAt(10.0, 8);
    p.direction = degToRad(30.0);
    const ComponentSet set = buildComponents(p);
    EXPECT_EQ(set.seaStateClass, 3);
    ASSERT_EQ(set.components.size(), 21U * 8U);
    for (int i = 0; i < 21; ++i) {
        for (int j = 0; j < 8; ++j) {
            const WaveComponent& c = set.components[i * 8 + j];
            EXPECT_NEAR(c.w, 0.4 + (i + 0.5) * 0.1, 1e-14);
            const double relative = -kPi / 2 + kPi / 8 * (j + 0.5);
            EXPECT_NEAR(wrapAngle(c.theta - p.direction - relative), 0.0, 1e-14);
            EXPECT_DOUBLE_EQ(c.k, c.w * c.w / 9.8);
            EXPECT_EQ(c.dw, 0.1);
            EXPECT_NEAR(c.dtheta, kPi / 8, 1e-16);
            EXPECT_GE(c.phase, 0.0);
            EXPECT_LT(c.phase, kTwoPi);
        }
    }
}

TEST(ComponentSet, IttcEnergyPerFrequencyIsSDw) {
    // sum_j a_ij^2 / 2 = S(w_i) dw sum_j D_j dtheta and the weights sum to 1 to a few ulp.
    for (double wind : {3.0, 7.0, 10.0, 12.5, 15.0, 22.0}) {
        for (int m : {2, 5, 16, 33}) {
            const ComponentSet set = buildComponents(seaAt(wind, m));
            const auto spectrum = makeSpectrum(set.params.spectrumParams());
            for (int i = 0; i < set.band.count; ++i) {
                double energy = 0.0;
                for (int j = 0; j < m; ++j) {
                    const double a = set.components[i * m + j].amplitude;
                    energy += a * a / 2;
                }
                const double expected = spectrum->density(set.band.centre(i)) * set.band.dw;
                EXPECT_NEAR(energy, expected, 1e-12 * expected) << "u " << wind << " m " << m;
            }
        }
    }
}

TEST(ComponentSet, HsOfComponentsMatchesTheBandIntegral) {
    for (double wind : {4.0, 10.0, 16.0, 20.0}) {
        const ComponentSet set = buildComponents(seaAt(wind));
        const SeaDiagnostics d = diagnose(set);
        // The component variance is the midpoint rule of the band integral; its error is
        // about dw^2 / 24 (S'(b) - S'(a)). Allow twice that estimate (plus rounding).
        const auto spectrum = makeSpectrum(set.params.spectrumParams());
        const auto slope = [&](double w) {
            const double h = 1e-5;
            return (spectrum->density(w + h) - spectrum->density(w - h)) / (2 * h);
        };
        const double dw = set.band.dw;
        const double error = dw * dw / 24 * std::abs(slope(set.band.wMax) - slope(set.band.wMin));
        const double bandVariance = spectrum->bandVariance(set.band.wMin, set.band.wMax);
        EXPECT_NEAR(d.variance, bandVariance, 2 * error + 1e-12 * bandVariance) << "u " << wind;
    }
}

TEST(ComponentSet, SingleDirectionIsNormalised) {
    const ComponentSet set = buildComponents(seaAt(10.0, 1));
    const auto spectrum = makeSpectrum(set.params.spectrumParams());
    for (const WaveComponent& c : set.components) {
        EXPECT_NEAR(c.amplitude * c.amplitude / 2, spectrum->density(c.w) * c.dw, 1e-14);
        EXPECT_NEAR(c.theta, 0.0, 1e-16);
    }
}

TEST(ComponentSet, PaperLiteralOverstatesEnergyAsPrinted) {
    SeaParams p = seaAt(10.0, 16);
    const double ittc = diagnose(buildComponents(p)).variance;
    p.spreading.model = SpreadingModel::PaperLiteral;
    const double literal = diagnose(buildComponents(p)).variance;
    // The midpoint weights of (1 + cos t)/pi sum to 1 + (2/pi)(h/2)/sin(h/2), h = pi/16.
    const double h = kPi / 16;
    EXPECT_NEAR(literal / ittc, 1.0 + (2.0 / kPi) * (h / 2) / std::sin(h / 2), 1e-12);
}

TEST(ComponentSet, FiniteDepthShortensTheWaves) {
    SeaParams p = seaAt(10.0, 4);
    p.depth = 5.0;
    const ComponentSet set = buildComponents(p);
    for (const WaveComponent& c : set.components) {
        EXPECT_NEAR(9.8 * c.k * std::tanh(c.k * 5.0), c.w * c.w, 1e-12 * c.w * c.w);
    }
}

TEST(ComponentSet, CalmSeaHasZeroAmplitudes) {
    const ComponentSet set = buildComponents(seaAt(0.0));
    EXPECT_EQ(set.seaStateClass, 1);
    for (const WaveComponent& c : set.components) {
        EXPECT_EQ(c.amplitude, 0.0);
    }
}

TEST(ComponentSet, BandOverrideIsUsed) {
    SeaParams p = seaAt(10.0, 4);
    p.band = FrequencyBand::fromEdges(0.5, 1.5, 0.25);
    const ComponentSet set = buildComponents(p);
    EXPECT_EQ(set.band.count, 4);
    EXPECT_EQ(set.components.size(), 16U);
    EXPECT_NEAR(set.components.front().w, 0.625, 1e-15);
}

TEST(PhaseSource, SameSeedSamePhasesDifferentSeedsDiffer) {
    const ComponentSet a = buildComponents(seaAt(10.0));
    const ComponentSet b = buildComponents(seaAt(10.0));
    SeaParams other = seaAt(10.0);
    other.seed = 2;
    const ComponentSet c = buildComponents(other);
    std::set<double> distinct;
    int equal = 0;
    for (std::size_t n = 0; n < a.components.size(); ++n) {
        EXPECT_EQ(a.components[n].phase, b.components[n].phase);
        equal += a.components[n].phase == c.components[n].phase;
        distinct.insert(a.components[n].phase);
    }
    EXPECT_EQ(equal, 0);
    EXPECT_EQ(distinct.size(), a.components.size());
}

TEST(PhaseSource, MappingIsTheTop53BitsOfTheStandardEngine) {
    // The C++ standard fixes the 10000th output of a default-seeded std::mt19937_64
    // (seed 5489) at 9981545732273789042; the phase is its top 53 bits * 2^-53 * 2 pi.
    PhaseSource phases(5489);
    for (int i = 0; i < 9999; ++i) {
        phases.next();
    }
    const double expected = static_cast<double>(9981545732273789042ULL >> 11U) * 0x1.0p-53 * kTwoPi;
    EXPECT_EQ(phases.next(), expected);
}

TEST(ComponentSet, InvalidParametersAreRejected) {
    SeaParams p = seaAt(-1.0);
    EXPECT_THROW(buildComponents(p), std::invalid_argument);
    p = seaAt(10.0, 0);
    EXPECT_THROW(buildComponents(p), std::invalid_argument);
    p = seaAt(10.0);
    p.depth = 0.0;
    EXPECT_THROW(buildComponents(p), std::invalid_argument);
}
