// Bad command-line input: exit status 2, a one-line message naming the option, nothing on stdout.
#include "CliRunner.h"

#include <gtest/gtest.h>

#include <algorithm>

using seastate::test::runCli;
using seastate::test::seastateExecutable;

namespace {
struct BadCase {
    std::vector<std::string> args;
    std::string message; ///< a part the one-line message must contain
};

const BadCase kCases[] = {
    {{"components", "--wind", "-1"}, "--wind"},
    {{"components", "--wind", "nan"}, "--wind"},
    {{"components", "--wind", "inf"}, "--wind"},
    {{"spectrum", "--wind", "1e300"}, "--wind"},
    {{"components", "--directions", "0"}, "--directions"},
    {{"components", "--directions", "-3"}, "--directions"},
    {{"components", "--spectrum", "bretschneider"}, "--spectrum"},
    {{"components", "--spreading", "cos4"}, "--spreading"},
    {{"components", "--frobnicate"}, "--frobnicate"},
    {{"components", "--w-min", "2", "--w-max", "1", "--dw", "0.1"}, "--w-min"},
    {{"components", "--w-min", "0.5", "--w-max", "1", "--dw", "0"}, "--dw"},
    {{"components", "--w-min", "0.5", "--w-max", "1", "--dw", "-0.1"}, "--dw"},
    {{"components", "--w-min", "0.5", "--w-max", "1", "--dw", "0.3"}, "whole number"},
    {{"components", "--w-min", "0.5"}, "--w-max"},
    {{"components", "--depth", "0"}, "--depth"},
    {{"components", "--depth", "-10"}, "--depth"},
    {{"components", "--gravity", "0"}, "--gravity"},
    {{"components", "--s", "0", "--spreading", "cos2s"}, "--s"},
    {{"components", "--wind", "ten"}, "--wind"},
    {{"probe", "--dt", "0"}, "--dt"},
    {{"probe", "--dt", "-1"}, "--dt"},
    {{"probe", "--duration", "1e9", "--dt", "1e-3"}, "samples"},
    {{"probe", "--x0", "nan"}, "--x0"},
    {{"spectrum", "--samples", "100000000000"}, "--samples"},
    {{"spectrum", "--samples", "1"}, "--samples"},
    {{"spectrum", "--from", "2", "--to", "1"}, "--from"},
    {{"spectrum", "--fetch", "0", "--spectrum", "jonswap"}, "--fetch"},
    {{"spectrum", "--format", "xml"}, "--format"},
    {{"nonsense"}, "nonsense"},
    {{}, "subcommand"},
};
} // namespace

TEST(BadInput, EveryCaseExitsTwoWithAOneLineMessageAndNoOutput) {
    for (const BadCase& c : kCases) {
        std::string joined;
        for (const auto& a : c.args) {
            joined += a + " ";
        }
        const auto r = runCli(seastateExecutable(), c.args);
        EXPECT_EQ(r.status, 2) << joined << "\n" << r.err;
        EXPECT_TRUE(r.out.empty()) << joined << " printed: " << r.out.substr(0, 200);
        EXPECT_NE(r.err.find(c.message), std::string::npos) << joined << " said: " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << " said: " << r.err;
    }
}

TEST(BadInput, CalmWindIsNotAnError) {
    const auto r = runCli(seastateExecutable(), {"components", "--wind", "0", "--format", "csv"});
    EXPECT_EQ(r.status, 0) << r.err;
}
