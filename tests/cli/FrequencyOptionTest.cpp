// Model options on the command line: --frequencies (random in-bin frequencies keep everything
// but w and k), the depth-limited warning of summary, and the TMA spectrum.
#include "CliRunner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace seastate;
using test::runCli;
using test::seastateExecutable;

TEST(FrequencyOption, RandomDrawsInsideEachBinAndKeepsPhasesAndHs) {
    const test::CliResult centre =
        runCli(seastateExecutable(), {"components", "--format", "json", "--seed", "4"});
    const test::CliResult random =
        runCli(seastateExecutable(),
               {"components", "--format", "json", "--seed", "4", "--frequencies", "random"});
    ASSERT_EQ(centre.status, 0) << centre.err;
    ASSERT_EQ(random.status, 0) << random.err;
    const auto c = nlohmann::json::parse(centre.out);
    const auto r = nlohmann::json::parse(random.out);
    EXPECT_EQ(r.at("hs_components"), c.at("hs_components"));
    ASSERT_EQ(r.at("components").size(), c.at("components").size());
    int moved = 0;
    for (std::size_t n = 0; n < r.at("components").size(); ++n) {
        const auto& a = c.at("components")[n];
        const auto& b = r.at("components")[n];
        EXPECT_EQ(b.at("phase"), a.at("phase"));
        EXPECT_EQ(b.at("amplitude"), a.at("amplitude"));
        const double dw = a.at("dw").get<double>();
        EXPECT_GE(b.at("w").get<double>(), a.at("w").get<double>() - 0.5 * dw);
        EXPECT_LT(b.at("w").get<double>(), a.at("w").get<double>() + 0.5 * dw);
        moved += b.at("w") != a.at("w") ? 1 : 0;
    }
    EXPECT_EQ(moved, static_cast<int>(r.at("components").size()));
}

TEST(FrequencyOption, UnknownSamplingIsBadInput) {
    const test::CliResult r =
        runCli(seastateExecutable(), {"summary", "--frequencies", "jittered"});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("--frequencies"), std::string::npos) << r.err;
}

TEST(DepthWarning, SummaryWarnsOnlyForADepthLimitedSea) {
    // 10 m/s: Hs = 2.12 m; over 4 m Hs / h = 0.53 > 0.42, over 40 m it is 0.05.
    const test::CliResult shallow = runCli(seastateExecutable(), {"summary", "--depth", "4"});
    ASSERT_EQ(shallow.status, 0) << shallow.err;
    EXPECT_NE(shallow.out.find("depth               4 m; WARNING depth-limited sea (Hs/h = "
                               "0.529153 > 0.42: the highest waves break)"),
              std::string::npos)
        << shallow.out;
    const test::CliResult deep = runCli(seastateExecutable(), {"summary", "--depth", "40"});
    ASSERT_EQ(deep.status, 0) << deep.err;
    EXPECT_EQ(deep.out.find("WARNING"), std::string::npos) << deep.out;
}

TEST(TmaOption, NeedsADepthAndHoldsLessThanJonswap) {
    const test::CliResult none = runCli(seastateExecutable(), {"summary", "--spectrum", "tma"});
    EXPECT_EQ(none.status, 2);
    EXPECT_EQ(none.err, "seastate: --spectrum tma needs --depth (m)\n");
    const test::CliResult tma = runCli(seastateExecutable(), {"components", "--spectrum", "tma",
                                                              "--depth", "10", "--format", "json"});
    const test::CliResult jonswap =
        runCli(seastateExecutable(),
               {"components", "--spectrum", "jonswap", "--depth", "10", "--format", "json"});
    ASSERT_EQ(tma.status, 0) << tma.err;
    ASSERT_EQ(jonswap.status, 0) << jonswap.err;
    const auto a = nlohmann::json::parse(tma.out);
    const auto b = nlohmann::json::parse(jonswap.out);
    EXPECT_EQ(a.at("spectrum"), "tma");
    EXPECT_LT(a.at("hs_full").get<double>(), b.at("hs_full").get<double>());
}
