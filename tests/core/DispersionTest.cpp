// The dispersion relation in its deep and shallow limits and at intermediate depth.
#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/Dispersion.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace seastate::core;

TEST(Dispersion, DeepWaterIsWSquaredOverG) {
    EXPECT_DOUBLE_EQ(waveNumber(1.0, 9.8), 1.0 / 9.8);
    EXPECT_DOUBLE_EQ(waveNumber(2.0, 9.81, kDeepWater), 4.0 / 9.81);
    // A depth of many wavelengths gives the deep value: tanh(k D) = 1 to double precision.
    EXPECT_NEAR(waveNumber(2.0, 9.8, 1000.0), 4.0 / 9.8, 1e-15);
}

TEST(Dispersion, ShallowWaterTendsToWOverSqrtGD) {
    // k D << 1: w = k sqrt(g D) (1 - (kD)^2/6 + ...); for kD ~ 1e-3 the correction is ~2e-7.
    const double depth = 1.0;
    const double w = 1e-3 * std::sqrt(9.8 / depth);
    const double k = waveNumber(w, 9.8, depth);
    EXPECT_NEAR(k, w / std::sqrt(9.8 * depth), 1e-6 * k);
}

TEST(Dispersion, NewtonSolutionSatisfiesTheRelationTo1e12) {
    for (double depth : {0.5, 3.0, 10.0, 40.0}) {
        for (double w : {0.2, 0.6, 1.0, 2.5, 6.0}) {
            const double k = waveNumber(w, 9.8, depth);
            const double residual = 9.8 * k * std::tanh(k * depth) - w * w;
            EXPECT_LE(std::abs(residual), 1e-12 * w * w) << "depth " << depth << ", w " << w;
            EXPECT_GE(k, w * w / 9.8); // finite depth shortens waves
        }
    }
}

TEST(Dispersion, RejectsBadInput) {
    EXPECT_THROW(waveNumber(-1.0, 9.8), std::invalid_argument);
    EXPECT_THROW(waveNumber(1.0, 0.0), std::invalid_argument);
    EXPECT_THROW(waveNumber(1.0, 9.8, 0.0), std::invalid_argument);
    EXPECT_THROW(waveNumber(1.0, 9.8, -5.0), std::invalid_argument);
    EXPECT_EQ(waveNumber(0.0, 9.8, 10.0), 0.0);
}

// L = 2 pi / k: in deep water 2 pi g / w^2 (0.86 rad/s under g = 9.8 is 83.3 m); on 10 m of
// water shorter (63 m), from the same k as waveNumber; a calm sea's peak (0, NaN) has none.
TEST(Dispersion, WavelengthIsTwoPiOverK) {
    EXPECT_NEAR(wavelength(0.86, 9.8), 2.0 * kPi * 9.8 / (0.86 * 0.86), 1e-12);
    EXPECT_EQ(wavelength(0.86, 9.8, 10.0), 2.0 * kPi / waveNumber(0.86, 9.8, 10.0));
    const double k = 2.0 * kPi / wavelength(0.86, 9.8, 10.0); // w^2 = g k tanh(k D)
    EXPECT_NEAR(9.8 * k * std::tanh(k * 10.0), 0.86 * 0.86, 1e-12);
    EXPECT_LT(wavelength(0.86, 9.8, 10.0), wavelength(0.86, 9.8)); // shorter in shallow water
    EXPECT_EQ(wavelength(0.0, 9.8), 0.0);
    EXPECT_EQ(wavelength(std::nan(""), 9.8), 0.0);
}
