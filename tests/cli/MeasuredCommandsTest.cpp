// Measured spectra on the command line: NDBC files (plain and gzip) and CSV tables through
// --spectrum-file and --record, against sums computed here from the files themselves, and the
// errors for missing, truncated and malformed files (exit 2, nothing on stdout).
#include "CliRunner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <zlib.h>

using namespace seastate;
using test::runCli;
using test::seastateExecutable;

namespace {

const std::string kData = std::string(SEASTATE_DATA_DIR) + "/ndbc/";

std::string gunzipFile(const std::string& path) {
    gzFile file = gzopen(path.c_str(), "rb");
    EXPECT_NE(file, nullptr) << path;
    std::string text;
    char buffer[4096];
    int n = 0;
    while ((n = gzread(file, buffer, sizeof buffer)) > 0) {
        text.append(buffer, static_cast<std::size_t>(n));
    }
    gzclose(file);
    return text;
}

/// 4 sqrt(sum S df) of the historical record on `line` (date: 5 columns), df from midpoints.
double hsOfHistoricalRecord(const std::string& text, const std::string& date) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    std::istringstream header(line);
    std::string token;
    std::vector<double> f;
    for (int i = 0; header >> token; ++i) {
        if (i >= 5) {
            f.push_back(std::stod(token));
        }
    }
    while (std::getline(in, line)) {
        if (line.compare(0, date.size(), date) != 0) {
            continue;
        }
        std::istringstream row(line.substr(date.size()));
        std::vector<double> s;
        double v = 0.0;
        while (row >> v) {
            s.push_back(v);
        }
        EXPECT_EQ(s.size(), f.size());
        double m0 = 0.0;
        const std::size_t n = f.size();
        for (std::size_t i = 0; i < n; ++i) {
            const double lo = i == 0 ? f[0] - 0.5 * (f[1] - f[0]) : 0.5 * (f[i - 1] + f[i]);
            const double hi =
                i + 1 == n ? f[n - 1] + 0.5 * (f[n - 1] - f[n - 2]) : 0.5 * (f[i] + f[i + 1]);
            m0 += s[i] * (hi - lo);
        }
        return 4.0 * std::sqrt(m0);
    }
    ADD_FAILURE() << "no record " << date;
    return 0.0;
}

nlohmann::json runJson(const std::vector<std::string>& args) {
    const test::CliResult r = runCli(seastateExecutable(), args);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    return nlohmann::json::parse(r.out);
}

class MeasuredFiles : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "seastate-measured-XXXXXX").string();
        ASSERT_NE(mkdtemp(pattern.data()), nullptr);
        m_dir = pattern;
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }
    std::string write(const std::string& name, const std::string& content) const {
        const std::string path = (m_dir / name).string();
        std::ofstream(path, std::ios::binary) << content;
        return path;
    }
    std::filesystem::path m_dir;
};

void expectUsageError(const std::vector<std::string>& args, const std::string& message) {
    const test::CliResult r = runCli(seastateExecutable(), args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err, "seastate: " + message + "\n");
}

} // namespace

TEST(MeasuredCommands, GzipHistoricalRecordHsEqualsTheFilesOwnM0) {
    const std::string path = kData + "41010w2019part.txt.gz";
    const double hsFile = hsOfHistoricalRecord(gunzipFile(path), "2019 02 06 01 40");
    const nlohmann::json j = runJson({"components", "--spectrum-file", path, "--record",
                                      "2019-02-06 01:40", "--format", "json"});
    EXPECT_EQ(j.at("spectrum"), "measured");
    EXPECT_NEAR(j.at("hs_components").get<double>(), hsFile, 1e-9 * hsFile);
    EXPECT_NEAR(j.at("hs_full").get<double>(), hsFile, 1e-9 * hsFile);
    EXPECT_EQ(j.at("band").at("count"), 47);
    // 47 bins x 32 directions, less the cells without energy.
    EXPECT_GT(j.at("components").size(), 500U);
    EXPECT_LE(j.at("components").size(), 47U * 32U);
}

