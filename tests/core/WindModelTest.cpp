// The wind model (seed paper section 3.2): transitions end in the new wind's steady state, move
// monotonically at the paper's rates, keep the surface continuous and survive long random runs.
#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/wind/WindModel.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

using namespace seastate::core;

namespace {

SeaParams sea(double speed, double directionDeg, int directions = 16) {
    SeaParams p;
    p.windSpeed = speed;
    p.direction = degToRad(directionDeg);
    p.directions = directions;
    p.seed = 11;
    return p;
}

TransitionParams paper(double rate = kDefaultTransitionRate) {
    return {TransitionMode::Paper, rate};
}

/// Steps until the pool has settled; returns the time it took (s), or -1 after maxTime.
double settle(WindModel& model, double dt, double maxTime = 20000.0) {
    for (double t = 0.0; t < maxTime; t += dt) {
        if (model.diagnostics().settled) {
            return t;
        }
        model.step(dt);
    }
    return model.diagnostics().settled ? maxTime : -1.0;
}

/// Whether (w, theta) lies in the cell [w +- dw/2) x [theta +- dtheta/2) of a component. The
/// centres of a coarser grid lie on the edges of a finer one, so the frequency test allows for
/// rounding (1e-9 of a bin).
bool inCell(const WaveComponent& c, double w, double theta) {
    const double d = wrapAngle(theta - c.theta);
    return std::abs(w - c.w) <= 0.5 * c.dw * (1.0 + 1e-9) && d >= -0.5 * c.dtheta &&
           d < 0.5 * c.dtheta;
}

struct Change {
    double u1, dir1, u2, dir2;
};

} // namespace

TEST(WindModel, StartsInTheSteadyStateOfItsSea) {
    const WindModel model(sea(10.0, 20.0), paper());
    const ComponentSet steady = buildComponents(sea(10.0, 20.0));
    ASSERT_EQ(model.components().size(), steady.components.size());
    for (std::size_t n = 0; n < steady.components.size(); ++n) {
        const LiveComponent& c = model.components()[n];
        EXPECT_EQ(c.id, n);
        EXPECT_EQ(c.wave.amplitude, steady.components[n].amplitude);
        EXPECT_EQ(c.wave.phase, steady.components[n].phase);
        EXPECT_EQ(c.target, c.wave.amplitude);
    }
    EXPECT_TRUE(model.diagnostics().settled);
}

TEST(WindModel, FinishedTransitionIsTheNewSteadyState) {
    // Speed up and down across classes, and turns; the last two share class 3 and direction.
    for (const Change& ch :
         {Change{8, 0, 14, 0}, Change{20, 0, 8, 0}, Change{3, 0, 20, 0}, Change{12, 0, 12, 90},
          Change{10, 30, 16, -45}, Change{7, 0, 19, 200}, Change{15, 45, 9, 100},
          Change{9, 10, 11, 10}, Change{11, 10, 8.5, 10}}) {
        SCOPED_TRACE(testing::Message() << ch.u1 << " m/s " << ch.dir1 << " deg -> " << ch.u2
                                        << " m/s " << ch.dir2 << " deg");
        WindModel model(sea(ch.u1, ch.dir1), paper(0.01));
        model.setWind(ch.u2, degToRad(ch.dir2));
        ASSERT_GE(settle(model, 0.5), 0.0);
        const ComponentSet steady = buildComponents(sea(ch.u2, ch.dir2));
        const double w2 = degToRad(ch.dir2);
        const auto spectrum = makeSpectrum(steady.params.spectrumParams());
        const DirectionBins bins = directionBins(IttcSpreading(), 16);
        for (const LiveComponent& c : model.components()) {
            // Settled means a == target exactly; the target is eq. 6 under u2 at the cell.
            EXPECT_NEAR(c.wave.amplitude, c.target, 1e-9);
            const double relative = wrapAngle(c.wave.theta - w2);
            const double weight =
                IttcSpreading().density(relative) * c.wave.dtheta * bins.normalisation;
            // Eq. 6 at the cell; a new cell that kept cells partly overlap gets only the energy
            // of its uncovered part, so less.
            const double eq6 = componentAmplitude(*spectrum, c.wave.w, c.wave.dw, weight);
            EXPECT_LE(c.target, eq6 + 1e-12);
            if (ch.dir1 == ch.dir2) {
                EXPECT_NEAR(c.target, eq6, 1e-12); // grids in w nest: no partial overlaps
            }
            EXPECT_TRUE(steady.band.contains(c.wave.w)) << c.wave.w;
            EXPECT_LE(std::abs(relative), 0.5 * kPi + 1e-12);
            EXPECT_FALSE(c.dying);
        }
        // Every cell centre of u2's grid is covered by a live cell.
        for (const WaveComponent& cell : steady.components) {
            const auto& live = model.components();
            EXPECT_TRUE(std::any_of(
                live.begin(), live.end(),
                [&](const LiveComponent& c) { return inCell(c.wave, cell.w, cell.theta); }))
                << "uncovered cell w = " << cell.w << " theta = " << cell.theta;
        }
        const double hsSteady = significantHeight(componentVariance(steady.components));
        const double hs = model.diagnostics().hs;
        EXPECT_NEAR(hs, hsSteady, 0.02 * hsSteady);
        const bool sameClass = SeaStateTable::builtin().lookup(ch.u1).number ==
                               SeaStateTable::builtin().lookup(ch.u2).number;
        if (sameClass && ch.dir1 == ch.dir2) {
            // Same cells, same formula: identical up to rounding of the variance sum.
            EXPECT_NEAR(hs, hsSteady, 1e-12 * hsSteady);
            EXPECT_EQ(model.components().size(), steady.components.size());
        }
    }
}

