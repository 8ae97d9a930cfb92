// `seastate kinematics`: water particle velocity, acceleration and dynamic pressure below the
// surface over time, at fixed points (Eulerian, default) or of the particles with given rest
// positions (--lagrangian), from core::Kinematics (docs/model.md, "Kinematics below the
// surface").
#include <seastate/app/cli/Commands.h>
#include <seastate/app/cli/JsonText.h>
#include <seastate/app/cli/KinematicsVolumeOutput.h>
#include <seastate/app/cli/ModelOptions.h>
#include <seastate/app/cli/NameOption.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace seastate::app {
namespace {

struct KinematicsOptions {
    ModelOptions model;
    std::vector<std::string> at;     ///< "X,Y,Z" points (m)
    std::vector<std::string> column; ///< "X,Z,DEPTH,N" vertical lines of points
    double t0 = 0.0;                 ///< first time (s)
    double duration = 60.0;          ///< (s)
    double dt = 0.1;                 ///< (s)
    bool lagrangian = false;         ///< rest positions of particles instead of fixed points
    bool wheeler = false;            ///< Wheeler stretching of the Eulerian column
    double density = core::kSeaWaterDensity; ///< (kg/m^3)
    std::string format;
    VolumeCliOptions volume;                      ///< --volume DIR and its options
    int digits = core::limits::kDefaultPrecision; ///< --precision of the CSV
};

/// Values (samples times points times columns) a record may hold, as for `seastate probe`.
constexpr double kMaxValues = 1e7;

using Point = std::array<double, 3>; ///< (m)

/// The per-point quantities, in column order; Eulerian records add `dry`.
const std::vector<Column> kQuantities{{"u", "m/s"},    {"v", "m/s"},    {"w", "m/s"},
                                      {"ax", "m/s^2"}, {"ay", "m/s^2"}, {"az", "m/s^2"},
                                      {"p_dyn", "Pa"}};

/// A plain decimal (no 0x10, no inf), as every number SeaState reads.
bool readPart(const std::string& part, double& value) {
    const std::size_t first = part.find_first_not_of(" \t");
    const std::size_t last = part.find_last_not_of(" \t");
    const std::string word = first == std::string::npos ? "" : part.substr(first, last - first + 1);
    return core::readDecimal(word, value);
}

/// `count` comma-separated plain decimals; false when the text has another shape.
bool readNumbers(const std::string& text, std::size_t count, std::vector<double>& out) {
    out.clear();
    std::size_t start = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t comma = text.find(',', start);
        if ((i + 1 < count) != (comma != std::string::npos)) {
            return false;
        }
        double value = 0.0;
        if (!readPart(text.substr(start, i + 1 < count ? comma - start : std::string::npos),
                      value)) {
            return false;
        }
        out.push_back(value);
        start = comma + 1;
    }
    return true;
}

/// The N points of --column X,Z,DEPTH,N: from the mean level (y = 0) down to y = -DEPTH, evenly
/// spaced; throws UsageError quoting the text.
std::vector<Point> parseColumn(const std::string& text, double depth) {
    const std::string usage = "--column expects X,Z,DEPTH,N: N points (2 to 1000) from the mean "
                              "level down to DEPTH metres below it, such as 0,0,20,11 (got " +
                              core::quoteToken(text) + ")";
    std::vector<double> v;
    if (!readNumbers(text, 4, v)) {
        throw UsageError(usage);
    }
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || std::abs(v[0]) > 1e9 ||
        std::abs(v[1]) > 1e9) {
        throw UsageError(usage + "; X and Z finite numbers in [-1e9, 1e9]");
    }
    if (!(v[2] > 0.0) || !std::isfinite(v[2])) {
        throw UsageError(usage + "; DEPTH a finite number > 0");
    }
    if (v[2] > depth) {
        throw UsageError("--column " + core::quoteToken(text) + ": DEPTH " + formatNumber(v[2]) +
                         " m reaches below the bed (depth " + formatNumber(depth) + " m)");
    }
    if (v[3] != std::floor(v[3]) || v[3] < 2.0 || v[3] > core::limits::kProbePoints.hi) {
        throw UsageError(usage + "; N a whole number in [2, " +
                         std::to_string(core::limits::kProbePoints.hi) + "]");
    }
    const auto n = static_cast<std::size_t>(v[3]);
    std::vector<Point> points;
    for (std::size_t i = 0; i < n; ++i) {
        // The last point is -DEPTH exactly, not a rounded sum.
        const double y =
            i + 1 == n ? -v[2] : -v[2] * static_cast<double>(i) / static_cast<double>(n - 1);
        points.push_back({v[0], y, v[1]});
    }
    return points;
}