TEST(MeasuredCommands, SummaryNamesTheRecordAndItsDirections) {
    const test::CliResult r =
        runCli(seastateExecutable(), {"summary", "--spectrum-file", kData + "41010.data_spec",
                                      "--record", "2020-06-08 03:50"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("record 2020-06-08 03:50"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Fourier coefficients"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Hs file (4 sqrt m0) 1.11885 m"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Hs components       1.11885 m"), std::string::npos) << r.out;
}

TEST(MeasuredCommands, AFileWithoutDirectionsSaysOnStderrWhatWasAssumed) {
    const test::CliResult r =
        runCli(seastateExecutable(), {"summary", "--spectrum-file", kData + "44004w2000.txt",
                                      "--direction", "90", "--spreading", "cos2s"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "seastate: note: 44004w2000.txt has no directional data: cos-2s spreading "
                     "assumed around toward 90 deg, from 0 deg true (N)\n");
    const test::CliResult directional =
        runCli(seastateExecutable(), {"summary", "--spectrum-file", kData + "41010.data_spec"});
    EXPECT_EQ(directional.err, "");
}

TEST_F(MeasuredFiles, CsvTableBuildsTheSea) {
    const std::string path = write("s.csv", "f,S,dir_from_deg,spread_deg\n0.08,1,270,25\n"
                                            "0.1,3,270,25\n0.12,1,270,25\n");
    const nlohmann::json j = runJson({"components", "--spectrum-file", path, "--format", "json"});
    // m0 = 1 * 0.02 + 3 * 0.02 + 1 * 0.02 = 0.1 m^2.
    EXPECT_NEAR(j.at("hs_components").get<double>(), 4.0 * std::sqrt(0.1), 1e-12);
}

TEST_F(MeasuredFiles, BadFilesAreUsageErrorsNamingFileAndLine) {
    expectUsageError({"summary", "--spectrum-file", (m_dir / "none.data_spec").string()},
                     (m_dir / "none.data_spec").string() +
                         ": expected a spectrum file, found no such file");
    expectUsageError({"summary", "--spectrum-file", m_dir.string()},
                     m_dir.string() + ": expected a spectrum file, found a directory");
    // A real-time file cut in the middle of its second record.
    std::ifstream in(kData + "41010.data_spec");
    std::string header;
    std::string first;
    std::string second;
    std::getline(in, header);
    std::getline(in, first);
    std::getline(in, second);
    const std::string cut =
        write("cut.data_spec",
              header + "\n" + first + "\n" + second.substr(0, second.find("(0.043)") + 4));
    expectUsageError({"summary", "--spectrum-file", cut, "--record", "2020-06-08 03:50"},
                     cut + " line 3: expected a frequency in brackets, found \"(0.0\" (a truncated "
                           "line?)");
    // A gzip file cut short.
    std::ifstream gz(kData + "41010w2019part.txt.gz", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(gz)), std::istreambuf_iterator<char>());
    const std::string truncated = write("41010w2019.txt.gz", bytes.substr(0, bytes.size() / 2));
    expectUsageError({"summary", "--spectrum-file", truncated},
                     truncated +
                         ": cannot gunzip: the compressed data end early (a truncated file)");
    expectUsageError({"summary", "--spectrum-file", kData + "41010.data_spec", "--record", "noon"},
                     "record time must look like \"YYYY-MM-DD hh:mm\" (got \"noon\")");
    const std::string csv = write("bad.csv", "f,S\n0.1,1\n0.2,x\n");
    expectUsageError({"summary", "--spectrum-file", csv},
                     csv + " line 3: expected a number for S (m^2/Hz), found \"x\"");
}

TEST(MeasuredCommands, RecordNeedsAFileAndTheFileExcludesAModel) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"summary", "--record", "2020-06-08 03:50"},
          std::vector<std::string>{"summary", "--spectrum-file", kData + "41010.data_spec",
                                   "--spectrum", "jonswap"}}) {
        const test::CliResult r = runCli(seastateExecutable(), args);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_TRUE(r.out.empty());
        EXPECT_FALSE(r.err.empty());
    }
}

TEST(MeasuredCommands, DirectionEstimatorAndBinEdgesAreOptions) {
    const std::vector<std::string> record = {"--spectrum-file", kData + "41010.data_spec",
                                             "--record", "2020-06-08 03:50"};
    const auto run = [&](std::vector<std::string> args) {
        args.insert(args.end(), record.begin(), record.end());
        return runCli(seastateExecutable(), args);
    };
    const test::CliResult mem = run({"components", "--format", "csv"});
    const test::CliResult named =
        run({"components", "--format", "csv", "--direction-estimator", "mem"});
    const test::CliResult fourier =
        run({"components", "--format", "csv", "--direction-estimator", "fourier"});
    ASSERT_EQ(mem.status, 0) << mem.err;
    ASSERT_EQ(fourier.status, 0) << fourier.err;
    EXPECT_EQ(mem.out, named.out); // maximum entropy is the default
    EXPECT_NE(mem.out, fourier.out);
    // NDBC's bandwidths hold a little more energy than the midpoints on this record.
    const test::CliResult ndbc = run({"summary", "--bin-edges", "ndbc"});
    ASSERT_EQ(ndbc.status, 0) << ndbc.err;
    EXPECT_EQ(ndbc.out.find("Hs file (4 sqrt m0) 1.11884940899 m"), std::string::npos) << ndbc.out;
    const test::CliResult bad = run({"summary", "--direction-estimator", "clipped"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_TRUE(bad.out.empty());
}
