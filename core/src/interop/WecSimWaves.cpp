// WEC-Sim's imported waves (see WecSimWaves.h; formulas from WEC-Sim's waveClass.m).
#include <seastate/core/common/Angles.h>
#include <seastate/core/interop/WecSimWaves.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <stdexcept>

namespace seastate::core {
namespace {

void append(std::string& out, double v) {
    char buffer[40];
    const int n = std::snprintf(buffer, sizeof buffer, "%.17g", v);
    out.append(buffer, static_cast<std::size_t>(n));
}

} // namespace

std::vector<WecSimRow> wecSimSpectrum(const std::vector<ToolWave>& waves) {
    std::vector<std::pair<double, std::complex<double>>> lines; // w, sum a e^{-i phi}
    lines.reserve(waves.size());
    for (const ToolWave& c : waves) {
        lines.emplace_back(c.w, std::polar(c.amplitude, -c.phase));
    }
    std::sort(lines.begin(), lines.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::pair<double, std::complex<double>>> merged;
    for (const auto& line : lines) {
        if (!merged.empty() && merged.back().first == line.first) {
            merged.back().second += line.second;
        } else {
            merged.push_back(line);
        }
    }
    if (merged.size() < 2) {
        throw std::invalid_argument(
            "WEC-Sim's spectrumImport needs at least two frequencies (got " +
            std::to_string(merged.size()) + ")");
    }
    const std::size_t n = merged.size();
    std::vector<WecSimRow> rows;
    for (std::size_t i = 0; i < n; ++i) {
        // WEC-Sim's widths: w(2) - w(1), (w(i+1) - w(i-1)) / 2, w(n) - w(n-1).
        const double dw = i == 0       ? merged[1].first - merged[0].first
                          : i + 1 == n ? merged[n - 1].first - merged[n - 2].first
                                       : 0.5 * (merged[i + 1].first - merged[i - 1].first);
        const double a = std::abs(merged[i].second);
        WecSimRow row;
        row.frequencyHz = merged[i].first / (2.0 * kPi);
        row.density = kPi * a * a / dw; // a = sqrt(2 (S_f / 2 pi) dw)
        row.phase = wrapPhase(std::arg(merged[i].second));
        rows.push_back(row);
    }
    return rows;
}

std::string wecSimSpectrumText(const std::vector<WecSimRow>& rows) {
    std::string out;
    for (const WecSimRow& r : rows) {
        append(out, r.frequencyHz);
        out += ' ';
        append(out, r.density);
        out += ' ';
        append(out, r.phase);
        out += '\n';
    }
    return out;
}

std::string wecSimElevationText(const std::vector<ToolWave>& waves, double duration, double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(duration) || duration < dt) {
        throw std::invalid_argument("the elevation record needs dt > 0 s and a duration >= dt");
    }
    const double steps = std::floor(duration / dt * (1.0 + 1e-12));
    if (steps > 1e7) {
        throw std::invalid_argument("the elevation record would have more than 1e7 lines");
    }
    std::string out;
    for (long long i = 0; i <= static_cast<long long>(steps); ++i) {
        const double t = static_cast<double>(i) * dt;
        append(out, t);
        out += ' ';
        append(out, toolElevation(waves, 0.0, 0.0, t));
        out += '\n';
    }
    return out;
}

} // namespace seastate::core
