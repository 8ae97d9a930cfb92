// Sampling, trimming and writing the gauge records of a session.
#include <seastate/core/common/Limits.h>
#include <seastate/core/records/GaugeRecords.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace seastate::core {
namespace {

void dropFront(GaugeRecord& record, std::size_t count) {
    const auto n = static_cast<std::ptrdiff_t>(count);
    record.t.erase(record.t.begin(), record.t.begin() + n);
    record.eta.erase(record.eta.begin(), record.eta.begin() + n);
    record.dx.erase(record.dx.begin(), record.dx.begin() + n);
    record.dz.erase(record.dz.begin(), record.dz.begin() + n);
    record.overhang.erase(record.overhang.begin(), record.overhang.begin() + n);
}

std::string number(double value) {
    if (!std::isfinite(value)) {
        return "nan";
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", value);
    return text;
}

} // namespace

std::size_t GaugeRecords::add(double x, double z) {
    if (m_gauges.size() >= kMaxGauges) {
        throw std::invalid_argument("at most " + std::to_string(kMaxGauges) +
                                    " gauges can be shown at once");
    }
    if (!limits::kViewpoint.contains(x) || !limits::kViewpoint.contains(z)) {
        throw std::invalid_argument("a gauge position must be finite, within " +
                                    limits::toString(limits::kViewpoint) + " m");
    }
    m_gauges.emplace_back(x, z);
    return m_gauges.size() - 1;
}

void GaugeRecords::remove(std::size_t i) {
    if (i < m_gauges.size()) {
        m_gauges.erase(m_gauges.begin() + static_cast<std::ptrdiff_t>(i));
    }
}

long long GaugeRecords::firstSampleAt(double t) {
    // The factor keeps a time on the grid from losing its sample to rounding.
    return static_cast<long long>(std::ceil(t / kInterval * (1.0 - 1.0e-12)));
}

void GaugeRecords::sample(const std::vector<WaveComponent>& waves, double t, double choppiness) {
    GaugeSolverParams params;
    params.choppiness = choppiness;
    for (GaugeRecord& record : m_gauges) {
        if (!record.t.empty() && t <= record.t.back()) {
            continue;
        }
        // From the last sample's rest point, or from the gauge's position for the first sample
        // (readGauge: the highest crossing where the surface folds over the gauge); the
        // choppiness is the current one.
        const GaugeReading reading = readGauge(
            waves, record.x, record.z, t, record.t.empty() ? record.x : record.x - record.dx.back(),
            record.t.empty() ? record.z : record.z - record.dz.back(), params);
        const bool ok = reading.status != GaugeStatus::NotConverged;
        const bool folded = reading.status == GaugeStatus::Folded;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        record.t.push_back(t);
        record.eta.push_back(ok ? reading.sample.dy : nan);
        record.dx.push_back(ok ? reading.sample.dx : 0.0);
        record.dz.push_back(ok ? reading.sample.dz : 0.0);
        record.overhang.push_back(folded ? 1 : 0);
        record.folded += folded ? 1U : 0U;
        const auto keep = static_cast<std::size_t>(kMaxSeconds / kInterval) + 1;
        if (record.t.size() > keep) {
            dropFront(record, record.t.size() - keep);
        }
    }
}

void GaugeRecords::truncateAfter(double t) {
    for (GaugeRecord& record : m_gauges) {
        const auto end = std::upper_bound(record.t.begin(), record.t.end(), t);
        const auto n = static_cast<std::size_t>(end - record.t.begin());
        record.t.resize(n);
        record.eta.resize(n);
        record.dx.resize(n);
        record.dz.resize(n);
        record.overhang.resize(n);
        record.folded =
            static_cast<std::size_t>(std::count(record.overhang.begin(), record.overhang.end(), 1));
    }
}

void GaugeRecords::clearRecords() {
    truncateAfter(-1.0);
}

GaugeRecords::Analysis GaugeRecords::analyse(std::size_t i) const {
    Analysis analysis;
    if (i >= m_gauges.size()) {
        return analysis;
    }
    const GaugeRecord& record = m_gauges[i];
    // The longest stretch at the end with a reading in every sample.
    std::size_t first = record.eta.size();
    while (first > 0 && !std::isnan(record.eta[first - 1])) {
        --first;
    }
    if (record.eta.size() - first < 64) {
        return analysis;
    }
    const std::vector<double> t(record.t.begin() + static_cast<std::ptrdiff_t>(first),
                                record.t.end());
    const std::vector<double> eta(record.eta.begin() + static_cast<std::ptrdiff_t>(first),
                                  record.eta.end());
    // Welch segments follow the record (RecordOptions: a quarter of it, about seven
    // half-overlapping segments); the statistics say whether Tp is resolved yet.
    const RecordOptions options;
    try {
        analysis.statistics = analyseRecord(t, eta, options);
        analysis.ok = true;
    } catch (const std::invalid_argument&) {
        analysis.ok = false; // uneven steps cannot happen on the sample grid; nothing to show
    }
    return analysis;
}

std::string GaugeRecords::csv() const {
    std::string text = "# SeaState wave gauges (Eulerian):";
    for (std::size_t g = 0; g < m_gauges.size(); ++g) {
        text += " " + std::to_string(g + 1) + " at x=" + number(m_gauges[g].x) +
                " z=" + number(m_gauges[g].z) + " m;";
    }
    text += "\nt";
    for (std::size_t g = 1; g <= m_gauges.size(); ++g) {
        const std::string n = std::to_string(g);
        for (const char* column : {",eta_", ",dx_", ",dz_", ",folded_"}) {
            text += column;
            text += n;
        }
    }
    text += '\n';
    // Gauges added at different times start at different samples: rows cover the union of the
    // sample times, a gauge without a sample there writes empty cells.
    std::vector<double> times;
    for (const GaugeRecord& record : m_gauges) {
        times.insert(times.end(), record.t.begin(), record.t.end());
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    std::vector<std::size_t> at(m_gauges.size(), 0);
    for (const double t : times) {
        text += number(t);
        for (std::size_t g = 0; g < m_gauges.size(); ++g) {
            const GaugeRecord& record = m_gauges[g];
            if (at[g] < record.t.size() && record.t[at[g]] == t) {
                text += "," + number(record.eta[at[g]]) + "," + number(record.dx[at[g]]) + "," +
                        number(record.dz[at[g]]) + "," + std::to_string(record.overhang[at[g]]);
                ++at[g];
            } else {
                text += ",,,,";
            }
        }
        text += '\n';
    }
    return text;
}

} // namespace seastate::core
