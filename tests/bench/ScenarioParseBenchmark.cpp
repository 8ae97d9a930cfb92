// Reading scenario text (app::parseScenarioText) in the worst shapes of tests/cli/ScenarioShapes.h:
// the longest valid schedules and files just under the 16 MiB cap that are flat, deep, wide or
// long. Each must be accepted or refused in time linear in its size (docs/limits.md).
#include "../cli/ScenarioShapes.h"

#include <seastate/app/scenario/ScenarioJson.h>

#include <benchmark/benchmark.h>

#include <string>

namespace {

void parseShape(benchmark::State& state, const std::string& text, bool valid) {
    bool accepted = false;
    for (auto _ : state) {
        try {
            const seastate::app::Scenario scenario =
                seastate::app::parseScenarioText(text, "shape.json");
            benchmark::DoNotOptimize(scenario.wind.data());
            accepted = true;
        } catch (const seastate::app::ScenarioError&) {
            accepted = false;
        }
    }
    if (accepted != valid) {
        state.SkipWithError(valid ? "a valid shape was refused" : "a bad shape was accepted");
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(text.size()));
    state.counters["MiB"] = static_cast<double>(text.size()) / (1 << 20);
}

} // namespace

int main(int argc, char** argv) {
    for (const seastate::test::ScenarioShape& shape : seastate::test::scenarioShapes()) {
        benchmark::RegisterBenchmark(shape.name, parseShape, seastate::test::makeShape(shape.name),
                                     shape.valid)
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
