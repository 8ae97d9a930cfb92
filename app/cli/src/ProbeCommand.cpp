// `seastate probe`: the surface over time at points. By default the displacement of rest points
// (Lagrangian: a marked water particle); with --gauge the elevation at fixed positions (Eulerian:
// a wave gauge or a moored buoy, docs/gauges.md). The sea is the model options' steady sea or a
// scenario's session (--scenario), so a record can run through a wind transition.
#include <seastate/app/cli/Commands.h>
#include <seastate/app/cli/JsonText.h>
#include <seastate/app/cli/ModelOptions.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/records/WaveGauge.h>
#include <seastate/core/session/SeaSession.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

namespace seastate::app {
namespace {

struct ProbeOptions {
    ModelOptions model;
    double x0 = 0.0, z0 = 0.0;   ///< rest point (m)
    std::vector<std::string> at; ///< "X,Z" points (m)
    bool gauge = false;          ///< Eulerian: fixed positions instead of rest points
    std::string scenario;        ///< scenario file; empty = the model options' steady sea
    double t0 = 0.0;             ///< first time (s)
    double duration = 60.0;      ///< (s)
    double dt = 0.1;             ///< (s)
    std::string format;
    int digits = core::limits::kDefaultPrecision; ///< --precision of the CSV
    bool reference = false;                       ///< evaluate with the reference evaluator
    bool checkReference = false;                  ///< evaluate with both and fail when they differ
};

// The fast path's accuracy contract against the reference (docs/evaluator.md): 1e-5 m.
constexpr double kAgreement = 1e-5;

/// Values (samples times points) a probe may hold: 1e7 rows of one point as before.
constexpr double kMaxValues = 1e7;

struct Point {
    double x = 0.0; ///< (m)
    double z = 0.0; ///< (m)
};

void requireCoordinate(const std::string& name, double value) {
    if (!std::isfinite(value) || std::abs(value) > 1e9) {
        throw UsageError(name + " must be a finite number in [-1e9, 1e9] (got " +
                         formatNumber(value) + ")");
    }
}

/// "X,Z" (m) of --at; throws UsageError quoting the text.
Point parsePoint(const std::string& text) {
    const std::string usage =
        "--at expects X,Z in metres, such as 100,-20 (got " + core::quoteToken(text) + ")";
    const auto comma = text.find(',');
    if (comma == std::string::npos) {
        throw UsageError(usage);
    }
    Point p;
    for (const auto& [part, value] :
         {std::pair{text.substr(0, comma), &p.x}, {text.substr(comma + 1), &p.z}}) {
        // Plain decimals, like every other number SeaState reads (no 0x10, no inf).
        const std::size_t first = part.find_first_not_of(" \t");
        const std::size_t last = part.find_last_not_of(" \t");
        const std::string word =
            first == std::string::npos ? "" : part.substr(first, last - first + 1);
        if (word == "nan" || word == "inf" || word == "-inf" || word == "+inf") {
            *value = word == "nan" ? std::nan("") : word == "-inf" ? -HUGE_VAL : HUGE_VAL;
        } else if (!core::readDecimal(word, *value)) {
            throw UsageError(usage);
        }
        requireCoordinate("--at", *value);
    }
    return p;
}

/// The points: every --at, else the one rest point --x0, --z0.
std::vector<Point> probePoints(const ProbeOptions& o) {
    if (o.at.empty()) {
        if (o.gauge) {
            throw UsageError("--gauge needs the gauge positions: --at X,Z (one per gauge)");
        }
        requireCoordinate("--x0", o.x0);
        requireCoordinate("--z0", o.z0);
        return {{o.x0, o.z0}};
    }
    if (o.at.size() > static_cast<std::size_t>(core::limits::kProbePoints.hi)) {
        throw UsageError("--at is given " + std::to_string(o.at.size()) + " times; at most " +
                         std::to_string(core::limits::kProbePoints.hi) + " points are allowed");
    }
    std::vector<Point> points;
    points.reserve(o.at.size());
    for (const std::string& text : o.at) {
        points.push_back(parsePoint(text));
    }
    return points;
}

/// The sea over time: the steady sea of the model options, or a scenario's session from t = 0.
class ProbeSea {
public:
    explicit ProbeSea(const ProbeOptions& o) {
        if (o.scenario.empty()) {
            m_set = core::buildComponents(o.model.toSeaParams());
            return;
        }
        o.model.refuseWithScenario();
        m_session.emplace(loadScenarioFile(o.scenario));
    }
    /// The components at time t (s), non-decreasing from call to call.
    const std::vector<core::WaveComponent>& at(double t) {
        if (!m_session) {
            return m_set->components;
        }
        m_session->advanceTo(t);
        return m_session->waves();
    }

private:
    std::optional<core::ComponentSet> m_set;
    std::optional<core::SeaSession> m_session;
};

/// Named columns of numbers, the first one t.
using Record = ColumnRecord;

/// Sample count of the time options; throws UsageError for a bad range.
long long sampleCount(const ProbeOptions& o, std::size_t points) {
    const bool session = !o.scenario.empty();
    const core::limits::RealRange t0Range =
        session ? core::limits::kProbeScenarioTime : core::limits::RealRange{-1e9, 1e9};
    if (!std::isfinite(o.t0) || !t0Range.contains(o.t0)) {
        throw UsageError("--t0 must be a finite number in " + core::limits::toString(t0Range) +
                         (session ? " s with --scenario" : " s") + " (got " + formatNumber(o.t0) +
                         ")");
    }
    if (!std::isfinite(o.duration) || o.duration < 0.0) {
        throw UsageError("--duration must be a finite number >= 0 s (got " +
                         formatNumber(o.duration) + ")");
    }
    if (!std::isfinite(o.dt) || !(o.dt > 0.0)) {
        throw UsageError("--dt must be a finite number > 0 s (got " + formatNumber(o.dt) + ")");
    }
    if (session && !core::limits::kProbeScenarioTime.contains(o.t0 + o.duration)) {
        throw UsageError("--t0 + --duration must be at most " +
                         core::limits::bound(core::limits::kProbeScenarioTime.hi) +
                         " s with --scenario (the session is stepped every " +
                         formatNumber(core::kDefaultSessionStep) + " s from 0)");
    }
    const double steps = std::floor(o.duration / o.dt * (1.0 + 1e-12));
    const double values = (steps + 1.0) * static_cast<double>(points);
    if (values > kMaxValues) {
        throw UsageError("--duration / --dt gives " + formatNumber(steps + 1.0) + " samples of " +
                         std::to_string(points) + " point(s); at most 1e7 values are allowed");
    }
    return static_cast<long long>(steps) + 1;
}

/// Column names: "dx" or, for several points, "dx_1", "dx_2", ... (1-based, in --at order).
std::string columnName(const std::string& quantity, std::size_t point, bool numbered) {
    return numbered ? quantity + "_" + std::to_string(point + 1) : quantity;
}

void addColumns(Record& r, const std::vector<Column>& quantities, std::size_t points,
                bool numbered) {
    r.columns.push_back({"t", "s"});
    for (std::size_t p = 0; p < points; ++p) {
        for (const Column& q : quantities) {
            r.columns.push_back({columnName(q.name, p, numbered), q.unit});
        }
    }
    r.values.resize(r.columns.size());
}

/// The Lagrangian record: dx, dy, dz of each rest point.
Record restPointRecord(const ProbeOptions& o, const std::vector<Point>& points, long long samples,
                       ProbeSea& sea) {
    Record r;
    addColumns(r, {{"dx", "m"}, {"dy", "m"}, {"dz", "m"}}, points.size(), !o.at.empty());
    std::vector<double> x0, z0;
    x0.reserve(points.size());
    z0.reserve(points.size());
    for (const Point& p : points) {
        x0.push_back(p.x);
        z0.push_back(p.z);
    }
    const std::size_t n = points.size();
    std::vector<float> fast(3 * n);
    core::SurfaceEvaluator evaluator(core::EvaluatorParams{1, 1.0});
    double largest = 0.0; // largest |fast - reference| (m) with --check-reference
    for (long long i = 0; i < samples; ++i) {
        const double time = o.t0 + static_cast<double>(i) * o.dt;
        const std::vector<core::WaveComponent>& waves = sea.at(time);
        if (!o.reference) {
            evaluator.evaluatePoints(waves, x0.data(), z0.data(), n, time, core::kDisplacement,
                                     core::SurfaceOutput{&fast[0], &fast[n], &fast[2 * n]});
        }
        r.values[0].push_back(time);
        for (std::size_t p = 0; p < n; ++p) {
            double sample[3] = {fast[p], fast[n + p], fast[2 * n + p]};
            if (o.reference || o.checkReference) {
                const core::SurfaceSample s = core::evaluateReference(waves, x0[p], z0[p], time);
                const double exact[3] = {s.dx, s.dy, s.dz};
                for (int j = 0; j < 3; ++j) {
                    largest = std::max(largest, std::abs(sample[j] - exact[j]));
                    sample[j] = o.reference ? exact[j] : sample[j];
                }
            }
            for (int j = 0; j < 3; ++j) {
                r.values[1 + 3 * p + static_cast<std::size_t>(j)].push_back(sample[j]);
            }
        }
    }
    if (o.checkReference && !(largest <= kAgreement)) {
        throw std::runtime_error("the fast evaluator differs from the reference by " +
                                 formatNumber(largest) + " m (more than 1e-5 m)");
    }
    return r;
}

/// Why a gauge has no reading, as one line.
std::string gaugeFailure(std::size_t index, const Point& p, double t,
                         const core::GaugeReading& reading) {
    return "gauge " + std::to_string(index + 1) + " at (" + formatNumber(p.x) + ", " +
           formatNumber(p.z) + ") m, t = " + formatNumber(t) + " s: no rest point found in " +
           std::to_string(reading.iterations) + " Newton steps nor by bracketing (residual " +
           formatNumber(reading.residual) + " m)";
}

/// The Eulerian record: eta (the highest surface crossing), the horizontal displacement of the
/// particle there, and 1 in `folded` where the surface folds over the gauge (several crossings).
Record gaugeRecord(const ProbeOptions& o, const std::vector<Point>& points, long long samples,
                   ProbeSea& sea) {
    Record r;
    addColumns(r, {{"eta", "m"}, {"dx", "m"}, {"dz", "m"}, {"folded", ""}}, points.size(), true);
    std::vector<core::WaveGauge> gauges;
    gauges.reserve(points.size());
    for (const Point& p : points) {
        gauges.emplace_back(p.x, p.z);
    }
    for (long long i = 0; i < samples; ++i) {
        const double time = o.t0 + static_cast<double>(i) * o.dt;
        const std::vector<core::WaveComponent>& waves = sea.at(time);
        r.values[0].push_back(time);
        for (std::size_t p = 0; p < gauges.size(); ++p) {
            const core::GaugeReading reading = gauges[p].read(waves, time);
            if (reading.status == core::GaugeStatus::NotConverged) {
                throw std::runtime_error(gaugeFailure(p, points[p], time, reading));
            }
            r.values[1 + 4 * p].push_back(reading.sample.dy);
            r.values[2 + 4 * p].push_back(reading.sample.dx);
            r.values[3 + 4 * p].push_back(reading.sample.dz);
            r.values[4 + 4 * p].push_back(reading.status == core::GaugeStatus::Folded ? 1.0 : 0.0);
        }
    }
    return r;
}

/// The JSON form's leading keys: x0 and z0 for the single rest point (as before), else the list.
std::string recordHeader(const ProbeOptions& o, const std::vector<Point>& points) {
    if (o.at.empty()) {
        return "{\"x0\": " + nlohmann::json(points[0].x).dump() +
               ", \"z0\": " + nlohmann::json(points[0].z).dump();
    }
    nlohmann::json list = nlohmann::json::array();
    for (const Point& p : points) {
        list.push_back(o.gauge ? nlohmann::json{{"x", p.x}, {"z", p.z}}
                               : nlohmann::json{{"x0", p.x}, {"z0", p.z}});
    }
    return std::string("{\"") + (o.gauge ? "gauges" : "points") + "\": " + list.dump();
}

void run(const ProbeOptions& o) {
    const Format format = parseFormat(o.format);
    const std::vector<Point> points = probePoints(o);
    const long long samples = sampleCount(o, points.size());
    ProbeSea sea(o);
    Record record =
        o.gauge ? gaugeRecord(o, points, samples, sea) : restPointRecord(o, points, samples, sea);
    record.jsonHeader = recordHeader(o, points);
    const std::string x = o.gauge ? "x" : "x0";
    const std::string z = o.gauge ? "z" : "z0";
    record.headerUnits.push_back({x, "m"});
    record.headerUnits.push_back({z, "m"});
    // Streamed in chunks: the output may be 1e7 values.
    writeColumnRecord(record, format, o.digits);
}

} // namespace

void addProbeCommand(CLI::App& app) {
    auto options = std::make_shared<ProbeOptions>();
    CLI::App* command = app.add_subcommand(
        "probe", "The surface over time at points. Default: the displacement of one rest point "
                 "(Lagrangian), CSV header t (s),dx (m),dy (m),dz (m). --gauge: the elevation at "
                 "fixed positions (Eulerian, a wave gauge), columns t, eta_1, dx_1, dz_1, "
                 "folded_1, ...");
    options->model.addModelOptions(*command);
    auto* x0 = command->add_option("--x0", options->x0, "Rest point x (m)")->capture_default_str();
    auto* z0 = command->add_option("--z0", options->z0, "Rest point z (m)")->capture_default_str();
    command
        ->add_option("--at", options->at,
                     "A point X,Z (m), repeatable (up to 1000): a rest point, or with --gauge a "
                     "gauge position; columns get the point's number, dx_1, dy_1, ...")
        ->excludes(x0)
        ->excludes(z0);
    auto* gauge = command->add_flag(
        "--gauge", options->gauge,
        "Eulerian wave gauges at the --at positions: the elevation eta and the horizontal "
        "displacement (dx, dz) of the water found there, by inverting the horizontal map in "
        "double precision; where the surface folds over a gauge, eta is its highest crossing "
        "(what a wire gauge measures) and folded_N is 1");
    command->add_option("--scenario", options->scenario,
                        "Scenario file (JSON): the sea of its session from t = 0 (wind schedule, "
                        "transitions) instead of the model options, which it excludes");
    command->add_option("--t0", options->t0, "First time (s)")->capture_default_str();
    command->add_option("--duration", options->duration, "Time span (s)")->capture_default_str();
    command->add_option("--dt", options->dt, "Time step (s), > 0")->capture_default_str();
    command
        ->add_flag("--reference", options->reference,
                   "Evaluate with the plain double-precision reference evaluator")
        ->excludes(gauge);
    command
        ->add_flag("--check-reference", options->checkReference,
                   "Also evaluate with the reference; fail (exit 1) when any value differs by "
                   "more than 1e-5 m")
        ->excludes(gauge);
    addFormatOption(*command, options->format, {Format::Csv, Format::Json});
    addPrecisionOption(*command, options->digits);
    command->callback([options] { run(*options); });
}

} // namespace seastate::app
