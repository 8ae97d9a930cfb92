// Eulerian wave gauges: the surface at a fixed horizontal position (x, z), as a wave gauge or a
// buoy moored in place measures it, found by inverting the horizontal Gerstner map of seed paper
// eq. 5 with Newton steps (DESIGN.md section 9, docs/gauges.md).
#pragma once

#include <seastate/core/common/Names.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/spectra/WaveComponent.h>

#include <array>
#include <vector>

namespace seastate::core {

/// How the inversion of the horizontal map ended.
enum class GaugeStatus {
    Converged, ///< the one rest point whose displaced position is the gauge was found
    /// The surface folds over the gauge: several rest points are displaced onto it (an
    /// overhang). The reading is the highest of those surface crossings, what a wire gauge
    /// measures.
    Folded,
    NotConverged, ///< no rest point met the tolerance (iteration cap and bracketing both failed)
};

template <>
struct NameTable<GaugeStatus> {
    static constexpr const char* kWhat = "gauge status";
    static constexpr std::array<NamedValue<GaugeStatus>, 3> kTable{{
        {GaugeStatus::Converged, "converged", "converged"},
        {GaugeStatus::Folded, "folded",
         "the surface folds over the gauge (the highest crossing is reported)"},
        {GaugeStatus::NotConverged, "not-converged", "no convergence"},
    }};
};

/// Settings of the inversion. Plain values with defaults; validate() checks them.
struct GaugeSolverParams {
    /// Largest residual |x0 + dx(x0, z0, t) - x| (m) accepted, in [1e-15, 1]. Below the
    /// rounding of the coordinates (16 machine epsilons of |x| + |z|) that floor is used instead,
    /// so the tolerance is 1e-9 m up to |x| + |z| of about 2.8e5 m and relative beyond.
    double tolerance = 1.0e-9;
    int maxIterations = 30;  ///< Newton steps at most per solve, in [1, 1000]
    double choppiness = 1.0; ///< lambda on the horizontal terms, in [0, 10] (as the evaluators)

    /// Throws std::invalid_argument naming the parameter and its range.
    void validate() const;
};

/// The surface seen by a gauge at (x, z) at one time.
struct GaugeReading {
    GaugeStatus status = GaugeStatus::NotConverged;
    double x0 = 0.0, z0 = 0.0; ///< the rest point found (m); the last iterate when not converged
    int iterations = 0;        ///< Newton steps taken from the guess (readGauge: the first solve)
    /// Rest points displaced onto the gauge (surface crossings of the vertical there): 1, or 3
    /// (an odd number) under an overhang; 0 when not converged. solveGauge alone finds one.
    int crossings = 0;
    double residual = 0.0; ///< |displaced position - gauge| at (x0, z0) (m)
    /// The surface at (x0, z0): eta = sample.dy is the elevation at the gauge (m); sample.dx,
    /// sample.dz the horizontal displacement of the water particle found there (m) (x - x0, z - z0
    /// to the tolerance); sample.jacobian > 0 when converged.
    SurfaceSample sample;
};

/// Finds one rest point (x0, z0) with (x0 + dx, z0 + dz) = (x, z) at time t (s) by damped Newton
/// steps on the horizontal map with its Jacobian matrix [[1 + dXdx0, dXdz0], [dZdx0, 1 + dZdz0]],
/// from the guess (guessX0, guessZ0) (m): a step is at most the largest horizontal displacement
/// (sum lambda q a) long and is halved while it does not reduce the residual. An iterate with
/// J <= 0 is not an end: only the root counts (a root with J < 0 is the middle sheet of an
/// overhang). The map is one-to-one, and Newton's method converges from any guess, when the sum
/// over the components of lambda q k a is below 1 (the displacement is then a contraction).
/// Status Converged (crossings 1) or NotConverged; it does not look for other rest points (see
/// readGauge). Evaluates in double with evaluateReference. All values finite (m, s); throws
/// std::invalid_argument for a non-finite input or invalid params.
GaugeReading solveGauge(const std::vector<WaveComponent>& components, double x, double z, double t,
                        double guessX0, double guessZ0, const GaugeSolverParams& params = {});

/// Every rest point displaced onto (x, z) at time t (s) that bracketing along the mean wave
/// direction finds, each polished by solveGauge (status Converged, sorted by x0 then z0): the
/// rest points are G + s e + n(s) e_perp for s in [-R, R] (R = sum lambda q a bounds every
/// horizontal displacement), n(s) solving the across-wave equation, and an interval of s is
/// searched further until the along-wave residual provably has no zero there or it is shorter
/// than a thousandth of the shortest wavelength. Exact for a long-crested sea; for a
/// directional sea the across-wave solve makes it a search along one curve (docs/gauges.md).
/// Throws as solveGauge.
std::vector<GaugeReading> findRestPoints(const std::vector<WaveComponent>& components, double x,
                                         double z, double t, const GaugeSolverParams& params = {});

/// The gauge's reading at time t (s), what a wire gauge at (x, z) measures: the highest surface
/// crossing. Starts with solveGauge from the guess; unless the map is provably one-to-one (sum
/// lambda q k a < 1) or that fails, also brackets every rest point (findRestPoints). One rest
/// point: status Converged; several: status Folded with the highest one (largest sample.dy) and
/// their number in `crossings`; none: NotConverged. Throws as solveGauge.
GaugeReading readGauge(const std::vector<WaveComponent>& components, double x, double z, double t,
                       double guessX0, double guessZ0, const GaugeSolverParams& params = {});

/// One gauge at a fixed position that follows the sea through time: each read starts from the
/// previous time's rest point (readGauge), so the answer does not depend on where the record
/// started.
class WaveGauge {
public:
    /// x, z: the gauge's position (m), finite. Throws std::invalid_argument for a non-finite
    /// position or invalid params.
    WaveGauge(double x, double z, const GaugeSolverParams& params = {});

    /// The reading at time t (s) of the sea `components`. Throws as solveGauge.
    GaugeReading read(const std::vector<WaveComponent>& components, double t);

    double x() const { return m_x; }
    double z() const { return m_z; }

private:
    double m_x;
    double m_z;
    GaugeSolverParams m_params;
    bool m_havePrevious = false;
    double m_previousX0 = 0.0;
    double m_previousZ0 = 0.0;
};

/// The mean level of a fixed position below that of a fixed rest point (m), to second order in
/// the steepness: sum over components of lambda q k a^2 / 2 (docs/gauges.md derives it). The
/// Eulerian mean is this much lower than the Lagrangian one (which is 0), for a spatial mean and
/// for a time mean at one gauge when no two components share a frequency.
double eulerianSetDown(const std::vector<WaveComponent>& components, double choppiness = 1.0);

} // namespace seastate::core
