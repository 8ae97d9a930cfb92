// A scenario: everything a SeaState run needs (DESIGN.md section 6) as plain values: the sea, the
// wind schedule, the transition model, the view grid, the viewpoint and what to export. Reading and
// writing files is the application's job (app/scenario); core only holds and checks the values.
#pragma once

#include <seastate/core/common/Compression.h>
#include <seastate/core/common/Names.h>
#include <seastate/core/measured/SpectrumText.h>
#include <seastate/core/session/SessionEdits.h>
#include <seastate/core/spectra/Dispersion.h>
#include <seastate/core/spectra/SeaParams.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/core/spectra/Spreading.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace seastate::core {

/// A scenario value out of range. keyPath() names it as in a scenario file ("wind[2].speed").
class ScenarioValueError : public std::invalid_argument {
public:
    ScenarioValueError(std::string keyPath, std::string expected, std::string found)
        : std::invalid_argument(keyPath + ": expected " + expected + ", found " + found),
          m_keyPath(std::move(keyPath)), m_expected(std::move(expected)),
          m_found(std::move(found)) {}
    const std::string& keyPath() const { return m_keyPath; }
    const std::string& expected() const { return m_expected; }
    const std::string& found() const { return m_found; }

private:
    std::string m_keyPath;
    std::string m_expected;
    std::string m_found;
};

/// How the wind reaches a schedule point from the previous one.
enum class WindChange {
    Step, ///< jumps to the point's values at its time
    Ramp, ///< speed and direction vary linearly from the previous point to this one
};

template <>
struct NameTable<WindChange> {
    static constexpr const char* kWhat = "wind change";
    static constexpr std::array<NamedValue<WindChange>, 2> kTable{{
        {WindChange::Step, "step", "step"},
        {WindChange::Ramp, "ramp", "ramp"},
    }};
};

/// One point of the wind schedule.
struct WindPoint {
    double time = 0.0;         ///< (s), >= 0, strictly increasing along the schedule
    double speed = 10.0;       ///< wind speed at 19.5 m (m/s), in [0, 100]
    double directionDeg = 0.0; ///< direction the wind blows toward, from +x toward +z (deg)
    WindChange change = WindChange::Step; ///< the first point must be a step
    /// Measured scenarios: the time of the record the sea follows from this point on
    /// ("YYYY-MM-DD hh:mm"; empty = the file's first record). A record change is a step, also at
    /// a ramp point; the components move toward the record's by the transition rule.
    std::string record{};
};

/// The measured spectrum a scenario follows (spectrum model Measured).
struct MeasuredSource {
    std::string file; ///< the file as the scenario names it (relative to the scenario's folder)
    BinEdges edges = BinEdges::Midpoint; ///< how an NDBC file's bins get their widths
    /// The records the schedule names, each once, as the application read them from the file.
    std::vector<std::shared_ptr<const MeasuredSpectrum>> records;
    /// The text the application read for them (bytes, after decompression, companions
    /// included): a 100 kB .gz can hold 60 MiB of records, and reading it holds its parsed
    /// tables whole (estimateResources counts kBytesPerMeasuredTextByte per byte).
    double textBytes = 0.0;

    /// The record whose time is `time` (empty: the first loaded one); null if none.
    std::shared_ptr<const MeasuredSpectrum> find(const std::string& time) const;
};

/// The most wind schedule points and viewpoint path keys a scenario may hold (docs/limits.md):
/// 14 hours at one point per second fit; more would only make every later stage slower.
inline constexpr std::size_t kMaxWindPoints = 50000;
inline constexpr std::size_t kMaxViewpointKeys = 50000;

/// Checks a wind schedule as Scenario::validate() does: at least one and at most kMaxWindPoints
/// points, times in [0, 1e9] s and strictly increasing, speeds in [0, 100] m/s, directions in
/// [-1e6, 1e6] deg, the first point a step. Throws ScenarioValueError naming the first bad value.
/// O(n) in the number of points.
void validateWind(const std::vector<WindPoint>& wind);

/// Checks a session's edits as Scenario::validate() does: at most limits::kMaxSessionEdits in all,
/// times in [0, 1e9] s and non-decreasing within each kind, wind speeds in [0, 100] m/s, wind
/// directions finite, viewpoints within +-1e9 m. Throws ScenarioValueError naming the first bad
/// value ("edits.wind[3].time"). O(n) in the number of edits.
void validateEdits(const SessionEdits& edits);

/// How component amplitudes move toward their targets after a wind change (see WindModel.h).
enum class TransitionMode {
    Paper,        ///< seed paper eqs. 8 and 9: growth/approach at |u2 - u1| da0, decay at da0
    Synchronized, ///< every component arrives at the same moment as the paper's slowest one
    Relaxation,   ///< exponential approach with the wind-input time scale of each frequency
};

