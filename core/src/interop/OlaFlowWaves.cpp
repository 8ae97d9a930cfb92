// olaFlow's waveDict (see OlaFlowWaves.h; formulas from olaFlow's StokesIFun in waveFun.C).
#include <seastate/core/common/Angles.h>
#include <seastate/core/interop/OlaFlowWaves.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace seastate::core {
namespace {

void appendList(std::string& out, const char* key, const std::vector<double>& values) {
    out += key;
    out += "\n" + std::to_string(values.size()) + "\n(\n";
    for (const double v : values) {
        char buffer[40];
        const int n = std::snprintf(buffer, sizeof buffer, "    %.17g\n", v);
        out.append(buffer, static_cast<std::size_t>(n));
    }
    out += ");\n\n";
}

} // namespace

double olaFlowWaveLength(double depth, double period) {
    const double l0 = kOlaFlowGravity * period * period / (2.0 * kPi);
    double l = l0;
    for (int i = 1; i <= 100; ++i) {
        l = l0 * std::tanh(2.0 * kPi * depth / l);
    }
    return l;
}

std::string olaFlowWaveDict(const std::vector<ToolWave>& waves) {
    if (waves.size() < 2) {
        throw std::invalid_argument("olaFlow's irregular waves need at least two components (got " +
                                    std::to_string(waves.size()) + ")");
    }
    std::vector<double> periods;
    std::vector<double> heights;
    std::vector<double> phases;
    std::vector<double> dirs;
    for (const ToolWave& c : waves) {
        periods.push_back(2.0 * kPi / c.w);
        heights.push_back(2.0 * c.amplitude);
        phases.push_back(c.phase);
        dirs.push_back(c.headingDeg);
    }
    std::string out =
        "/*--------------------------------*- C++ -*----------------------------------*\\\n"
        "  olaFlow waveDict written by SeaState: eta = sum H/2 cos(kx x + ky y - w t + phase)\n"
        "\\*---------------------------------------------------------------------------*/\n"
        "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
        "    location    \"constant\";\n    object      waveDict;\n}\n\n"
        "waveType    irregular;\n\ngenAbs      1;\n\nabsDir     0.0;\n\nnPaddles    1;\n\n";
    appendList(out, "wavePeriods", periods);
    appendList(out, "waveHeights", heights);
    appendList(out, "wavePhases", phases);
    appendList(out, "waveDirs", dirs);
    return out;
}

} // namespace seastate::core
