// OpenFAST's wave inputs (see OpenFastWaves.h; formats from OpenFAST's UserWaves.f90).
#include <seastate/core/common/Angles.h>
#include <seastate/core/interop/OpenFastWaves.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

namespace seastate::core {
namespace {

void append(std::string& out, double value, const char* format = "%.12g") {
    char buffer[40];
    const int n = std::snprintf(buffer, sizeof buffer, format, value);
    out.append(buffer, static_cast<std::size_t>(n));
}

/// Whether n has no prime factor above 23 (OpenFAST's PSF with its first 9 primes).
bool smallFactors(long long n) {
    for (const long long p : {2, 3, 5, 7, 11, 13, 17, 19, 23}) {
        while (n % p == 0) {
            n /= p;
        }
    }
    return n == 1;
}

std::string show(double value) {
    std::string out;
    append(out, value);
    return out;
}

} // namespace

long long openFastSteps(const OpenFastTiming& timing) {
    if (!(timing.waveDt > 0.0) || !std::isfinite(timing.waveDt) || !(timing.waveTMax > 0.0) ||
        !std::isfinite(timing.waveTMax)) {
        throw std::invalid_argument("WaveTMax and WaveDT must be finite and > 0 s");
    }
    const double ratio = timing.waveTMax / timing.waveDt;
    if (ratio > 1e8) {
        throw std::invalid_argument("WaveTMax / WaveDT must be at most 1e8 (got " + show(ratio) +
                                    ")");
    }
    const auto n = static_cast<long long>(std::llround(ratio));
    if (std::abs(ratio - static_cast<double>(n)) > 1e-9 * ratio || n < 2) {
        throw std::invalid_argument("WaveTMax must be a whole multiple of WaveDT (got " +
                                    show(timing.waveTMax) + " s / " + show(timing.waveDt) +
                                    " s = " + show(ratio) + ")");
    }
    if (n % 2 != 0 || !smallFactors(n / 2)) {
        long long next = n + (n % 2);
        while (!smallFactors(next / 2)) {
            next += 2;
        }
        throw std::invalid_argument(
            "WaveTMax / WaveDT = " + std::to_string(n) +
            " must be even with half a product of primes <= 23, as OpenFAST's FFT needs (it "
            "would change the record otherwise); the next that works is " +
            std::to_string(next) +
            ", WaveTMax = " + show(static_cast<double>(next) * timing.waveDt) + " s");
    }
    return n;
}

std::string openFastComponents(const std::vector<ToolWave>& waves, double waveTMax) {
    if (!(waveTMax > 0.0) || !std::isfinite(waveTMax)) {
        throw std::invalid_argument("WaveTMax must be finite and > 0 s");
    }
    const double step = 2.0 * kPi / waveTMax;
    std::set<long long> used;
    std::string out = "! SeaState wave components for OpenFAST SeaState WaveMod = 7, WaveTMax = ";
    append(out, waveTMax);
    out += " s\n! eta = sum H/2 cos(w t - k (X cos(heading) + Y sin(heading)) + phase)\n"
           "! w (rad/s)   H (m)   heading (deg)   phase (deg)\n";
    for (const ToolWave& c : waves) {
        const double ratio = c.w / step;
        const auto n = static_cast<long long>(std::llround(ratio));
        if (std::abs(ratio - static_cast<double>(n)) > 1e-6 || n < 1) {
            throw std::invalid_argument(
                "OpenFAST needs every w to be a whole multiple of 2 pi / WaveTMax = " + show(step) +
                " rad/s; w = " + show(c.w) +
                " rad/s is not: use --frequencies periodic with --frequency-period " +
                show(waveTMax));
        }
        if (!used.insert(n).second) {
            throw std::invalid_argument(
                "OpenFAST takes each frequency once; w = " + show(c.w) +
                " rad/s appears twice: use --frequencies periodic with --frequency-period " +
                show(waveTMax));
        }
        append(out, static_cast<double>(n) * step, "%.17g");
        out += ' ';
        append(out, 2.0 * c.amplitude);
        out += ' ';
        append(out, c.headingDeg);
        out += ' ';
        append(out, radToDeg(wrapPhase(-c.phase)));
        out += '\n';
    }
    return out;
}

std::string openFastElevation(const std::vector<ToolWave>& waves, const OpenFastTiming& timing) {
    const long long n = openFastSteps(timing);
    std::string out;
    out += "Time (s)  Elevation (m)\n";
    for (long long i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) * timing.waveDt;
        append(out, t);
        out += ' ';
        append(out, toolElevation(waves, 0.0, 0.0, t));
        out += '\n';
    }
    return out;
}