TEST(WindModel, RandomChangesEndNearTheNewSteadyState) {
    // 100 random changes (speeds 1 to 30 m/s, any directions): the finished pool mixes the old and
    // the new grid, so Hs is a midpoint sum over other cells than the steady set's; with 16
    // directions it stays within the 2 % the specification asks for.
    std::mt19937_64 random(7);
    const auto uniform = [&random] { return static_cast<double>(random() >> 11U) * 0x1.0p-53; };
    for (int n = 0; n < 100; ++n) {
        const double u1 = 1.0 + 29.0 * uniform(), d1 = 360.0 * uniform();
        const double u2 = 1.0 + 29.0 * uniform(), d2 = 360.0 * uniform();
        SCOPED_TRACE(testing::Message()
                     << u1 << " m/s " << d1 << " deg -> " << u2 << " m/s " << d2 << " deg");
        WindModel model(sea(u1, d1), paper(0.05));
        model.setWind(u2, degToRad(d2));
        ASSERT_GE(settle(model, 0.5), 0.0);
        const double hsSteady =
            significantHeight(componentVariance(buildComponents(sea(u2, d2)).components));
        EXPECT_NEAR(model.diagnostics().hs, hsSteady, 0.02 * hsSteady);
    }
}

TEST(WindModel, ApproachIsMonotoneWithoutOvershootAndDeadComponentsGo) {
    for (const Change& ch : {Change{8, 0, 14, 0}, Change{20, 0, 8, 0}, Change{12, 0, 12, 90}}) {
        WindModel model(sea(ch.u1, ch.dir1), paper(0.01));
        model.setWind(ch.u2, degToRad(ch.dir2));
        std::map<std::uint64_t, double> start, target;
        for (const LiveComponent& c : model.components()) {
            start[c.id] = c.wave.amplitude;
            target[c.id] = c.target;
        }
        std::map<std::uint64_t, double> previous = start;
        std::size_t dying = model.diagnostics().dyingCount;
        EXPECT_GT(dying, 0U);
        for (int s = 0; s < 20000 && !model.diagnostics().settled; ++s) {
            model.step(0.1);
            for (const LiveComponent& c : model.components()) {
                const double a = c.wave.amplitude;
                const double up = target[c.id] >= start[c.id] ? 1.0 : -1.0;
                EXPECT_GE(a, 0.0);
                EXPECT_GE(up * (a - previous[c.id]), 0.0) << "not monotone, id " << c.id;
                EXPECT_LE(up * (a - target[c.id]), 0.0) << "overshoot, id " << c.id;
                EXPECT_FALSE(c.dying && a == 0.0) << "dead component kept, id " << c.id;
                previous[c.id] = a;
            }
        }
        EXPECT_TRUE(model.diagnostics().settled);
        EXPECT_EQ(model.diagnostics().dyingCount, 0);
    }
}

