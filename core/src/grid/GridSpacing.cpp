// The automatic grid spacing of a sea and its hysteresis.
#include "common/Validate.h"

#include <seastate/core/grid/GridSpacing.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/spectra/EffectiveSpectrum.h>

#include <algorithm>
#include <cmath>

namespace seastate::core {

double seaSpacing(double wMax, double peakWavelength, double gravity, int cells, int levels) {
    detail::requireInRange("peak wavelength (m)", peakWavelength, 0.0, 1e300, "finite and >= 0");
    if (cells < 1 || levels < 1 || levels > 62) {
        detail::fail("grid cells and levels", "cells >= 1 and levels in [1, 62]",
                     static_cast<double>(std::min(cells, levels)));
    }
    const double resolution = automaticSpacing(wMax, gravity); // validates wMax and gravity
    const double side = static_cast<double>(cells) * std::ldexp(1.0, levels - 1);
    const double coverage = kCoveredPeakWavelengths * peakWavelength / side;
    return std::clamp(std::max(resolution, coverage), kAutoSpacingMin, kAutoSpacingMax);
}

bool spacingNeedsRechoice(double current, double wanted) {
    if (!(current > 0.0) || !(wanted > 0.0)) {
        return false;
    }
    return wanted > kSpacingHysteresis * current || wanted * kSpacingHysteresis < current;
}

double livePeakFrequency(const std::vector<WaveComponent>& components) {
    double weighted = 0.0;
    double total = 0.0;
    const std::vector<EffectiveSpectrumPoint> points = effectiveSpectrum(components);
    double largest = 0.0;
    for (const EffectiveSpectrumPoint& p : points) {
        largest = std::max(largest, p.density);
    }
    if (!(largest > 0.0)) {
        return 0.0;
    }
    for (const EffectiveSpectrumPoint& p : points) {
        const double s = p.density / largest; // scaled: S^4 neither overflows nor underflows
        const double s4 = (s * s) * (s * s);
        weighted += p.w * s4;
        total += s4;
    }
    return total > 0.0 ? weighted / total : 0.0;
}

} // namespace seastate::core