/// "X,Y,Z" (m) of --at; throws UsageError quoting the text.
Point parsePoint(const std::string& text) {
    const std::string usage = "--at expects X,Y,Z in metres (Y up, <= 0 below the mean level), "
                              "such as 10,-5,0 (got " +
                              core::quoteToken(text) + ")";
    Point p{};
    std::size_t start = 0;
    for (std::size_t i = 0; i < 3; ++i) {
        const std::size_t comma = text.find(',', start);
        if ((i < 2) != (comma != std::string::npos)) {
            throw UsageError(usage);
        }
        const std::string part = text.substr(start, i < 2 ? comma - start : std::string::npos);
        if (!readPart(part, p[i]) || !std::isfinite(p[i]) || std::abs(p[i]) > 1e9) {
            throw UsageError(usage + "; each coordinate a finite number in [-1e9, 1e9]");
        }
        start = comma + 1;
    }
    return p;
}

/// Every --at, checked against the bed (and the mean level for rest positions).
std::vector<Point> kinematicsPoints(const KinematicsOptions& o, double depth) {
    if (o.at.empty() && o.column.empty()) {
        throw UsageError("kinematics needs the points: --at X,Y,Z or --column X,Z,DEPTH,N "
                         "(repeatable)");
    }
    const auto limit = static_cast<std::size_t>(core::limits::kProbePoints.hi);
    if (o.at.size() > limit) {
        throw UsageError("--at is given " + std::to_string(o.at.size()) + " times; at most " +
                         std::to_string(limit) + " points are allowed");
    }
    std::vector<Point> points;
    for (const std::string& text : o.at) {
        const Point p = parsePoint(text);
        if (p[1] < -depth) {
            throw UsageError("--at " + core::quoteToken(text) + ": Y = " + formatNumber(p[1]) +
                             " m is below the bed (depth " + formatNumber(depth) + " m)");
        }
        if (o.lagrangian && p[1] > 0.0) {
            throw UsageError("--at " + core::quoteToken(text) + ": Y = " + formatNumber(p[1]) +
                             " m is above the mean level; with --lagrangian a point is a rest "
                             "position, Y <= 0");
        }
        points.push_back(p);
    }
    for (const std::string& text : o.column) {
        const std::vector<Point> line = parseColumn(text, depth);
        if (points.size() + line.size() > limit) {
            throw UsageError("--at and --column give more than " + std::to_string(limit) +
                             " points");
        }
        points.insert(points.end(), line.begin(), line.end());
    }
    return points;
}

/// Sample count of the time options; throws UsageError for a bad range.
long long sampleCount(const KinematicsOptions& o, std::size_t valuesPerSample) {
    if (!std::isfinite(o.t0) || std::abs(o.t0) > 1e9) {
        throw UsageError("--t0 must be a finite number in [-1e9, 1e9] s (got " +
                         formatNumber(o.t0) + ")");
    }
    if (!std::isfinite(o.duration) || o.duration < 0.0) {
        throw UsageError("--duration must be a finite number >= 0 s (got " +
                         formatNumber(o.duration) + ")");
    }
    if (!std::isfinite(o.dt) || !(o.dt > 0.0)) {
        throw UsageError("--dt must be a finite number > 0 s (got " + formatNumber(o.dt) + ")");
    }
    const double steps = std::floor(o.duration / o.dt * (1.0 + 1e-12));
    const double values = (steps + 1.0) * static_cast<double>(valuesPerSample);
    if (values > kMaxValues) {
        throw UsageError("--duration / --dt gives " + formatNumber(steps + 1.0) + " samples of " +
                         std::to_string(valuesPerSample) +
                         " values; at most 1e7 values are allowed");
    }
    return static_cast<long long>(steps) + 1;
}

