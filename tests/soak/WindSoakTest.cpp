// Soak of the wind model: 1e6 steps under random wind changes. No amplitude may become NaN or
// negative, the variance must stay under a bound that holds for any schedule, and the resident
// memory must stay flat. Writes its figures to SEASTATE_REPORT_DIR/soak-wind.txt.
#include <seastate/core/common/Angles.h>
#include <seastate/core/wind/WindModel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <unistd.h>

namespace {

using seastate::core::WindModel;

/// Resident set size (bytes), from /proc/self/statm.
double residentBytes() {
    std::ifstream statm("/proc/self/statm");
    double pages = 0.0;
    double resident = 0.0;
    statm >> pages >> resident;
    return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

/// A uniform number in [lo, hi) from the raw 64-bit output (as the phases are drawn).
double uniform(std::mt19937_64& random, double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(random() >> 11U) * 0x1.0p-53;
}

} // namespace

TEST(WindSoak, MillionStepsOfRandomWindChangesStayFiniteBoundedAndFlat) {
    constexpr long kSteps = 1'000'000;
    constexpr long kStepsPerChange = 100; // a new wind every 10 s, before most transitions end
    constexpr long kWarmUp = 10'000;
    constexpr double kDt = 0.1;               // (s)
    constexpr double kMaxWind = 30.0;         // (m/s)
    constexpr double kRssGrowthBound = 4.0e6; // (bytes), stated in docs/limits.md
    // Variance bound: PM's S(w) grows with u at every w, and no amplitude overshoots its target,
    // so every a^2 <= 2 S_umax(w) Dmax dw dtheta with Dmax = 2/pi (ITTC). The pool holds at most
    // the bins of all six classes over the full circle (2m directions of pi/m), so
    // sum a^2/2 <= 4 sum_classes sum_i S_umax(w_i) dw <= 4 * 6 * 1.1 m0(umax), the 1.1 covering
    // the midpoint rule's excess over the band integral, m0 = alpha u^4 / (4 beta g^2) (paper eq.
    // 1).
    const double g = 9.8;
    const double m0 = 8.1e-3 * std::pow(kMaxWind, 4) / (4.0 * 0.74 * g * g);
    const double varianceBound = 4.0 * 6.0 * 1.1 * m0;

    seastate::core::SeaParams sea;
    sea.windSpeed = 10.0;
    seastate::core::TransitionParams transition;
    WindModel model(sea, transition);
    std::mt19937_64 random(20261213);
    double rssAfterWarmUp = 0.0;
    double maxVariance = 0.0;
    long checked = 0;
    for (long i = 0; i < kSteps; ++i) {
        if (i % kStepsPerChange == 0) {
            model.setWind(uniform(random, 0.0, kMaxWind),
                          uniform(random, -seastate::core::kPi, seastate::core::kPi));
        }
        model.step(kDt);
        if (i % 10 == 0) {
            const auto d = model.diagnostics();
            ASSERT_TRUE(std::isfinite(d.variance) && d.variance >= 0.0) << "step " << i;
            ASSERT_LE(d.variance, varianceBound) << "step " << i;
            maxVariance = std::max(maxVariance, d.variance);
            ++checked;
        }
        if (i == kWarmUp) {
            rssAfterWarmUp = residentBytes();
        }
    }
    // Then the wind holds: every transition ends, and the sea is the last wind's steady state
    // (variance equal to the target's up to rounding of the sums, 1e-9 relative).
    long settle = 0;
    for (; settle < 200'000; ++settle) {
        const auto d = model.diagnostics();
        if (std::abs(d.variance - d.targetVariance) <= 1e-9 * d.targetVariance) {
            break;
        }
        model.step(kDt);
    }
    EXPECT_LT(settle, 200'000) << "no steady state 2e4 s after the last change";
    for (const auto& c : model.components()) {
        ASSERT_TRUE(std::isfinite(c.wave.amplitude) && c.wave.amplitude >= 0.0);
    }
    const double growth = residentBytes() - rssAfterWarmUp;
    EXPECT_LT(growth, kRssGrowthBound);

    std::ofstream report(std::string(SEASTATE_REPORT_DIR) + "/soak-wind.txt");
    report << "wind soak: " << kSteps << " steps, " << kSteps / kStepsPerChange
           << " wind changes, settled " << settle << " steps after the last, max variance "
           << maxVariance << " m^2 (bound " << varianceBound << "), RSS growth " << growth / 1e6
           << " MB (bound " << kRssGrowthBound / 1e6 << ")\n";
}
