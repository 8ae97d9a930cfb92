// `seastate probe`: the displacement of one rest point over time, by the fast point evaluator
// (or the reference evaluator with --reference; --check-reference compares the two).
#include "Commands.h"
#include "ModelOptions.h"
#include "TextOutput.h"
#include "UsageError.h"

#include <seastate/core/ReferenceEvaluator.h>
#include <seastate/core/SurfaceEvaluator.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace seastate::app {
namespace {

struct ProbeOptions {
    ModelOptions model;
    double x0 = 0.0, z0 = 0.0; ///< rest point (m)
    double t0 = 0.0;           ///< first time (s)
    double duration = 60.0;    ///< (s)
    double dt = 0.1;           ///< (s)
    std::string format;
    bool reference = false;      ///< evaluate with the reference evaluator
    bool checkReference = false; ///< evaluate with both and fail when they differ
};

// The fast path's accuracy contract against the reference (docs/evaluator.md): 1e-5 m.
constexpr double kAgreement = 1e-5;

constexpr double kMaxSamples = 1e7;

void run(const ProbeOptions& o) {
    const core::ComponentSet set = core::buildComponents(o.model.toSeaParams());
    for (const auto& [name, value] : {std::pair{"--x0", o.x0}, {"--z0", o.z0}, {"--t0", o.t0}}) {
        if (!std::isfinite(value) || std::abs(value) > 1e9) {
            throw UsageError(std::string(name) + " must be a finite number in [-1e9, 1e9] (got " +
                             formatNumber(value) + ")");
        }
    }
    if (!std::isfinite(o.duration) || o.duration < 0.0) {
        throw UsageError("--duration must be a finite number >= 0 s (got " +
                         formatNumber(o.duration) + ")");
    }
    if (!std::isfinite(o.dt) || !(o.dt > 0.0)) {
        throw UsageError("--dt must be a finite number > 0 s (got " + formatNumber(o.dt) + ")");
    }
    const double steps = std::floor(o.duration / o.dt * (1.0 + 1e-12));
    if (steps + 1.0 > kMaxSamples) {
        throw UsageError("--duration / --dt gives " + formatNumber(steps + 1.0) +
                         " samples; at most 1e7 are allowed");
    }
    std::vector<double> t, dx, dy, dz;
    for (auto* values : {&t, &dx, &dy, &dz}) {
        values->reserve(static_cast<std::size_t>(steps) + 1);
    }
    core::SurfaceEvaluator evaluator(core::EvaluatorParams{1, 1.0});
    double largest = 0.0; // largest |fast - reference| (m) with --check-reference
    for (long long i = 0; i <= static_cast<long long>(steps); ++i) {
        const double time = o.t0 + static_cast<double>(i) * o.dt;
        double sample[3] = {};
        if (o.reference || o.checkReference) {
            const core::SurfaceSample s = core::evaluateReference(set.components, o.x0, o.z0, time);
            sample[0] = s.dx;
            sample[1] = s.dy;
            sample[2] = s.dz;
        }
        if (!o.reference) {
            float f[3] = {};
            evaluator.evaluatePoints(set.components, &o.x0, &o.z0, 1, time, core::kDisplacement,
                                     core::SurfaceOutput{&f[0], &f[1], &f[2]});
            for (int j = 0; j < 3; ++j) {
                largest = std::max(largest, std::abs(f[j] - sample[j]));
                sample[j] = f[j];
            }
        }
        t.push_back(time);
        dx.push_back(sample[0]);
        dy.push_back(sample[1]);
        dz.push_back(sample[2]);
    }
    if (o.checkReference && !(largest <= kAgreement)) {
        throw std::runtime_error("the fast evaluator differs from the reference by " +
                                 formatNumber(largest) + " m (more than 1e-5 m)");
    }
    // Streamed in chunks: the output may be 1e7 rows, far more than it should take to hold.
    StdoutWriter out;
    if (parseFormat(o.format) == Format::Json) {
        out.text() +=
            "{\"x0\": " + nlohmann::json(o.x0).dump() + ", \"z0\": " + nlohmann::json(o.z0).dump();
        for (const auto& [name, values] :
             {std::pair{"t", &t}, {"dx", &dx}, {"dy", &dy}, {"dz", &dz}}) {
            out.text() += std::string(",\n \"") + name + "\": [";
            for (std::size_t i = 0; i < values->size(); ++i) {
                out.text() += (i == 0 ? "" : ", ") + nlohmann::json((*values)[i]).dump();
                out.flushIfFull();
            }
            out.text() += "]";
        }
        out.text() += "}\n";
    } else {
        out.text() += "t,dx,dy,dz\n";
        for (std::size_t i = 0; i < t.size(); ++i) {
            for (const double value : {t[i], dx[i], dy[i], dz[i]}) {
                out.text() += formatNumber(value);
                out.text() += ',';
            }
            out.text().back() = '\n';
            out.flushIfFull();
        }
    }
    out.flush();
}

} // namespace

void addProbeCommand(CLI::App& app) {
    auto options = std::make_shared<ProbeOptions>();
    CLI::App* command = app.add_subcommand(
        "probe",
        "Displacement (dx, dy, dz) of one rest point over time (m), CSV header t,dx,dy,dz");
    options->model.addModelOptions(*command);
    command->add_option("--x0", options->x0, "Rest point x (m)")->capture_default_str();
    command->add_option("--z0", options->z0, "Rest point z (m)")->capture_default_str();
    command->add_option("--t0", options->t0, "First time (s)")->capture_default_str();
    command->add_option("--duration", options->duration, "Time span (s)")->capture_default_str();
    command->add_option("--dt", options->dt, "Time step (s), > 0")->capture_default_str();
    command->add_flag("--reference", options->reference,
                      "Evaluate with the plain double-precision reference evaluator");
    command->add_flag("--check-reference", options->checkReference,
                      "Also evaluate with the reference; fail (exit 1) when any value differs by "
                      "more than 1e-5 m");
    addFormatOption(*command, options->format, {Format::Csv, Format::Json});
    command->callback([options] { run(*options); });
}

} // namespace seastate::app