/// The JSON form's leading keys: the description and the points.
std::string recordHeader(const KinematicsOptions& o, const std::vector<Point>& points) {
    std::string out = "{\"description\": ";
    appendJsonString(out, o.lagrangian ? "lagrangian" : "eulerian");
    out += ", \"stretching\": ";
    appendJsonString(out, o.wheeler ? "wheeler" : "none");
    out += ", \"density\": ";
    appendJsonNumber(out, o.density);
    out += ", \"points\": [";
    for (std::size_t i = 0; i < points.size(); ++i) {
        out += i == 0 ? "{" : ", {";
        const char* names[3] = {"x", "y", "z"};
        for (std::size_t j = 0; j < 3; ++j) {
            out += j == 0 ? "" : ", ";
            appendJsonKey(out, std::string(names[j]) + (o.lagrangian ? "0" : ""));
            appendJsonNumber(out, points[i][j]);
        }
        out += "}";
    }
    return out + "]";
}

void run(const KinematicsOptions& o) {
    const Format format = parseFormat(o.format);
    const core::SeaParams sea = o.model.toSeaParams();
    if (!core::kDensityRange.contains(o.density) || !std::isfinite(o.density)) {
        throw UsageError("--density must be in " + core::limits::toString(core::kDensityRange) +
                         " kg/m^3 (got " + formatNumber(o.density) + ")");
    }
    if (!o.volume.out.empty()) {
        (void)sampleCount(o, 1);
        core::KinematicsParams params;
        params.gravity = sea.gravity;
        params.depth = sea.depth;
        params.density = o.density;
        params.wheeler = o.wheeler;
        writeKinematicsVolume(o.volume, sea, params, o.t0, o.duration, o.dt);
        return;
    }
    if (!o.volume.area.empty() || !o.volume.cells.empty() || !o.volume.depth.empty() ||
        o.volume.force) {
        throw UsageError("--area, --cells, --volume-depth and --force need --volume DIR");
    }
    const std::vector<Point> points = kinematicsPoints(o, sea.depth);
    const std::size_t perPoint = kQuantities.size() + (o.lagrangian ? 0 : 1);
    const long long samples = sampleCount(o, points.size() * perPoint);
    core::KinematicsParams params;
    params.gravity = sea.gravity;
    params.depth = sea.depth;
    params.density = o.density;
    params.wheeler = o.wheeler;
    const core::Kinematics kinematics(core::buildComponents(sea).components, params);

    ColumnRecord record;
    record.columns.push_back({"t", "s"});
    for (std::size_t p = 0; p < points.size(); ++p) {
        for (const Column& q : kQuantities) {
            record.columns.push_back({q.name + "_" + std::to_string(p + 1), q.unit});
        }
        if (!o.lagrangian) {
            record.columns.push_back({"dry_" + std::to_string(p + 1), ""});
        }
    }
    // Held whole before anything is written (the JSON form is by column), then streamed.
    std::vector<std::vector<double>>& columns = record.values;
    columns.resize(record.columns.size());
    for (std::vector<double>& column : columns) {
        column.reserve(static_cast<std::size_t>(samples));
    }
    for (long long i = 0; i < samples; ++i) {
        const double time = o.t0 + static_cast<double>(i) * o.dt;
        columns[0].push_back(time);
        for (std::size_t p = 0; p < points.size(); ++p) {
            const Point& at = points[p];
            const core::KinematicsSample s = o.lagrangian
                                                 ? kinematics.ofParticle(at[0], at[1], at[2], time)
                                                 : kinematics.atPoint(at[0], at[1], at[2], time);
            const double values[8] = {s.velocity[0],     s.velocity[1],     s.velocity[2],
                                      s.acceleration[0], s.acceleration[1], s.acceleration[2],
                                      s.dynamicPressure, s.wet ? 0.0 : 1.0};
            for (std::size_t j = 0; j < perPoint; ++j) {
                columns[1 + p * perPoint + j].push_back(values[j]);
            }
        }
    }
    record.jsonHeader = recordHeader(o, points);
    const char* origin = o.lagrangian ? "0" : "";
    record.headerUnits = {{"density", "kg/m^3"},
                          {std::string("x") + origin, "m"},
                          {std::string("y") + origin, "m"},
                          {std::string("z") + origin, "m"}};
    writeColumnRecord(record, format, o.digits);
}

} // namespace

