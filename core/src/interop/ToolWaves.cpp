// The tools' frame of the linear sea (see ToolWaves.h).
#include <seastate/core/common/Angles.h>
#include <seastate/core/interop/ToolWaves.h>

#include <cmath>

namespace seastate::core {

double toolHeadingDeg(double theta) {
    double b = std::fmod(-radToDeg(theta), 360.0); // in (-360, 360)
    if (b <= -180.0) {
        b += 360.0;
    } else if (b > 180.0) {
        b -= 360.0;
    }
    return b;
}

double wrapPhase(double phase) {
    double p = std::fmod(phase, 2.0 * kPi);
    if (p < 0.0) {
        p += 2.0 * kPi;
    }
    return p >= 2.0 * kPi ? 0.0 : p;
}

std::vector<ToolWave> toolWaves(const std::vector<WaveComponent>& components, double timeOrigin) {
    std::vector<ToolWave> waves;
    waves.reserve(components.size());
    for (const WaveComponent& c : components) {
        if (!(c.amplitude > 0.0)) {
            continue;
        }
        ToolWave t;
        t.w = c.w;
        t.k = c.k;
        t.amplitude = c.amplitude;
        t.headingDeg = toolHeadingDeg(c.theta);
        // w timeOrigin reduced first: at large times the product loses the phase otherwise.
        t.phase = wrapPhase(c.phase - std::fmod(c.w * timeOrigin, 2.0 * kPi));
        waves.push_back(t);
    }
    return waves;
}

double toolElevation(const std::vector<ToolWave>& waves, double x, double y, double t) {
    double eta = 0.0;
    for (const ToolWave& c : waves) {
        const double b = degToRad(c.headingDeg);
        eta +=
            c.amplitude * std::cos(c.k * (x * std::cos(b) + y * std::sin(b)) - c.w * t + c.phase);
    }
    return eta;
}

} // namespace seastate::core
