// Eulerian wave gauges: Newton inversion of the horizontal Gerstner map (docs/gauges.md).
#include <seastate/core/records/WaveGauge.h>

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

/// The largest horizontal displacement (m): sum lambda q a.
double displacementBound(const std::vector<WaveComponent>& components, double lambda) {
    double sum = 0.0;
    for (const WaveComponent& c : components) {
        sum += lambda * c.horizontalScale * std::abs(c.amplitude);
    }
    return sum;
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
    // A Newton step near J = 0 can be arbitrarily long; no rest point is farther from the gauge
    // than the largest horizontal displacement, so a longer step is cut to that length.
    const double longest = std::max(displacementBound(components, params.choppiness), accepted);
    GaugeReading r;
    r.x0 = guessX0;
    r.z0 = guessZ0;
    r.sample = evaluateReference(components, r.x0, r.z0, t, params.choppiness);
    Residual f = residualOf(r.sample, r.x0, r.z0, x, z);
    for (;;) {
        r.residual = f.norm();
        if (r.residual <= accepted) {
            r.status = GaugeStatus::Converged;
            r.crossings = 1;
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
        double stepX = -((1.0 + s.dZdz0) * f.fx - s.dXdz0 * f.fz) / j;
        double stepZ = -(-s.dZdx0 * f.fx + (1.0 + s.dXdx0) * f.fz) / j;
        const double length = std::hypot(stepX, stepZ);
        if (!std::isfinite(length)) {
            stepX = -f.fx; // J = 0 exactly: the fixed-point step x0 - f
            stepZ = -f.fz;
        } else if (length > longest) {
            stepX *= longest / length;
            stepZ *= longest / length;
        }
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

namespace {

/// The search along the mean wave direction e through the gauge G: rest points G + s e + n e_perp.
class LineSearch {
public:
    LineSearch(const std::vector<WaveComponent>& components, double x, double z, double t,
               const GaugeSolverParams& params)
        : m_components(components), m_x(x), m_z(z), m_t(t), m_lambda(params.choppiness) {
        // The axis (direction modulo pi) of the steepness-weighted directions.
        double c2 = 0.0, s2 = 0.0;
        for (const WaveComponent& c : components) {
            const double weight = c.horizontalScale * c.k * c.amplitude;
            c2 += weight * std::cos(2.0 * c.theta);
            s2 += weight * std::sin(2.0 * c.theta);
            m_slopeSum += m_lambda * weight;
            m_curvature += m_lambda * weight * c.k;
            if (c.amplitude > 0.0) {
                m_kMax = std::max(m_kMax, c.k);
            }
        }
        const double axis = 0.5 * std::atan2(s2, c2);
        m_ex = std::cos(axis);
        m_ez = std::sin(axis);
        m_reach = displacementBound(components, m_lambda);
    }

    struct Point {
        double s = 0.0, n = 0.0;
        double g = 0.0;     ///< along-wave residual (m)
        double slope = 1.0; ///< dg/ds = J / (e_perp^T (I + d xi / d x0) e_perp)
    };

    double reach() const { return m_reach; }
    double slopeSum() const { return m_slopeSum; }
    /// sum lambda q k^2 a (1/m): bounds |d^2 g / ds^2| on a straight line.
    double curvature() const { return m_curvature; }
    double shortestWavelength() const { return m_kMax > 0.0 ? 2.0 * kPiValue / m_kMax : 1.0; }

    /// The point at s, solving the across-wave equation n + e_perp . xi = 0 from nGuess.
    Point at(double s, double nGuess) const {
        Point p{s, nGuess, 0.0};
        const double bound = m_reach * 1.01 + 1e-9;
        double lo = -bound, hi = bound; // n + e_perp . xi is < 0 at lo, > 0 at hi
        SurfaceSample sample;
        for (int i = 0; i < 60; ++i) {
            sample = sampleAt(s, p.n);
            const double across = p.n + (-m_ez * sample.dx + m_ex * sample.dz);
            if (std::abs(across) <= 1e-12 * (1.0 + bound)) {
                break;
            }
            (across < 0.0 ? lo : hi) = p.n;
            // d/dn of the across residual: 1 + e_perp^T (d xi / d x0) e_perp.
            const double slope = 1.0 + m_ez * m_ez * sample.dXdx0 -
                                 m_ez * m_ex * (sample.dXdz0 + sample.dZdx0) +
                                 m_ex * m_ex * sample.dZdz0;
            double next = p.n - across / slope;
            if (!(slope > 0.0) || !(next > lo && next < hi)) {
                next = 0.5 * (lo + hi); // bisection where Newton leaves the bracket
            }
            p.n = next;
        }
        p.g = s + (m_ex * sample.dx + m_ez * sample.dz);
        const double across = 1.0 + m_ez * m_ez * sample.dXdx0 -
                              m_ez * m_ex * (sample.dXdz0 + sample.dZdx0) +
                              m_ex * m_ex * sample.dZdz0;
        p.slope = sample.jacobian / across;
        return p;
    }

    double restX(const Point& p) const { return m_x + p.s * m_ex - p.n * m_ez; }
    double restZ(const Point& p) const { return m_z + p.s * m_ez + p.n * m_ex; }

private:
    SurfaceSample sampleAt(double s, double n) const {
        return evaluateReference(m_components, m_x + s * m_ex - n * m_ez, m_z + s * m_ez + n * m_ex,
                                 m_t, m_lambda);
    }

    static constexpr double kPiValue = 3.14159265358979323846;
    const std::vector<WaveComponent>& m_components;
    double m_x, m_z, m_t, m_lambda;
    double m_ex = 1.0, m_ez = 0.0;
    double m_reach = 0.0;
    double m_slopeSum = 0.0;
    double m_curvature = 0.0;
    double m_kMax = 0.0;
};

} // namespace

std::vector<GaugeReading> findRestPoints(const std::vector<WaveComponent>& components, double x,
                                         double z, double t, const GaugeSolverParams& params) {
    params.validate();
    for (const auto& [name, value] : {std::pair{"x", x}, {"z", z}, {"t", t}}) {
        requireFinite(name, value);
    }
    const LineSearch line(components, x, z, t, params);
    std::vector<GaugeReading> found;
    const auto addRoot = [&](double x0, double z0) {
        GaugeReading r = solveGauge(components, x, z, t, x0, z0, params);
        if (r.status != GaugeStatus::Converged) {
            return;
        }
        const double same = 1e-6 * (1.0 + line.shortestWavelength());
        for (const GaugeReading& other : found) {
            if (std::hypot(other.x0 - r.x0, other.z0 - r.z0) <= same) {
                return;
            }
        }
        found.push_back(r);
    };
    const double reach = line.reach() * 1.01 + 1e-9;
    if (line.reach() == 0.0) {
        addRoot(x, z);
        return found;
    }
    // |dg/ds| <= 1 + sum lambda q k a along a straight line, so no zero lies in [a, b] when
    // |g(a)| + |g(b)| > L (b - a); the across-wave solve bends the line, hence the margin of 2.
    const double lipschitz = 2.0 * (1.0 + line.slopeSum());
    const double curvature = 2.0 * line.curvature(); // the margin for the bent line again
    const double finest = line.shortestWavelength() / 1000.0;
    const double first = std::min(2.0 * reach, line.shortestWavelength() / 4.0);
    const int pieces = static_cast<int>(std::ceil(2.0 * reach / first));
    std::vector<LineSearch::Point> grid;
    grid.reserve(static_cast<std::size_t>(pieces) + 1);
    for (int i = 0; i <= pieces; ++i) {
        const double s = -reach + 2.0 * reach * static_cast<double>(i) / pieces;
        grid.push_back(line.at(s, grid.empty() ? 0.0 : grid.back().n));
    }
    std::vector<std::pair<LineSearch::Point, LineSearch::Point>> open;
    for (int i = pieces - 1; i >= 0; --i) {
        open.emplace_back(grid[static_cast<std::size_t>(i)], grid[static_cast<std::size_t>(i) + 1]);
    }
    int evaluations = 0;
    constexpr int kMaxEvaluations = 20000;
    while (!open.empty()) {
        const auto [a, b] = open.back();
        open.pop_back();
        const double width = b.s - a.s;
        if (std::abs(a.g) + std::abs(b.g) > lipschitz * width) {
            continue; // provably no zero
        }
        // |dg/ds| changes by at most C (b - a) over the interval: when it keeps one sign, g is
        // monotone there and has a zero exactly when its ends differ in sign.
        const double change = curvature * width;
        const bool monotone =
            (a.slope > change && b.slope > change) || (a.slope < -change && b.slope < -change);
        if (monotone || width <= finest || evaluations >= kMaxEvaluations) {
            if ((a.g <= 0.0) != (b.g <= 0.0)) {
                // Root bracketed: regula falsi (Illinois) along the line, then Newton in 2D.
                LineSearch::Point lo = a, hi = b, m = a;
                double glo = a.g, ghi = b.g;
                for (int i = 0; i < 60 && hi.s - lo.s > 1e-3 * finest; ++i) {
                    const double f = glo / (glo - ghi);
                    m = line.at(lo.s + f * (hi.s - lo.s), lo.n + f * (hi.n - lo.n));
                    if (std::abs(m.g) <= 1e-9) {
                        break;
                    }
                    if ((m.g <= 0.0) == (lo.g <= 0.0)) {
                        lo = m;
                        glo = m.g;
                        ghi *= 0.5;
                    } else {
                        hi = m;
                        ghi = m.g;
                        glo *= 0.5;
                    }
                }
                addRoot(line.restX(m), line.restZ(m));
            }
            continue;
        }
        const LineSearch::Point mid = line.at(0.5 * (a.s + b.s), a.n);
        ++evaluations;
        open.emplace_back(mid, b);
        open.emplace_back(a, mid);
    }
    std::sort(found.begin(), found.end(), [](const GaugeReading& p, const GaugeReading& q) {
        return p.x0 != q.x0 ? p.x0 < q.x0 : p.z0 < q.z0;
    });
    return found;
}

GaugeReading readGauge(const std::vector<WaveComponent>& components, double x, double z, double t,
                       double guessX0, double guessZ0, const GaugeSolverParams& params) {
    GaugeReading local = solveGauge(components, x, z, t, guessX0, guessZ0, params);
    double slopeSum = 0.0;
    for (const WaveComponent& c : components) {
        slopeSum += params.choppiness * c.horizontalScale * c.k * c.amplitude;
    }
    if (slopeSum < 1.0 && local.status == GaugeStatus::Converged) {
        return local; // a contraction: the only rest point
    }
    std::vector<GaugeReading> all = findRestPoints(components, x, z, t, params);
    if (local.status == GaugeStatus::Converged) {
        const bool known = std::any_of(all.begin(), all.end(), [&](const GaugeReading& r) {
            return std::hypot(r.x0 - local.x0, r.z0 - local.z0) <= 1e-6;
        });
        if (!known) {
            all.push_back(local); // off the search's curve (a directional sea): keep it too
        }
    }
    if (all.empty()) {
        return local;
    }
    GaugeReading highest =
        *std::max_element(all.begin(), all.end(), [](const GaugeReading& p, const GaugeReading& q) {
            return p.sample.dy < q.sample.dy;
        });
    highest.crossings = static_cast<int>(all.size());
    highest.status = all.size() > 1 ? GaugeStatus::Folded : GaugeStatus::Converged;
    highest.iterations = local.iterations;
    return highest;
}

WaveGauge::WaveGauge(double x, double z, const GaugeSolverParams& params)
    : m_x(x), m_z(z), m_params(params) {
    requireFinite("x", x);
    requireFinite("z", z);
    params.validate();
}

GaugeReading WaveGauge::read(const std::vector<WaveComponent>& components, double t) {
    const GaugeReading r =
        m_havePrevious ? readGauge(components, m_x, m_z, t, m_previousX0, m_previousZ0, m_params)
                       : readGauge(components, m_x, m_z, t, m_x, m_z, m_params);
    m_havePrevious = r.status != GaugeStatus::NotConverged;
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
