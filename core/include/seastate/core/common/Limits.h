// The ranges SeaState accepts, in one place: every check (scenario files, the command line, the
// GUI's controls, core's constructors) takes its bounds from here, and its message's range text
// from toString(range). docs/limits.md explains them.
#pragma once

#include <cstddef>
#include <string>

namespace seastate::core::limits {

/// A closed range [lo, hi] of real values. An `openLow` range's lo is a floor far below any
/// meaningful value, standing for "> 0"; messages still show it as it is ("[1e-6, 1000]").
struct RealRange {
    double lo;
    double hi;
    bool openLow = false;
    /// Whether lo <= value <= hi (false for NaN).
    constexpr bool contains(double value) const { return value >= lo && value <= hi; }
};

/// A closed range [lo, hi] of integers.
struct IntRange {
    int lo;
    int hi;
    constexpr bool contains(long long value) const { return value >= lo && value <= hi; }
};

/// A bound as people write it: "100", "0.01", and powers of ten from 1e4 up or 1e-3 down as
/// "1e8" or "1e-9".
std::string bound(double value);
/// "[0, 100]", "(0, 1000]", "[1, 1e8]": the range as messages show it.
std::string toString(const RealRange& range);
std::string toString(const IntRange& range);

/// Wind speed at 19.5 m (m/s): the sea-state table's last class starts at 24.5 m/s; 100 m/s is
/// beyond any measured wind, and keeps the spectrum's peak inside double range.
inline constexpr RealRange kWindSpeed{0.0, 100.0};
/// A wind schedule point's direction (deg) and time (s).
inline constexpr RealRange kWindDirectionDeg{-1.0e6, 1.0e6};
inline constexpr RealRange kWindTime{0.0, 1.0e9};

/// Gravitational acceleration g (m/s^2).
inline constexpr RealRange kGravity{1.0e-6, 100.0, true};
/// JONSWAP and TMA fetch (m).
inline constexpr RealRange kFetch{1.0, 1.0e8};
/// Direction bins m over the half-plane.
inline constexpr IntRange kDirections{1, 1024};
/// The cos-2s spreading parameter s (dimensionless).
inline constexpr RealRange kSpreadingS{1.0e-9, 1000.0, true};
/// Water depth (m): below 1 cm the dispersion relation's shallow-water roots leave double range
/// for the band's frequencies; a finite depth above 100 km is no different from deep water.
inline constexpr RealRange kDepth{0.01, 1.0e5};

/// An explicit frequency band's edges and step (rad/s), its most bins, and the most components
/// (frequency bins x directions) a sea may have.
inline constexpr RealRange kBandFrequency{0.0, 1000.0};
inline constexpr RealRange kBandStep{1.0e-9, 1000.0, true};
/// Period of periodic frequency sampling (s): 2 pi / T is the frequency step (SeaParams).
inline constexpr RealRange kRepeatPeriod{1.0, 1.0e7};
/// Most values (time steps x nodes x quantities) the tool input files of one export may hold.
inline constexpr double kMaxToolValues = 1.0e7;
inline constexpr int kMaxBandBins = 10000;
inline constexpr long long kMaxSeaComponents = 1000000;

/// A measured spectrum's bin frequencies (rad/s, the upper edge up to twice this) and densities
/// (m^2 s/rad): the band's range, and densities 1e4 times the worst recorded storm's peak, which
/// keep every amplitude, steepness and Jacobian of the sea far inside double range (S = 1e100
/// m^2/Hz or f = 1e300 Hz once made the surface NaN).
inline constexpr RealRange kMeasuredFrequency{1.0e-4, 1000.0};
inline constexpr RealRange kMeasuredDensity{0.0, 1.0e6};
/// An elevation record's values for `seastate stats` (m), and its times (s).
inline constexpr RealRange kRecordElevation{-1.0e4, 1.0e4};
inline constexpr RealRange kRecordTime{-1.0e12, 1.0e12};

/// The relaxation transition's speed-up factor on nature's growth rate (dimensionless).
inline constexpr RealRange kTransitionSpeedup{1.0e-12, 1.0e9, true};

/// View grid: cells along a level's side (even) and levels.
inline constexpr IntRange kGridCells{8, 4096};
inline constexpr IntRange kGridLevels{1, 16};
/// An explicit finest grid spacing (m); 0 means automatic.
inline constexpr RealRange kGridSpacing{1.0e-3, 1.0e4};
/// The viewpoint's |x| and |z| (m): keeps the grid's lattice indices far inside double's exact
/// integers (ViewGrid).
inline constexpr double kMaxViewpoint = 1.0e9;
inline constexpr RealRange kViewpoint{-kMaxViewpoint, kMaxViewpoint};

/// Worker threads of a surface evaluator; 0 means one per hardware thread.
inline constexpr IntRange kEvaluatorThreads{0, 256};
/// The largest level lattice (vertices per side) the grid evaluator's NUFFT path transforms: a
/// view grid's level has at most kGridCells.hi + 1; blocks spread wider than that (evaluateBlocks
/// with scattered blocks) take the direct sum even when GridPath::nufft is asked for.
inline constexpr int kMaxNufftLattice = kGridCells.hi + 1;

/// Frames per second of simulated time of an export (1/s).
inline constexpr RealRange kFps{1.0e-6, 1000.0, true};
/// The most frames of one `seastate run`, and of one export from the GUI (at ~1 MB per frame
/// more would fill a disk, and take hours).
inline constexpr long long kMaxRunFrames = 10'000'000;
inline constexpr int kMaxGuiExportFrames = 100000;
/// Points of one `seastate probe` (--at): each adds its columns to every output row.
inline constexpr IntRange kProbePoints{1, 1000};
/// Times of `seastate probe --scenario` (s): its session is stepped every 0.05 s from 0, so the
/// end time bounds the work (1e6 s, 11.6 days of sea, is 2e7 steps).
inline constexpr RealRange kProbeScenarioTime{0.0, 1.0e6};
/// The first frame's time of `seastate run --from` (s): the session is stepped to it from 0 every
/// 0.05 s before anything is written, so it bounds the catch-up like probe's end time (2e7 steps).
inline constexpr RealRange kRunFromTime{0.0, 1.0e6};
/// The wind model's time step (s) of a session (`--dt` of transition and components).
inline constexpr RealRange kSessionStep{1.0e-12, 1.0e9, true};
/// A session's edit run window (s): edits closer than it form one wind change (SeaSession).
inline constexpr RealRange kEditWindow{0.0, 1.0e3};
/// The most edits (wind and viewpoint together) a scenario's `edits` may hold: a key press a
/// second for 14 hours fits; more would only make every replay slower.
inline constexpr long long kMaxSessionEdits = 50000;
/// The GUI's playback speed: simulated seconds per second of wall-clock time.
inline constexpr RealRange kTimeScale{0.0, 100.0};

/// Significant digits of the numbers the command line prints in tables, CSV and text
/// (`--precision`): 6 by default, as a person reads them; 17 give every double back exactly.
/// JSON numbers are always exact (the shortest text that reads back as the same double).
inline constexpr IntRange kPrecision{1, 17};
inline constexpr int kDefaultPrecision = 6;
/// Significant digits of the numbers in messages (the values a person gave, echoed back).
inline constexpr int kMessageDigits = 12;

/// Record statistics (core/RecordStatistics.h): a record shorter than this many of its own peak
/// periods does not resolve Tp or the spectrum (with Welch segments of a quarter of the record
/// the peak lies below the fifth frequency bin, df = 4 / duration).
inline constexpr double kResolvedRecordPeakPeriods = 20.0;
/// Two-sided confidence of the Welch spectrum's chi-square band.
inline constexpr double kSpectrumConfidence = 0.9;

/// The kinematics volume series (`seastate kinematics --volume`): cells per axis of its grid, and
/// the points of one frame and of the whole series it may hold (a frame of 1e6 points is about
/// 40 MB of float arrays before compression).
inline constexpr IntRange kVolumeCells{1, 1000};
inline constexpr long long kMaxVolumePoints = 1'000'000;
inline constexpr double kMaxVolumeSeriesPoints = 1.0e9;

} // namespace seastate::core::limits
