// Options naming a model reject an unknown name with the list of accepted names, taken from the
// enum's core name table.
#include "CliRunner.h"

#include <seastate/core/common/Compression.h>
#include <seastate/core/spectra/SeaParams.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/core/spectra/Spreading.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace seastate;
using test::runCli;
using test::seastateExecutable;

namespace {

void expectRejected(const std::vector<std::string>& args, const std::string& option,
                    const std::string& accepted) {
    const test::CliResult r = runCli(seastateExecutable(), args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("must be one of " + accepted + " (got \"bogus\")"), std::string::npos)
        << r.err;
}

} // namespace

TEST(NameOptions, UnknownModelNamesListTheAcceptedOnes) {
    expectRejected({"summary", "--spectrum", "bogus"}, "--spectrum",
                   core::joinedNames<core::SpectrumModel>("", {core::SpectrumModel::Measured}));
    expectRejected({"summary", "--spreading", "bogus"}, "--spreading",
                   core::joinedNames<core::SpreadingModel>());
    expectRejected({"summary", "--frequencies", "bogus"}, "--frequencies",
                   core::joinedNames<core::FrequencySampling>());
    expectRejected({"run", "--out", "unused", "--compression", "bogus"}, "--compression",
                   core::joinedNames<core::Compression>());
}

TEST(NameOptions, EveryTableNameIsAccepted) {
    for (const std::string& name : core::namesOf<core::SpreadingModel>()) {
        const test::CliResult r = runCli(seastateExecutable(), {"summary", "--spreading", name});
        EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    }
}