template <>
struct NameTable<TransitionMode> {
    static constexpr const char* kWhat = "transition mode";
    static constexpr std::array<NamedValue<TransitionMode>, 3> kTable{{
        {TransitionMode::Paper, "paper", "paper (eqs. 8, 9)"},
        {TransitionMode::Synchronized, "synchronized", "synchronized"},
        {TransitionMode::Relaxation, "relaxation", "relaxation (Plant 1982)"},
    }};
};

/// The paper's da0 default (m/s of amplitude per second per m/s of wind change): makes an
/// 8 -> 14 m/s change take about 40 s with 16 directions (docs/wind-model.md says why).
inline constexpr double kDefaultTransitionRate = 1.0e-3;

struct TransitionParams {
    TransitionMode mode = TransitionMode::Paper;
    double rate = kDefaultTransitionRate; ///< da0 ((m/s) / (m/s)), finite and > 0
    /// Relaxation mode only: factor on the physical growth rate (dimensionless), in (0, 1e9].
    /// 1 is nature's pace (hours at the spectral peak); 100 to 10000 makes it watchable.
    double speedup = 1.0;
};

/// View grid settings of a scenario (see ViewGrid.h for their meaning).
struct GridSettings {
    int cells = 128;      ///< cells along a level's side; even, in [8, 4096]
    int levels = 3;       ///< in [1, 16]
    double spacing = 0.0; ///< finest spacing (m), >= 0; 0 = automatic
};

/// A point of the viewpoint path.
struct ViewpointKey {
    double time = 0.0; ///< (s), > 0, strictly increasing along the path
    double x = 0.0;    ///< (m)
    double z = 0.0;    ///< (m)
};

/// The viewpoint: where it is at time 0 and, optionally, where it is at later times.
/// Between keys (and between time 0 and the first key) it moves linearly; after the last key it
/// stays there.
struct ViewpointSettings {
    double startX = 0.0; ///< position at time 0 (m)
    double startZ = 0.0; ///< (m)
    std::vector<ViewpointKey> path;

    /// Position at time t (s): {x, z} (m), found in O(log n) in the number of keys.
    struct Position {
        double x = 0.0;
        double z = 0.0;
    };
    Position at(double t) const;
};

/// The point arrays an export may write (docs/export.md).
inline constexpr std::array<const char*, 6> kOutputArrayNames{
    "Displacement", "Height", "HorizontalDisplacement", "Jacobian", "Normals", "RestPosition"};
inline std::vector<std::string> knownOutputArrays() {
    return {kOutputArrayNames.begin(), kOutputArrayNames.end()};
}

/// The point arrays an export writes unless told otherwise.
inline std::vector<std::string> defaultOutputArrays() {
    return {"Displacement", "Height", "Jacobian", "Normals"};
}

struct OutputSettings {
    std::vector<std::string> arrays = defaultOutputArrays(); ///< names from knownOutputArrays()
    double fps = 10.0;      ///< frames per second of simulated time (1/s), in (0, 1000]
    double duration = 60.0; ///< simulated time to export (s), finite and > 0
    Compression compression = Compression::Lz4;
};

/// A whole scenario. Plain values with defaults; validate() checks them.
struct Scenario {
    std::string description; ///< free text for people, not used by the model
    /// The sea: seed, gravity, spectrum, fetch, spreading, directions, depth and frequency
    /// sampling. Its wind speed and direction are not read: the schedule gives the wind
    /// (seaParams()); nor is its measured record: `measured` holds the scenario's records.
    SeaParams sea;
    MeasuredSource measured;                  ///< spectrum model Measured: the file and its records
    std::vector<WindPoint> wind{WindPoint{}}; ///< at least one point
    TransitionParams transition;
    GridSettings grid;
    ViewpointSettings viewpoint;
    OutputSettings output;
    /// The user's timed edits (winds set and viewpoints moved by hand) a saved session replays.
    SessionEdits edits;

    /// Throws ScenarioValueError (a std::invalid_argument) for the first value out of range,
    /// naming it by its key path in a scenario file, e.g. "wind[2].time: expected a time greater
    /// than wind[1].time (5), found 3", or for more than kMaxWindPoints wind points, more than
    /// kMaxViewpointKeys path keys, an output array named twice, or edits out of range, out of
    /// time order or more than limits::kMaxSessionEdits. O(n) in the number of points.
    void validate() const;

    /// The steady sea of this scenario under a wind (speed (m/s), direction (rad)); a measured
    /// scenario's sea is that of the first wind point's record.
    SeaParams seaParams(double windSpeed, double direction) const;
};

} // namespace seastate::core