TEST(WindModel, PaperTimingIsAmplitudeChangeOverRate) {
    // Eqs. 8, 9: a kept or new component moves at max(|u2 - u1|, 1) da0, a dying one at da0, so
    // it needs |a' - a0| / rate; it is seen arriving at the first step end after that time.
    const double da0 = 2e-3;
    const double dt = 0.1;
    for (const Change& ch : {Change{8, 0, 14, 0}, Change{14, 0, 8, 0}, Change{12, 0, 12.4, 90}}) {
        WindModel model(sea(ch.u1, ch.dir1), paper(da0));
        model.setWind(ch.u2, degToRad(ch.dir2));
        std::map<std::uint64_t, double> predicted;
        const double approach = std::max(std::abs(ch.u2 - ch.u1), 1.0) * da0;
        for (const LiveComponent& c : model.components()) {
            EXPECT_DOUBLE_EQ(c.rate, c.dying ? da0 : approach);
            predicted[c.id] = std::abs(c.target - c.wave.amplitude) / c.rate;
        }
        std::map<std::uint64_t, double> arrived;
        for (const auto& [id, time] : predicted) {
            if (time == 0.0) {
                arrived[id] = 0.0;
            }
        }
        double t = 0.0;
        while (arrived.size() < predicted.size() && t < 5000.0) {
            model.step(dt);
            t += dt;
            std::map<std::uint64_t, bool> alive;
            for (const LiveComponent& c : model.components()) {
                alive[c.id] = true;
                if (c.wave.amplitude == c.target && !arrived.count(c.id)) {
                    arrived[c.id] = t;
                }
            }
            for (const auto& [id, time] : predicted) {
                if (!alive.count(id) && !arrived.count(id)) {
                    arrived[id] = t; // removed: it reached 0 in this step
                }
            }
        }
        ASSERT_EQ(arrived.size(), predicted.size());
        for (const auto& [id, time] : predicted) {
            EXPECT_GE(arrived[id], time - 1e-9) << "id " << id;
            EXPECT_LE(arrived[id], time + dt + 1e-9) << "id " << id;
        }
    }
}

TEST(WindModel, SynchronizedComponentsArriveTogether) {
    const double da0 = 2e-3;
    const double dt = 0.05;
    WindModel paperModel(sea(8, 0), paper(da0));
    WindModel sync(sea(8, 0), {TransitionMode::Synchronized, da0});
    paperModel.setWind(14, degToRad(20));
    sync.setWind(14, degToRad(20));
    const double paperTime = settle(paperModel, dt);
    std::map<std::uint64_t, bool> moving;
    for (const LiveComponent& c : sync.components()) {
        moving[c.id] = c.wave.amplitude != c.target;
    }
    double first = -1.0, last = -1.0, t = 0.0;
    std::map<std::uint64_t, bool> done;
    while (!sync.diagnostics().settled && t < 5000.0) {
        sync.step(dt);
        t += dt;
        std::map<std::uint64_t, bool> alive;
        for (const LiveComponent& c : sync.components()) {
            alive[c.id] = true;
            if (moving[c.id] && c.wave.amplitude == c.target && !done[c.id]) {
                done[c.id] = true;
                first = first < 0.0 ? t : first;
                last = t;
            }
        }
        for (const auto& [id, isMoving] : moving) {
            if (isMoving && !alive.count(id) && !done[id]) {
                done[id] = true;
                first = first < 0.0 ? t : first;
                last = t;
            }
        }
    }
    // All arrive within one step of each other (rounding of a0 + n rate dt may move one by a
    // step), and when the paper's slowest component does.
    EXPECT_LE(last - first, dt + 1e-9);
    EXPECT_NEAR(last, paperTime, dt + 1e-9);
}

TEST(WindModel, ResultsDoNotDependOnTheStep) {
    // Amplitudes move linearly between retargets, so 0.01 s and 0.1 s steps agree to rounding
    // (1e4 additions of ~1e-5 m: far below 1e-9 m).
    // Relaxation integrates exactly (products of exponentials), and snaps within 1e-10 m.
    for (TransitionMode mode :
         {TransitionMode::Paper, TransitionMode::Synchronized, TransitionMode::Relaxation}) {
        WindModel fine(sea(8, 0), {mode, 3e-3, 300.0});
        WindModel coarse(sea(8, 0), {mode, 3e-3, 300.0});
        fine.setWind(14, degToRad(30));
        coarse.setWind(14, degToRad(30));
        for (int s = 0; s < 300; ++s) {
            coarse.step(0.1);
            for (int k = 0; k < 10; ++k) {
                fine.step(0.01);
            }
        }
        ASSERT_EQ(fine.components().size(), coarse.components().size());
        for (std::size_t n = 0; n < fine.components().size(); ++n) {
            EXPECT_EQ(fine.components()[n].id, coarse.components()[n].id);
            EXPECT_NEAR(fine.components()[n].wave.amplitude, coarse.components()[n].wave.amplitude,
                        1e-9);
        }
    }
}

