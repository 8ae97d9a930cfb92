// Water particle kinematics below the surface (velocity, acceleration, dynamic pressure) from the
// components of the surface, in linear wave theory consistent with the Gerstner model
// (docs/model.md, "Kinematics below the surface").
#pragma once

#include <seastate/core/common/Limits.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/Dispersion.h>
#include <seastate/core/spectra/WaveComponent.h>

#include <array>
#include <vector>

namespace seastate::core {

/// The densities Kinematics accepts (kg/m^3): > 0, at most 1e5 (beyond any liquid).
inline constexpr limits::RealRange kDensityRange{1.0e-6, 1.0e5, true};

/// Parameters of the kinematics of a sea: plain values, checked by Kinematics' constructor.
struct KinematicsParams {
    double gravity = 9.8;              ///< g (m/s^2): the sea's (SeaParams::gravity)
    double depth = kDeepWater;         ///< h (m): the sea's (SeaParams::depth)
    double density = kSeaWaterDensity; ///< rho (kg/m^3), in kDensityRange
    /// Eulerian points: Wheeler (1970) stretching y' = h (y - eta) / (h + eta) (deep water
    /// y' = y - eta) over the whole column; false = the linear profile as it stands, extrapolated
    /// above the mean level.
    bool wheeler = false;
    /// Lagrangian particles: lambda on the horizontal displacement, as the surface evaluator's
    /// EvaluatorParams::choppiness (1 = pure Gerstner), in [0, 10]. Eulerian fields ignore it.
    double choppiness = 1.0;
};

/// The kinematics at one point (Eulerian) or of one particle (Lagrangian) at one time.
struct KinematicsSample {
    std::array<double, 3> velocity{};     ///< (u, v, w) along x, y (up), z (m/s)
    std::array<double, 3> acceleration{}; ///< (ax, ay, az) (m/s^2)
    double dynamicPressure = 0.0;         ///< p_d = p + rho g y (Pa)
    /// Eulerian: the linear elevation eta = sum a cos p above (x, z) (m). Lagrangian: the
    /// particle's vertical displacement from its rest depth (m).
    double elevation = 0.0;
    /// Eulerian: the point itself. Lagrangian: where the particle is (m).
    std::array<double, 3> position{};
    /// Eulerian: false when the point is above the local surface (y > eta): out of the water,
    /// velocity, acceleration and pressure are then 0. Always true for a particle.
    bool wet = true;
};

/// Linear wave kinematics of a component set (e.g. Dean and Dalrymple 1991, chapter 4), with the
/// model's phase p = k (x cos theta + z sin theta) - w t + phi and elevation eta = sum a cos p:
///   u_h = sum a w cosh k(y+h)/sinh kh cos p (cos theta, sin theta),
///   v   = sum a w sinh k(y+h)/sinh kh sin p,
///   p_d = rho g sum a cosh k(y+h)/cosh kh cos p,
/// the local accelerations their time derivatives; deep water replaces the depth factors by
/// e^{k y}. A particle (Lagrangian) moves by the time derivative of the Gerstner displacement with
/// the same depth factors, which at y0 = 0 is evaluateReference's displacement. Immutable after
/// construction; the methods are const and thread-safe.
class Kinematics {
public:
    /// Throws std::invalid_argument naming the parameter: gravity outside limits::kGravity,
    /// depth not > 0 (or infinite), density outside kDensityRange, choppiness outside [0, 10],
    /// a component with a non-finite or negative field, or one whose k does not satisfy
    /// w^2 = g k tanh(k h) to 1e-6 relative (the formulas rest on it).
    Kinematics(std::vector<WaveComponent> components, const KinematicsParams& params);

    /// Eulerian: the water at the fixed point (x, y, z) (m) at time t (s), y up from the mean
    /// level (y > 0 between the mean level and a crest). A point above the local elevation eta
    /// comes back with wet = false. Throws std::invalid_argument naming x, y, z or t when one is
    /// not finite, and y when it is below the bed (y < -h).
    KinematicsSample atPoint(double x, double y, double z, double t) const;

    /// Lagrangian: the particle whose rest position is (x0, y0, z0) (m) at time t (s). Throws
    /// std::invalid_argument naming x0, y0, z0 or t when one is not finite, and y0 when it is
    /// above the mean level (> 0) or below the bed (< -h).
    KinematicsSample ofParticle(double x0, double y0, double z0, double t) const;

    const KinematicsParams& params() const { return m_params; }
    const std::vector<WaveComponent>& components() const { return m_components; }

private:
    std::vector<WaveComponent> m_components;
    KinematicsParams m_params;
};

} // namespace seastate::core
