// Eulerian wave gauges: Newton inversion of the horizontal Gerstner map (docs/gauges.md).
#include <seastate/core/WaveGauge.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace seastate::core {
namespace {

/// Step halvings tried when a full Newton step does not reduce the residual.
constexpr int kMaxHalvings = 30;

void requireFinite(const char* name, double value) {
    if (!std::isfinite(value)) {
        throw std::invalid_argument(std::string("wave gauge: ") + name + " must be finite");
    }
}

/// The residual vector (displaced position - gauge) (m) of a sample at rest point (x0, z0).
struct Residual {
    double fx = 0.0;
    double fz = 0.0;
    double norm() const { return std::hypot(fx, fz); }
};

Residual residualOf(const SurfaceSample& s, double x0, double z0, double x, double z) {
    return {x0 + s.dx - x, z0 + s.dz - z};
}

/// The accepted residual (m): the tolerance, or the rounding of the coordinates when larger.
double acceptedResidual(const GaugeSolverParams& p, double x, double z) {
    constexpr double kRounding = 16.0 * std::numeric_limits<double>::epsilon();
    return std::max(p.tolerance, kRounding * (std::abs(x) + std::abs(z)));
}

} // namespace

void GaugeSolverParams::validate() const {
    if (!(tolerance >= 1.0e-15 && tolerance <= 1.0)) {
        throw std::invalid_argument("gauge tolerance must be in [1e-15, 1] m");
    }
    if (maxIterations < 1 || maxIterations > 1000) {
        throw std::invalid_argument("gauge maxIterations must be in [1, 1000]");
    }
    if (!(choppiness >= 0.0 && choppiness <= 10.0)) {
        throw std::invalid_argument("gauge choppiness must be in [0, 10]");
    }
}

GaugeReading solveGauge(const std::vector<WaveComponent>& components, double x, double z, double t,
                        double guessX0, double guessZ0, const GaugeSolverParams& params) {
    params.validate();
    for (const auto& [name, value] :
         {std::pair{"x", x}, {"z", z}, {"t", t}, {"guess x0", guessX0}, {"guess z0", guessZ0}}) {
        requireFinite(name, value);
    }
    const double accepted = acceptedResidual(params, x, z);
    GaugeReading r;
    r.x0 = guessX0;
    r.z0 = guessZ0;
    r.sample = evaluateReference(components, r.x0, r.z0, t, params.choppiness);
    Residual f = residualOf(r.sample, r.x0, r.z0, x, z);
    for (;;) {
        r.residual = f.norm();
        if (!(r.sample.jacobian > 0.0)) {
            r.status = GaugeStatus::Folded;
            return r;
        }
        if (r.residual <= accepted) {
            r.status = GaugeStatus::Converged;
            return r;
        }
        if (r.iterations == params.maxIterations) {
            r.status = GaugeStatus::NotConverged;
            return r;
        }
        ++r.iterations;
        // Newton step: solve [[1 + Xx, Xz], [Zx, 1 + Zz]] d = -f by Cramer's rule (det = J).
        const SurfaceSample& s = r.sample;
        const double j = s.jacobian;
        const double stepX = -((1.0 + s.dZdz0) * f.fx - s.dXdz0 * f.fz) / j;
        const double stepZ = -(-s.dZdx0 * f.fx + (1.0 + s.dXdx0) * f.fz) / j;
        double scale = 1.0;
        for (int h = 0; h <= kMaxHalvings; ++h, scale *= 0.5) {
            const double x0 = r.x0 + scale * stepX;
            const double z0 = r.z0 + scale * stepZ;
            const SurfaceSample trial = evaluateReference(components, x0, z0, t, params.choppiness);
            const Residual g = residualOf(trial, x0, z0, x, z);
            if (g.norm() < r.residual || h == kMaxHalvings) {
                r.x0 = x0;
                r.z0 = z0;
                r.sample = trial;
                f = g;
                break;
            }
        }
    }
}

WaveGauge::WaveGauge(double x, double z, const GaugeSolverParams& params)
    : m_x(x), m_z(z), m_params(params) {
    requireFinite("x", x);
    requireFinite("z", z);
    params.validate();
}

GaugeReading WaveGauge::read(const std::vector<WaveComponent>& components, double t) {
    GaugeReading r;
    if (m_havePrevious) {
        r = solveGauge(components, m_x, m_z, t, m_previousX0, m_previousZ0, m_params);
    }
    if (!m_havePrevious || r.status != GaugeStatus::Converged) {
        const int before = r.iterations;
        r = solveGauge(components, m_x, m_z, t, m_x, m_z, m_params);
        r.iterations += before;
    }
    m_havePrevious = r.status == GaugeStatus::Converged;
    m_previousX0 = r.x0;
    m_previousZ0 = r.z0;
    return r;
}

double eulerianSetDown(const std::vector<WaveComponent>& components, double choppiness) {
    // Mean of eta J over rest points, -sum lambda q k a^2 / 2 (docs/gauges.md).
    double sum = 0.0;
    for (const WaveComponent& c : components) {
        sum += choppiness * c.horizontalScale * c.k * c.amplitude * c.amplitude / 2.0;
    }
    return sum;
}

} // namespace seastate::core
