// Adaptive Gauss-Kronrod quadrature on integrals with known values.
#include <seastate/core/spectra/Quadrature.h>

#include <gtest/gtest.h>

#include <cmath>

using seastate::core::integrate;

TEST(Quadrature, PolynomialsAreExact) {
    // K15 integrates polynomials up to degree 22 exactly; only rounding remains.
    EXPECT_NEAR(integrate([](double x) { return std::pow(x, 7); }, 0.0, 2.0), 256.0 / 8.0, 1e-13);
}

TEST(Quadrature, PeakedAndOscillatoryIntegrands) {
    EXPECT_NEAR(integrate([](double x) { return std::exp(-x * x * 1e4); }, -1.0, 1.0),
                std::sqrt(M_PI) / 100.0, 1e-14);
    EXPECT_NEAR(integrate([](double x) { return std::sin(x); }, 0.0, 50.0 * M_PI), 0.0, 1e-11);
}

TEST(Quadrature, RejectsInfiniteBounds) {
    EXPECT_THROW(integrate([](double) { return 1.0; }, 0.0, INFINITY), std::invalid_argument);
}