TEST(WindModel, SurfaceIsContinuousAtAWindChange) {
    WindModel model(sea(9, 0), paper());
    model.step(12.3);
    const double t = 12.3;
    const std::vector<WaveComponent> before = model.waves();
    model.setWind(15, degToRad(60));
    const std::vector<WaveComponent> after = model.waves();
    EXPECT_GT(after.size(), before.size()); // new components exist, at amplitude 0
    for (const auto& [x, z] : {std::pair{0.0, 0.0}, {13.7, -4.2}, {-80.0, 55.0}}) {
        const SurfaceSample a = evaluateReference(before, x, z, t);
        const SurfaceSample b = evaluateReference(after, x, z, t);
        // Same amplitudes and phases for the survivors, zero for the new: equal to rounding.
        EXPECT_NEAR(a.dy, b.dy, 1e-12);
        EXPECT_NEAR(a.dx, b.dx, 1e-12);
        EXPECT_NEAR(a.dz, b.dz, 1e-12);
    }
    // One short step later the surface has moved by at most sum (|da| + a w dt) ~ O(dt).
    const double dt = 1e-4;
    model.step(dt);
    double bound = 0.0;
    for (const LiveComponent& c : model.components()) {
        bound += c.rate * dt + (c.wave.amplitude + c.rate * dt) * c.wave.w * dt;
    }
    const SurfaceSample a = evaluateReference(after, 13.7, -4.2, t);
    const SurfaceSample b = evaluateReference(model.waves(), 13.7, -4.2, t + dt);
    EXPECT_LE(std::abs(a.dy - b.dy), bound);
}

TEST(WindModel, NinetyDegreeTurnEndsCentredOnTheNewDirection) {
    WindModel model(sea(12, 0), paper(0.01));
    model.setWind(12, degToRad(90));
    ASSERT_GE(settle(model, 0.5), 0.0);
    double s = 0.0, c = 0.0, total = 0.0, far = 0.0;
    for (const LiveComponent& comp : model.components()) {
        const double e = comp.wave.amplitude * comp.wave.amplitude;
        s += e * std::sin(comp.wave.theta);
        c += e * std::cos(comp.wave.theta);
        total += e;
        if (std::abs(wrapAngle(comp.wave.theta - 0.5 * kPi)) > 0.5 * kPi) {
            far += e;
        }
    }
    // The energy-weighted mean direction; the cells are symmetric about 90 deg, so only rounding
    // of the bin centres (~1e-15 rad) separates it from 90 deg.
    EXPECT_NEAR(std::atan2(s, c), 0.5 * kPi, 1e-9);
    EXPECT_EQ(far, 0.0);
    EXPECT_GT(total, 0.0);
}

TEST(WindModel, SoakOfRandomWindChanges) {
    // 1e6 steps (2e5 in relaxation mode, whose exp() per component costs most) with a random wind
    // change every 2000 steps on average. Amplitudes stay between
    // their value at the last change and their target, so nothing can become NaN or negative.
    // In synchronized mode the variance is a convex combination of the start and the target
    // (a_j = (1 - s) a0_j + s a'_j), so it never exceeds the largest target variance seen; in paper
    // and relaxation modes old components may still be decaying while new ones have grown, so the
    // bound there is per component: sum of max(a0_j, a'_j)^2 / 2 at the last change.
    for (TransitionMode mode :
         {TransitionMode::Synchronized, TransitionMode::Paper, TransitionMode::Relaxation}) {
        SCOPED_TRACE(toString(mode));
        std::mt19937_64 random(42);
        const auto uniform = [&random] { return static_cast<double>(random() >> 11U) * 0x1.0p-53; };
        WindModel model(sea(10, 0, 8), {mode, 5e-3, 1000.0});
        double largestTarget = model.diagnostics().targetVariance;
        double bound = model.diagnostics().variance;
        long long nextChange = 0;
        bool finite = true;
        double worst = 0.0, worstBound = 0.0;
        const long long steps = mode == TransitionMode::Relaxation ? 200000 : 1000000;
        for (long long step = 0; step < steps; ++step) {
            if (step == nextChange) {
                model.setWind(30.0 * uniform(), kTwoPi * uniform());
                nextChange = step + 1 + static_cast<long long>(4000.0 * uniform());
                largestTarget = std::max(largestTarget, model.diagnostics().targetVariance);
                bound = 0.0;
                for (const LiveComponent& c : model.components()) {
                    const double a = std::max(c.wave.amplitude, c.target);
                    bound += 0.5 * a * a;
                }
            }
            model.step(0.05);
            if (step % 97 == 0) {
                const WindModelDiagnostics d = model.diagnostics();
                finite = finite && std::isfinite(d.variance) && std::isfinite(d.hs);
                worst = std::max(worst, d.variance / largestTarget);
                worstBound = std::max(worstBound, d.variance / bound);
            }
        }
        EXPECT_TRUE(finite);
        // Relative rounding slack of the sums (a few hundred terms): 1e-12.
        EXPECT_LE(worstBound, 1.0 + 1e-12);
        if (mode == TransitionMode::Synchronized) {
            EXPECT_LE(worst, 1.0 + 1e-12);
        }
        for (const LiveComponent& c : model.components()) {
            EXPECT_GE(c.wave.amplitude, 0.0);
            EXPECT_TRUE(std::isfinite(c.wave.amplitude));
        }
        RecordProperty(toString(mode) + "_peak_over_largest_target", std::to_string(worst));
        std::printf("%s: largest variance / largest target variance seen = %.6f\n",
                    toString(mode).c_str(), worst);
    }
}

