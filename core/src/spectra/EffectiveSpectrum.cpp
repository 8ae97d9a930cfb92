// The effective spectrum of a component set.
#include <seastate/core/spectra/EffectiveSpectrum.h>

#include <algorithm>
#include <cmath>

namespace seastate::core {

std::vector<EffectiveSpectrumPoint>
effectiveSpectrum(const std::vector<WaveComponent>& components) {
    std::vector<const WaveComponent*> sorted;
    sorted.reserve(components.size());
    for (const WaveComponent& c : components) {
        if (c.dw > 0.0) {
            sorted.push_back(&c);
        }
    }
    std::sort(sorted.begin(), sorted.end(), [](const WaveComponent* a, const WaveComponent* b) {
        return binFrequency(*a) < binFrequency(*b);
    });
    std::vector<EffectiveSpectrumPoint> points;
    for (const WaveComponent* c : sorted) {
        const double w = binFrequency(*c); // components drawn inside a bin share its point
        if (points.empty() || std::abs(w - points.back().w) > 1e-9 * std::abs(w)) {
            points.push_back({w, 0.0, 0, 0.0});
        }
        points.back().density += c->amplitude * c->amplitude / (2.0 * c->dw); // eq. 6 inverted
        ++points.back().components;
        points.back().dw = std::max(points.back().dw, c->dw);
    }
    return points;
}

} // namespace seastate::core
