// The evaluator's vectorised sincos and angle reductions against the C library.
#include "evaluation/Sincos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace seastate::core::detail;

namespace {
// The reduction r = x - n pi/2 errs by half an ulp of r twice (two fused multiply-adds) and by
// n 1.5e-33 (the neglected tail of pi/2); the polynomials by under one ulp: about 3e-16 in all
// for |r| <= pi/4, independent of |x| up to 1e9. 4e-16 bounds it.
constexpr double kTolerance = 4e-16;
} // namespace

TEST(Sincos, MatchesTheLibraryForSmallAndLargeArguments) {
    std::mt19937_64 engine(7);
    for (double range : {1.0, 100.0, 1e4, 1e6, 1e9}) {
        std::uniform_real_distribution<double> uniform(-range, range);
        std::vector<double> x(1001);
        for (double& v : x) {
            v = uniform(engine);
        }
        x[0] = 0.0;
        std::vector<float> s(x.size()), c(x.size());
        sincosToFloat(x.data(), x.size(), s.data(), c.data());
        for (std::size_t i = 0; i < x.size(); ++i) {
            double sd, cd;
            sincos(x[i], sd, cd);
            EXPECT_NEAR(sd, std::sin(x[i]), kTolerance) << x[i];
            EXPECT_NEAR(cd, std::cos(x[i]), kTolerance) << x[i];
            // The vector path rounds the same values to float: within half a float ulp of 1.
            EXPECT_NEAR(s[i], std::sin(x[i]), 6e-8) << x[i];
            EXPECT_NEAR(c[i], std::cos(x[i]), 6e-8) << x[i];
        }
    }
}

TEST(Sincos, ReductionsKeepTheAngle) {
    for (double x : {0.0, 3.0, -7.5, 1e3, -2.5e6, 1e9, 4.5e12}) {
        const double r = reduceTwoPi(x);
        EXPECT_LE(std::abs(r), 3.1416);
        // std::sin reduces exactly; the reduced angle must give the same sine to rounding.
        EXPECT_NEAR(std::sin(r), std::sin(x), 1e-15) << x;
        EXPECT_NEAR(std::cos(r), std::cos(x), 1e-15) << x;
    }
    // w t with an exactly representable product: the two-product reduction agrees with it.
    for (const auto& [w, t] : {std::pair{1.25, 1e6}, {2.5, 3.0e7}, {0.375, 1e9}}) {
        EXPECT_NEAR(std::sin(productModTwoPi(w, t)), std::sin(w * t), 1e-15);
        EXPECT_NEAR(std::cos(productModTwoPi(w, t)), std::cos(w * t), 1e-15);
    }
    // A product a double does not hold: a t (rounded) differs from the exact a t by up to half an
    // ulp (~1.6e-10 rad at t = 1e9, a ~ 1.1); the two-product keeps the exact value: split t.
    const double a = 1.1;
    const double t1 = 1e9, t2 = 1.0;
    const double exact = productModTwoPi(a, t1 + t2);
    const double split = reduceTwoPi(productModTwoPi(a, t1) + productModTwoPi(a, t2));
    EXPECT_NEAR(std::sin(exact), std::sin(split), 1e-15);
}

#ifdef SEASTATE_HAVE_AVX2
TEST(Sincos, EightFloatLanesMatchTheLibrary) {
    // Reduction in double (exact to 1e-16), cephes float polynomials on |r| <= pi/4 (about one
    // float ulp, 6e-8) and the rounding of r to float (3e-8 relative): 2e-7 bounds it.
    std::mt19937_64 engine(11);
    for (double range : {1.0, 1e3, 1e6}) {
        std::uniform_real_distribution<double> uniform(-range, range);
        for (int trial = 0; trial < 200; ++trial) {
            double x[8];
            for (double& v : x) {
                v = uniform(engine);
            }
            __m256 s, c;
            sincos8f(_mm256_loadu_pd(x), _mm256_loadu_pd(x + 4), s, c);
            float sv[8], cv[8];
            _mm256_storeu_ps(sv, s);
            _mm256_storeu_ps(cv, c);
            for (int l = 0; l < 8; ++l) {
                EXPECT_NEAR(sv[l], std::sin(x[l]), 2e-7) << x[l];
                EXPECT_NEAR(cv[l], std::cos(x[l]), 2e-7) << x[l];
            }
        }
    }
}
#endif
