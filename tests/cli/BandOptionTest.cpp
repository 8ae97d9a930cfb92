// --w-min/--w-max/--dw on the command line: both edges take the band's frequency range
// [0, 1000] rad/s (Limits.h kBandFrequency), the step its own (kBandStep); the ends are accepted,
// a value past them is a usage error naming the option, its range and the value.
#include "CliRunner.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace seastate;
using test::runCli;
using test::seastateExecutable;

namespace {

test::CliResult summaryWithBand(const std::string& wMin, const std::string& wMax,
                                const std::string& dw) {
    return runCli(seastateExecutable(), {"summary", "--w-min", wMin, "--w-max", wMax, "--dw", dw});
}

void expectUsageError(const test::CliResult& r, const std::string& message) {
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err, "seastate: " + message + "\n");
}

} // namespace

TEST(BandOption, TheUpperEdgeIsAcceptedAtTheRangesTop) {
    const test::CliResult r = summaryWithBand("999", "1000", "0.5");
    EXPECT_EQ(r.status, 0) << r.err;
}

TEST(BandOption, TheUpperEdgeTakesTheFrequencyRange) {
    expectUsageError(summaryWithBand("0.5", "1000.5", "0.25"),
                     "--w-max must be in [0, 1000] rad/s (got 1000.5)");
    expectUsageError(summaryWithBand("0", "-0.5", "0.25"),
                     "--w-max must be in [0, 1000] rad/s (got -0.5)");
    // 0 is inside the frequency range (not the step's, which starts at 1e-9): the edges' order is
    // what rejects it.
    expectUsageError(summaryWithBand("0", "0", "0.25"),
                     "--w-min must be below --w-max (got 0 and 0)");
}

TEST(BandOption, TheLowerEdgeAndTheStepKeepTheirRanges) {
    expectUsageError(summaryWithBand("-0.5", "1", "0.25"),
                     "--w-min must be in [0, 1000] rad/s (got -0.5)");
    expectUsageError(summaryWithBand("0.5", "1", "1000.5"),
                     "--dw must be in [1e-9, 1000] rad/s (got 1000.5)");
}