void addKinematicsCommand(CLI::App& app) {
    auto options = std::make_shared<KinematicsOptions>();
    CLI::App* command = app.add_subcommand(
        "kinematics",
        "Water particle velocity (m/s), acceleration (m/s^2) and dynamic pressure (Pa) below the "
        "surface over time, linear theory from the sea's components: at fixed points (Eulerian), "
        "or of the particles with the given rest positions (--lagrangian). Columns t, then per "
        "point u_N,v_N,w_N (m/s, along x, y up, z), ax_N,ay_N,az_N (m/s^2), p_dyn_N (Pa) and, "
        "Eulerian, dry_N (1 above the local surface, the values then 0)");
    options->model.addModelOptions(*command);
    command->add_option("--at", options->at,
                        "A point X,Y,Z (m), Y up from the mean level, >= -depth; repeatable (up to "
                        "1000); with --lagrangian a rest position, Y <= 0");
    command->add_option("--column", options->column,
                        "A vertical line X,Z,DEPTH,N (m, m, m, count): N points from the mean "
                        "level down to DEPTH below it, evenly spaced, numbered after the --at "
                        "points top down; repeatable");
    command->add_option("--t0", options->t0, "First time (s)")->capture_default_str();
    command->add_option("--duration", options->duration, "Time span (s)")->capture_default_str();
    command->add_option("--dt", options->dt, "Time step (s), > 0")->capture_default_str();
    auto* lagrangian =
        command->add_flag("--lagrangian", options->lagrangian,
                          "The particles whose rest positions are the --at points: the time "
                          "derivatives of the Gerstner displacement with linear theory's depth "
                          "factors (at Y = 0 the surface particle of `seastate probe`)");
    command
        ->add_flag("--wheeler", options->wheeler,
                   "Wheeler stretching of the Eulerian column: the field at y is linear "
                   "theory's at h (y - eta) / (h + eta) (deep water y - eta)")
        ->excludes(lagrangian);
    command
        ->add_option("--density", options->density,
                     "Water density rho (kg/m^3) of the dynamic pressure, in " +
                         core::limits::toString(core::kDensityRange))
        ->capture_default_str();
    addFormatOption(*command, options->format, {Format::Csv, Format::Json});
    auto* volume = command->add_option(
        "--volume", options->volume.out,
        "Write the water column under a fixed grid as a ParaView series to this folder instead "
        "(volume.pvd, one .vts per time: Velocity, Acceleration, DynamicPressure; created if "
        "missing, refused if it holds other files unless --force)");
    volume->excludes(lagrangian)
        ->excludes(command->get_option("--format"))
        ->excludes(command->get_option("--at"))
        ->excludes(command->get_option("--column"));
    command->add_option("--area", options->volume.area,
                        "The volume's horizontal rectangle X0,Z0,LX,LZ (m): corner and lengths "
                        "along x and z [-50,-50,100,100]");
    command->add_option(
        "--cells", options->volume.cells,
        "The volume's cells NX,NY,NZ along x, up the column and along z [20,10,20]");
    command->add_option("--volume-depth", options->volume.depth,
                        "How far below the mean level the volume reaches (m) [the depth; deep "
                        "water: half the longest wavelength]");
    addNameOption<core::Compression>(*command, "--compression", options->volume.compression,
                                     "Compression of the volume's .vts data blocks");
    command->add_flag("--force", options->volume.force,
                      "Write the volume into a folder that holds other files (replacing an "
                      "earlier volume series there)");
    addPrecisionOption(*command, options->digits);
    command->callback([options] { run(*options); });
}

} // namespace seastate::app
