// The wave gauges' records of a session (core::GaugeRecords): sample times on the record's grid,
// the caps on gauges and samples, the window of kept samples.
#include <seastate/core/records/GaugeRecords.h>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace seastate;

TEST(GaugeRecords, sampleTimesAreOnTheGridAndATimeOnItKeepsItsSample) {
    EXPECT_EQ(core::GaugeRecords::firstSampleAt(0.0), 0);
    EXPECT_EQ(core::GaugeRecords::firstSampleAt(0.05), 1);
    EXPECT_EQ(core::GaugeRecords::firstSampleAt(1.5), 15);
    // 0.1 + 0.2 is a hair above 0.3: still sample 3.
    EXPECT_EQ(core::GaugeRecords::firstSampleAt(0.1 + 0.2), 3);
    EXPECT_EQ(core::GaugeRecords::firstSampleAt(0.31), 4);
    EXPECT_DOUBLE_EQ(core::GaugeRecords::sampleTime(15), 1.5);
}

TEST(GaugeRecords, gaugesAndTheirRecordsAreCapped) {
    core::GaugeRecords records;
    for (std::size_t i = 0; i < core::GaugeRecords::kMaxGauges; ++i) {
        EXPECT_EQ(records.add(static_cast<double>(i), 0.0), i);
    }
    EXPECT_THROW(records.add(99.0, 0.0), std::invalid_argument);
    while (records.gauges().size() > 1) {
        records.remove(records.gauges().size() - 1);
    }
    EXPECT_THROW(records.add(std::nan(""), 0.0), std::invalid_argument);
    // A calm sea (no components): every sample reads 0; the record keeps its last kMaxSeconds.
    const std::vector<core::WaveComponent> calm;
    const long long last =
        core::GaugeRecords::firstSampleAt(core::GaugeRecords::kMaxSeconds + 50.0);
    for (long long n = 0; n <= last; ++n) {
        records.sample(calm, core::GaugeRecords::sampleTime(n), 1.0);
    }
    const core::GaugeRecord& record = records.gauges().front();
    const auto kept =
        static_cast<std::size_t>(core::GaugeRecords::kMaxSeconds / core::GaugeRecords::kInterval) +
        1;
    EXPECT_EQ(record.t.size(), kept);
    EXPECT_NEAR(record.t.back(), core::GaugeRecords::kMaxSeconds + 50.0, 1e-6);
    EXPECT_NEAR(record.t.front(), 50.0, 1e-6);
    EXPECT_EQ(record.eta.back(), 0.0);
}
