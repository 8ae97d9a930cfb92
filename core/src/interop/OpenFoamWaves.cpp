// SeaState's components as OpenFOAM v1912's irregularMultiDirectional wave model reads them.
//
// v1912 (src/waveModels/waveGenerationModels/derived/irregularMultiDirectional) sums, in the
// inlet patch's local frame (X along the inward normal, Z up against g, Y = Z x X),
//   eta = sum H/2 cos(K X cos beta + K Y sin beta - 2 pi t / T + psi),
// with K = 2 pi / L from L = L0 tanh(2 pi h / L) (L0 = g T^2 / (2 pi)) and beta = waveDirs in
// degrees. SeaState's eta = sum a cos(k (x cos theta + z sin theta) - w t + phi) has y up and z
// south; with X east, Y north, Z up (right-handed both), x = X - X0, z = -(Y - Y0), t = t_of + t0:
//   x cos theta + z sin theta = (X - X0) cos(-theta) + (Y - Y0) sin(-theta),
// so beta = -theta, H = 2 a, T = 2 pi / w and psi = phi - w t0 - k (X0 cos beta + Y0 sin beta).
#include <seastate/core/common/Angles.h>
#include <seastate/core/interop/OpenFoamWaves.h>

#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace seastate::core {

namespace {

bool isFoamWord(const std::string& s) {
    if (s.empty() || s.size() > 255) {
        return false;
    }
    for (const char c : s) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
        if (!ok) {
            return false;
        }
    }
    return true;
}

void checkOptions(const OpenFoamWaveOptions& o) {
    if (!(std::isfinite(o.waterDepth) && o.waterDepth > 0.0)) {
        throw std::invalid_argument("waterDepth must be a finite depth > 0 (m)");
    }
    if (!(std::isfinite(o.gravity) && o.gravity > 0.0)) {
        throw std::invalid_argument("gravity must be finite and > 0 (m/s^2)");
    }
    if (!(std::isfinite(o.rampTime) && o.rampTime > 0.0)) {
        throw std::invalid_argument("rampTime must be finite and > 0 (s)");
    }
    if (o.paddles < 1 || o.paddles > 100000) {
        throw std::invalid_argument("paddles must be 1 to 100000");
    }
    if (!std::isfinite(o.originX) || !std::isfinite(o.originY)) {
        throw std::invalid_argument("origin must be finite (m)");
    }
    if (!std::isfinite(o.startTime)) {
        throw std::invalid_argument("startTime must be finite (s)");
    }
}

OpenFoamWave convert(const WaveComponent& c, std::size_t index, const OpenFoamWaveOptions& o) {
    const std::string name = "component " + std::to_string(index);
    if (!(std::isfinite(c.w) && std::isfinite(c.k) && std::isfinite(c.theta) &&
          std::isfinite(c.phase) && std::isfinite(c.amplitude))) {
        throw std::invalid_argument(name + " has a non-finite field");
    }
    if (!(c.w > 0.0 && c.k > 0.0 && c.amplitude >= 0.0)) {
        throw std::invalid_argument(name + " needs w > 0, k > 0 and amplitude >= 0");
    }
    // v1912 derives K from T and waterDepthRef: the sea must be the one of that depth.
    const double dispersion = o.gravity * c.k * std::tanh(c.k * o.waterDepth);
    if (std::abs(dispersion - c.w * c.w) > 1e-6 * c.w * c.w) {
        throw std::invalid_argument(name + ": its k does not satisfy w^2 = g k tanh(k h) for " +
                                    "waterDepth h; build the sea for the tank's depth");
    }
    OpenFoamWave out;
    out.period = kTwoPi / c.w;
    out.height = 2.0 * c.amplitude;
    const double beta = wrapAngle(-c.theta); // [-pi, pi)
    out.directionDeg = beta == -kPi ? 180.0 : radToDeg(beta);
    const double shift =
        c.w * o.startTime + c.k * (o.originX * std::cos(beta) + o.originY * std::sin(beta));
    double psi = wrapAngle(c.phase - shift);
    if (psi < 0.0) {
        psi += kTwoPi;
    }
    out.phase = psi;
    return out;
}

template <typename Field>
void writeList(std::ostringstream& os, const char* key,
               const std::vector<std::vector<OpenFoamWave>>& rows, Field field) {
    os << "    " << key << "\n    " << rows.size() << "\n    (\n";
    for (const auto& row : rows) {
        os << "        (";
        for (std::size_t j = 0; j < row.size(); ++j) {
            os << (j == 0 ? "" : " ") << field(row[j]);
        }
        os << ")\n";
    }
    os << "    );\n";
}

} // namespace

std::vector<std::vector<OpenFoamWave>> openFoamWaves(const std::vector<WaveComponent>& components,
                                                     const OpenFoamWaveOptions& options) {
    checkOptions(options);
    std::vector<std::vector<OpenFoamWave>> rows;
    for (std::size_t i = 0; i < components.size(); ++i) {
        const OpenFoamWave wave = convert(components[i], i, options);
        if (rows.empty() || components[i].w != components[i - 1].w) {
            rows.emplace_back();
        }
        rows.back().push_back(wave);
    }
    return rows;
}

std::string openFoamWaveProperties(const std::vector<WaveComponent>& components,
                                   const OpenFoamWaveOptions& options) {
    if (!isFoamWord(options.patch)) {
        throw std::invalid_argument("patch must be an OpenFOAM word (letters, digits, _ . -)");
    }
    if (!isFoamWord(options.alpha)) {
        throw std::invalid_argument("alpha must be an OpenFOAM word (letters, digits, _ . -)");
    }
    const auto rows = openFoamWaves(components, options);
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os << std::setprecision(17);
    os << "// Written by SeaState: the linear sea of " << components.size()
       << " components for OpenFOAM v1912's irregularMultiDirectional wave model.\n"
       << "// X east, Y north, Z up; the inlet's inward normal along +X; constant/g (0 0 -"
       << options.gravity << ").\n"
       << "// SeaState's (x, z) = (0, 0) is (X, Y) = (" << options.originX << ", "
       << options.originY << "); OpenFOAM's t = 0 is SeaState's t = " << options.startTime
       << " s.\n"
       << "// waveDirs = -theta (deg, toward, from +X toward +Y); wavePhases = phi - w t0\n"
       << "// - k (X0 cos beta + Y0 sin beta) (rad); waveHeights = 2 a; wavePeriods = 2 pi / w.\n"
       << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
       << "    class       dictionary;\n    location    \"constant\";\n"
       << "    object      waveProperties;\n}\n\n"
       << options.patch << "\n{\n"
       << "    alpha           " << options.alpha << ";\n"
       << "    waveModel       irregularMultiDirectional;\n"
       << "    nPaddle         " << options.paddles << ";\n"
       << "    rampTime        " << options.rampTime << ";\n"
       << "    activeAbsorption " << (options.activeAbsorption ? "yes" : "no") << ";\n"
       << "    waterDepthRef   " << options.waterDepth << ";\n\n";
    writeList(os, "wavePeriods", rows, [](const OpenFoamWave& w) { return w.period; });
    writeList(os, "waveHeights", rows, [](const OpenFoamWave& w) { return w.height; });
    writeList(os, "wavePhases", rows, [](const OpenFoamWave& w) { return w.phase; });
    writeList(os, "waveDirs", rows, [](const OpenFoamWave& w) { return w.directionDeg; });
    os << "}\n";
    return os.str();
}

} // namespace seastate::core
