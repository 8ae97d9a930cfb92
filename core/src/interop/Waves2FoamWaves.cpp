// waves2Foam's irregular inlet (see Waves2FoamWaves.h; formula from waves2Foam's irregular.C).
#include <seastate/core/common/Angles.h>
#include <seastate/core/interop/Waves2FoamWaves.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace seastate::core {
namespace {

std::string number(double v) {
    char buffer[40];
    const int n = std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return {buffer, static_cast<std::size_t>(n)};
}

void appendScalars(std::string& out, const char* key, const std::vector<double>& values) {
    out += "    ";
    out += key;
    out += " nonuniform List<scalar> " + std::to_string(values.size()) + "\n    (\n";
    for (const double v : values) {
        out += "        " + number(v) + "\n";
    }
    out += "    );\n";
}

} // namespace

std::string waves2FoamInletCoeffs(const std::vector<ToolWave>& waves, double depth) {
    if (waves.empty()) {
        throw std::invalid_argument("waves2Foam's irregular waves need at least one component");
    }
    if (!(depth > 0.0) || !std::isfinite(depth)) {
        throw std::invalid_argument("waves2Foam's irregular waves need a finite depth > 0 m");
    }
    std::vector<double> amplitude;
    std::vector<double> frequency;
    std::vector<double> phaselag;
    for (const ToolWave& c : waves) {
        amplitude.push_back(c.amplitude);
        frequency.push_back(c.w / (2.0 * kPi));
        phaselag.push_back(wrapPhase(-c.phase));
    }
    std::string out = "// waves2Foam irregular inlet written by SeaState:\n"
                      "// eta = sum amplitude cos(2 pi frequency t - waveNumber & x + phaselag)\n"
                      "inletCoeffs\n{\n    waveType irregular;\n    N " +
                      std::to_string(waves.size()) + ";\n    depth " + number(depth) +
                      ";\n    Tsoft 0;\n";
    appendScalars(out, "amplitude", amplitude);
    appendScalars(out, "frequency", frequency);
    appendScalars(out, "phaselag", phaselag);
    out += "    waveNumber nonuniform List<vector> " + std::to_string(waves.size()) + "\n    (\n";
    for (const ToolWave& c : waves) {
        const double b = degToRad(c.headingDeg);
        out += "        (" + number(c.k * std::cos(b)) + " " + number(c.k * std::sin(b)) + " 0)\n";
    }
    out += "    );\n}\n";
    return out;
}

} // namespace seastate::core
