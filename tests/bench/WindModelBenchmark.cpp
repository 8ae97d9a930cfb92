// The wind model's retarget (WindModel::setWind) when the wind turns: the worst case is the most
// directions (1024) in the widest band (class 6, 20 frequencies) with a wind turning 90 degrees
// in small steps, so every step keeps, kills and creates cells. Reports time per setWind + step.
#include <seastate/core/common/Angles.h>
#include <seastate/core/wind/WindModel.h>

#include <benchmark/benchmark.h>

namespace {

using namespace seastate::core;

/// One retarget per iteration, as `seastate transition` does every 0.1 s during a direction ramp:
/// after the first 20 degrees of a turn in 1-degree steps (each followed by 0.1 s), the wind
/// swings between 20 and 21 degrees, so every iteration sees about the same pool.
void turningWind(benchmark::State& state) {
    SeaParams sea;
    sea.windSpeed = 30.0; // class 6
    sea.directions = static_cast<int>(state.range(0));
    sea.seed = 3;
    WindModel model(sea, TransitionParams{});
    for (int deg = 1; deg <= 20; ++deg) {
        model.setWind(sea.windSpeed, degToRad(deg));
        model.step(0.1);
    }
    double deg = 20.0;
    for (auto _ : state) {
        deg = deg == 20.0 ? 21.0 : 20.0;
        model.setWind(sea.windSpeed, degToRad(deg));
        model.step(0.1);
        benchmark::DoNotOptimize(model.components().data());
    }
    state.counters["components"] = static_cast<double>(model.components().size());
    state.counters["directions"] = static_cast<double>(sea.directions);
}

} // namespace

BENCHMARK(turningWind)->Arg(256)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
