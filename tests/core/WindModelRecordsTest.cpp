// The wind model following measured records: targets from each record's steady set, the paper's
// rule for approach, decay and creation, and a finished change equal to the new record's sea.
#include <seastate/core/common/Angles.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/measured/SpectrumText.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/wind/WindModel.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace seastate::core;

namespace {

std::shared_ptr<const MeasuredSpectrum> csv(const std::string& text, const std::string& time) {
    MeasuredSpectrum m = parseSpectrumCsv(text, "t.csv");
    m.time = time;
    return std::make_shared<const MeasuredSpectrum>(m);
}

// Two records on partly shared frequencies (0.10 and 0.12 Hz in both), turning and growing.
const auto kFirst = [] {
    return csv("f,S,dir_from_deg,spread_deg\n0.08,1,270,30\n0.10,2,270,30\n0.12,1,270,30\n",
               "2020-01-01 00:00");
};
const auto kSecond = [] {
    return csv("f,S,dir_from_deg,spread_deg\n0.10,4,300,20\n0.12,3,300,20\n0.14,1,300,20\n",
               "2020-01-01 01:00");
};

SeaParams measuredSea(std::shared_ptr<const MeasuredSpectrum> record) {
    SeaParams p;
    p.spectrum = SpectrumModel::Measured;
    p.measured = std::move(record);
    p.directions = 8;
    return p;
}

std::vector<WaveComponent> sorted(std::vector<WaveComponent> waves) {
    std::sort(waves.begin(), waves.end(), [](const WaveComponent& a, const WaveComponent& b) {
        return a.w != b.w ? a.w < b.w : a.theta < b.theta;
    });
    return waves;
}

} // namespace

TEST(WindModelRecords, FinishedChangeIsTheNewRecordsSteadySea) {
    WindModel model(measuredSea(kFirst()), TransitionParams{});
    const auto second = kSecond();
    model.setRecord(second);
    const ComponentSet steady = buildComponents(measuredSea(second));
    const WindModelDiagnostics d0 = model.diagnostics();
    EXPECT_NEAR(d0.hsTarget, diagnose(steady).hsComponents, 1e-12);
    // Cells of 0.08 Hz are not in the second record: they die.
    for (const LiveComponent& c : model.components()) {
        if (std::abs(c.wave.w - kTwoPi * 0.08) < 1e-9) {
            EXPECT_TRUE(c.dying);
            EXPECT_EQ(c.target, 0.0);
        }
    }
    // Rate da0 = 1e-3 m/s: every amplitude (< 0.5 m) has arrived after 500 s.
    for (int i = 0; i < 100; ++i) {
        model.step(5.0);
    }
    EXPECT_TRUE(model.diagnostics().settled);
    const std::vector<WaveComponent> live = sorted(model.waves());
    const std::vector<WaveComponent> want = sorted(steady.components);
    ASSERT_EQ(live.size(), want.size());
    for (std::size_t n = 0; n < live.size(); ++n) {
        EXPECT_NEAR(live[n].w, want[n].w, 1e-12);
        EXPECT_NEAR(live[n].theta, want[n].theta, 1e-12);
        EXPECT_NEAR(live[n].amplitude, want[n].amplitude, 1e-12);
        EXPECT_EQ(live[n].dw, want[n].dw);
    }
}

TEST(WindModelRecords, AmplitudesMoveAtTheRateWithoutOvershoot) {
    TransitionParams t;
    t.rate = 2e-3;
    WindModel model(measuredSea(kFirst()), t);
    model.setRecord(kSecond());
    const std::vector<LiveComponent> before = model.components();
    model.step(1.0);
    int compared = 0;
    for (const LiveComponent& b : before) {
        for (const LiveComponent& a : model.components()) {
            if (a.id != b.id) {
                continue;
            }
            const double moved = std::abs(a.wave.amplitude - b.wave.amplitude);
            EXPECT_NEAR(moved, std::min(std::abs(b.target - b.wave.amplitude), 2e-3), 1e-15);
            ++compared;
        }
    }
    // Only components that reached 0 while dying are gone.
    EXPECT_EQ(compared + static_cast<int>(std::count_if(before.begin(), before.end(),
                                                        [](const LiveComponent& c) {
                                                            return c.dying &&
                                                                   c.wave.amplitude <= 2e-3;
                                                        })),
              static_cast<int>(before.size()));
}

TEST(WindModelRecords, WindChangesDoNotRetargetAMeasuredSea) {
    WindModel model(measuredSea(kFirst()), TransitionParams{});
    const WindModelDiagnostics before = model.diagnostics();
    model.setWind(20.0, 1.0);
    const WindModelDiagnostics after = model.diagnostics();
    EXPECT_EQ(after.targetVariance, before.targetVariance);
    EXPECT_EQ(after.componentCount, before.componentCount);
    EXPECT_EQ(model.windSpeed(), 20.0);
    SeaParams pm;
    WindModel wind(pm, TransitionParams{});
    EXPECT_THROW(wind.setRecord(kSecond()), std::invalid_argument);
}

TEST(WindModelRecords, ScenarioScheduleStepsThroughRecords) {
    Scenario s;
    s.sea.spectrum = SpectrumModel::Measured;
    s.measured.file = "t.csv";
    s.measured.records = {kFirst(), kSecond()};
    s.sea.directions = 8;
    s.wind = {WindPoint{}, WindPoint{}};
    s.wind[0].record = "2020-01-01 00:00";
    s.wind[1].time = 30.0;
    s.wind[1].record = "2020-01-01 01:00";
    SessionParams params;
    params.maxStep = 0.5;
    SeaSession sim(s, params);
    const double hs1 = diagnose(buildComponents(measuredSea(kFirst()))).hsComponents;
    const double hs2 = diagnose(buildComponents(measuredSea(kSecond()))).hsComponents;
    sim.advanceTo(29.0);
    EXPECT_NEAR(sim.model().diagnostics().hs, hs1, 1e-12);
    sim.advanceTo(30.0);
    EXPECT_NEAR(sim.model().diagnostics().hsTarget, hs2, 1e-12);
    sim.advanceTo(600.0);
    EXPECT_NEAR(sim.model().diagnostics().hs, hs2, 1e-12);

    s.wind[1].record = "2020-01-01 02:00";
    EXPECT_THROW(s.validate(), ScenarioValueError);
    try {
        s.validate();
    } catch (const ScenarioValueError& error) {
        EXPECT_EQ(error.keyPath(), "wind[1].record");
    }
}
