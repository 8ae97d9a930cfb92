// Wave gauges of a session's record: Eulerian gauges at fixed positions (WaveGauge) and their
// records of the elevation and horizontal displacement, sampled every kInterval of simulated
// time. SessionRecord samples them as it steps its session.
#pragma once

#include <seastate/core/records/RecordStatistics.h>
#include <seastate/core/records/WaveGauge.h>
#include <seastate/core/spectra/WaveComponent.h>

#include <cstddef>
#include <string>
#include <vector>

namespace seastate::core {

/// One gauge and what it recorded.
struct GaugeRecord {
    GaugeRecord(double atX, double atZ) : x(atX), z(atZ) {}
    double x; ///< the gauge's position (m)
    double z;
    std::vector<double> t; ///< sample times (s), every GaugeRecords::kInterval
    /// Elevation at the gauge (m): the highest surface crossing where the surface folds over it;
    /// NaN where no rest point was found.
    std::vector<double> eta;
    std::vector<double> dx; ///< horizontal displacement of the water found there (m)
    std::vector<double> dz;
    std::vector<unsigned char> overhang; ///< 1 where the surface folds over the gauge, else 0
    std::size_t folded = 0;              ///< samples where the surface folded over the gauge
};

class GaugeRecords {
public:
    /// Sample interval (s of simulated time): 10 samples a second resolve every simulated
    /// frequency (the band ends below 5 rad/s, far under the 31 rad/s Nyquist frequency).
    static constexpr double kInterval = 0.1;
    /// Longest record kept (s); older samples are dropped.
    static constexpr double kMaxSeconds = 3600.0;
    /// Gauges at most (each costs a Newton solve per sample).
    static constexpr std::size_t kMaxGauges = 16;

    /// Adds a gauge at (x, z) (m, finite); throws std::invalid_argument for a bad position or
    /// beyond kMaxGauges. Returns its index.
    std::size_t add(double x, double z);
    /// Removes gauge i (ignored when out of range).
    void remove(std::size_t i);
    const std::vector<GaugeRecord>& gauges() const { return m_gauges; }
    bool empty() const { return m_gauges.empty(); }

    /// The index n of the first sample time n kInterval at or after t (s).
    static long long firstSampleAt(double t);
    static double sampleTime(long long n) { return static_cast<double>(n) * kInterval; }
    /// Reads every gauge of the sea `waves` at time t (s): a sample at a grid time later than the
    /// last one recorded. `choppiness` is the evaluator's lambda.
    void sample(const std::vector<WaveComponent>& waves, double t, double choppiness);
    /// Drops the samples later than t (s): after the session moved back in time.
    void truncateAfter(double t);
    /// Drops every sample (a new sea); the gauges stay.
    void clearRecords();

    /// Statistics of gauge i's record (analyseRecord), or none (empty optional semantics:
    /// `ok` false) with fewer than 64 samples or a fold in the last samples.
    struct Analysis {
        bool ok = false;
        RecordStatistics statistics;
    };
    Analysis analyse(std::size_t i) const;

    /// The records as CSV, the columns of `seastate probe --gauge`, with
    /// the gauges' positions in a comment line first: t,eta_1,dx_1,dz_1,folded_1,...
    std::string csv() const;

private:
    std::vector<GaugeRecord> m_gauges;
};

} // namespace seastate::core