TEST(WindModel, RejectsBadArguments) {
    EXPECT_THROW(WindModel(sea(10, 0), paper(0.0)), std::invalid_argument);
    EXPECT_THROW(WindModel(sea(10, 0), paper(std::nan(""))), std::invalid_argument);
    WindModel model(sea(10, 0), paper());
    EXPECT_THROW(model.setWind(-1.0, 0.0), std::invalid_argument);
    EXPECT_THROW(model.setWind(10.0, std::nan("")), std::invalid_argument);
    EXPECT_THROW(model.step(-0.1), std::invalid_argument);
}

TEST(WindModel, WindInputRateFollowsPlant1982) {
    // U = 10 m/s: C_D = 1.2e-3, u* = 0.34641 m/s; w = 1 rad/s in deep water: c = g / w = 9.8 m/s,
    // gamma = 0.04 (u*/c)^2 w = 0.04 * 1.2e-3 * 100 / 96.04 = 4.99792e-5 1/s.
    EXPECT_NEAR(windInputRate(10.0, 1.0, 1.0 / 9.8), 0.04 * 1.2e-3 * 100.0 / 96.04, 1e-18);
    // Deep water: (u*/c)^2 w = u*^2 w^3 / g^2, so doubling w multiplies gamma by 8.
    EXPECT_NEAR(windInputRate(14.0, 1.2, 1.44 / 9.8) / windInputRate(14.0, 0.6, 0.36 / 9.8), 8.0,
                1e-12);
    // Above 11 m/s the drag coefficient grows: C_D(20) = (0.49 + 1.3) 1e-3.
    EXPECT_NEAR(windInputRate(20.0, 1.0, 1.0 / 9.8), 0.04 * 1.79e-3 * 400.0 / 96.04, 1e-17);
}

TEST(WindModel, RelaxationIsExponentialWithTheWindInputTimeScale) {
    const double speedup = 500.0;
    WindModel model(sea(8, 0), {TransitionMode::Relaxation, kDefaultTransitionRate, speedup});
    model.setWind(14, 0);
    std::map<std::uint64_t, LiveComponent> start;
    for (const LiveComponent& c : model.components()) {
        start[c.id] = c;
        EXPECT_NEAR(c.relaxationRate, speedup * 0.5 * windInputRate(14.0, c.wave.w, c.wave.k),
                    1e-15);
    }
    const double t = 20.0;
    for (int s = 0; s < 200; ++s) {
        model.step(0.1);
    }
    int checked = 0;
    for (const LiveComponent& c : model.components()) {
        const LiveComponent& c0 = start[c.id];
        // a(t) = a' + (a0 - a') exp(-t / tau); 200 products of exponentials round to ~1e-14.
        const double expected =
            c0.target + (c0.wave.amplitude - c0.target) * std::exp(-c0.relaxationRate * t);
        if (std::abs(expected - c0.target) > kSettleTolerance) {
            EXPECT_NEAR(c.wave.amplitude, expected, 1e-13) << "id " << c.id;
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
    // High frequencies answer first: tau ~ w^-3 in deep water.
    ASSERT_GE(settle(model, 1.0, 1e6), 0.0);
    const ComponentSet steady = buildComponents(sea(14, 0));
    const double hsSteady = significantHeight(componentVariance(steady.components));
    EXPECT_NEAR(model.diagnostics().hs, hsSteady, 0.02 * hsSteady);
    EXPECT_EQ(model.diagnostics().dyingCount, 0);
}