std::vector<std::array<double, 3>> openFastGridNodes(const OpenFastGrid& g) {
    const auto require = [](bool ok, const std::string& what) {
        if (!ok) {
            throw std::invalid_argument(what);
        }
    };
    require(g.nx >= 2 && g.nx <= 100, "NX must be in [2, 100]");
    require(g.ny >= 2 && g.ny <= 100, "NY must be in [2, 100]");
    require(g.nz >= 2 && g.nz <= 100, "NZ must be in [2, 100]");
    require(g.xHalfWidth > 0.0 && g.xHalfWidth <= 1e5, "X_HalfWidth must be in (0, 1e5] m");
    require(g.yHalfWidth > 0.0 && g.yHalfWidth <= 1e5, "Y_HalfWidth must be in (0, 1e5] m");
    require(g.zDepth > 0.0 && g.zDepth <= 1e5, "Z_Depth must be in (0, 1e5] m");
    const double dx = g.xHalfWidth / (g.nx - 1);
    const double dy = g.yHalfWidth / (g.ny - 1);
    const double dtheta = kPi / (2.0 * (g.nz - 1));
    std::vector<std::array<double, 3>> nodes;
    for (int k = 0; k < g.nz; ++k) {
        const double z = -(1.0 - std::cos(static_cast<double>(g.nz - 1 - k) * dtheta)) * g.zDepth;
        for (int j = 0; j < 2 * g.ny - 1; ++j) {
            for (int i = 0; i < 2 * g.nx - 1; ++i) {
                nodes.push_back({-g.xHalfWidth + dx * i, -g.yHalfWidth + dy * j, z});
            }
        }
    }
    return nodes;
}

const std::array<const char*, 8>& openFastKinematicsExtensions() {
    static const std::array<const char*, 8> names{".Vxi", ".Vyi", ".Vzi",  ".Axi",
                                                  ".Ayi", ".Azi", ".DynP", ".Elev"};
    return names;
}

std::vector<std::string> openFastKinematics(const Kinematics& kinematics, const OpenFastGrid& grid,
                                            const OpenFastTiming& timing) {
    const long long steps = openFastSteps(timing);
    const std::vector<std::array<double, 3>> nodes = openFastGridNodes(grid);
    const int nx = 2 * grid.nx - 1;
    const int ny = 2 * grid.ny - 1;
    if (grid.zDepth > kinematics.params().depth) {
        throw std::invalid_argument("Z_Depth must not reach below the bed (depth " +
                                    show(kinematics.params().depth) + " m)");
    }
    std::vector<std::string> files(8);
    const std::array<const char*, 8> what{"x velocity (m/s)",       "y velocity (m/s)",
                                          "z velocity (m/s)",       "x acceleration (m/s^2)",
                                          "y acceleration (m/s^2)", "z acceleration (m/s^2)",
                                          "dynamic pressure (Pa)",  "elevation (m)"};
    for (std::size_t f = 0; f < files.size(); ++f) {
        std::string& out = files[f];
        out += "! SeaState wave kinematics for OpenFAST SeaState WaveMod = 6: ";
        out += what[f];
        out += "\n! WaveTMax = ";
        append(out, timing.waveTMax);
        out += " s, WaveDT = ";
        append(out, timing.waveDt);
        out += " s; NX = " + std::to_string(grid.nx) + ", NY = " + std::to_string(grid.ny) +
               ", NZ = " + std::to_string(grid.nz) + "\n! X_HalfWidth = ";
        append(out, grid.xHalfWidth);
        out += " m, Y_HalfWidth = ";
        append(out, grid.yHalfWidth);
        out += " m, Z_Depth = ";
        append(out, grid.zDepth);
        out += " m\n";
        out += f == 7 ? "! per time step NY lines of NX values (X along a line, then Y)\n"
                      : "! per time step NY * NZ lines of NX values (X along a line, then Y, "
                        "then Z from the deepest)\n";
        for (int line = 5; line <= 13; ++line) {
            out += "!\n";
        }
    }
    for (long long m = 0; m <= steps; ++m) {
        const double t = static_cast<double>(m) * timing.waveDt;
        std::size_t node = 0;
        for (int k = 0; k < grid.nz; ++k) {
            for (int j = 0; j < ny; ++j) {
                for (int i = 0; i < nx; ++i, ++node) {
                    const std::array<double, 3>& p = nodes[node];
                    // OpenFAST (X, Y, Z) is SeaState (x, -z, y).
                    const KinematicsSample s = kinematics.atPoint(p[0], p[2], -p[1], t);
                    const double values[7] = {
                        s.velocity[0],      -s.velocity[2],    s.velocity[1],    s.acceleration[0],
                        -s.acceleration[2], s.acceleration[1], s.dynamicPressure};
                    for (std::size_t f = 0; f < 7; ++f) {
                        if (i > 0) {
                            files[f] += ' ';
                        }
                        if (s.wet) {
                            append(files[f], values[f]);
                        } else {
                            files[f] += "dry";
                        }
                    }
                    if (k == grid.nz - 1) { // the surface layer's points give the elevation
                        if (i > 0) {
                            files[7] += ' ';
                        }
                        append(files[7], s.elevation);
                    }
                }
                for (std::size_t f = 0; f < 7; ++f) {
                    files[f] += '\n';
                }
                if (k == grid.nz - 1) {
                    files[7] += '\n';
                }
            }
        }
    }
    return files;
}

} // namespace seastate::core
