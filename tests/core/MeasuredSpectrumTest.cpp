// Measured spectra: NDBC and CSV text into records, records into component sets (Hs from the
// file's own bins, directions from the Fourier coefficients), and errors that name the line.
#include <seastate/core/common/Angles.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/measured/SpectrumText.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace seastate::core;

namespace {

std::string readData(const std::string& name) {
    std::ifstream in(std::string(SEASTATE_DATA_DIR) + "/ndbc/" + name, std::ios::binary);
    EXPECT_TRUE(in) << name;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The real-time files of station 41010, parsed.
struct RealTime {
    NdbcTable density = parseNdbcTable(readData("41010.data_spec"), "41010.data_spec");
    NdbcTable alpha1 = parseNdbcTable(readData("41010.swdir"), "41010.swdir");
    NdbcTable alpha2 = parseNdbcTable(readData("41010.swdir2"), "41010.swdir2");
    NdbcTable r1 = parseNdbcTable(readData("41010.swr1"), "41010.swr1");
    NdbcTable r2 = parseNdbcTable(readData("41010.swr2"), "41010.swr2");
    NdbcFiles files() const { return {&density, &alpha1, &alpha2, &r1, &r2}; }
};

/// A measured sea; the tests of the clipped series ask for it by name (the default is MEM).
SeaParams measuredSea(const MeasuredSpectrum& record, int directions = 16,
                      DirectionEstimator estimator = DirectionEstimator::Fourier) {
    SeaParams p;
    p.spectrum = SpectrumModel::Measured;
    p.measured = std::make_shared<const MeasuredSpectrum>(record);
    p.directions = directions;
    p.directionEstimator = estimator;
    return p;
}

/// 4 sqrt(m0) straight from a real-time .data_spec line, independently of SeaState's parser:
/// m0 = sum S(f) df with df from the midpoints between neighbouring frequencies.
double hsOfRealTimeLine(const std::string& line) {
    std::istringstream in(line);
    std::string token;
    for (int i = 0; i < 6; ++i) {
        in >> token; // date and Sep_Freq
    }
    std::vector<double> s;
    std::vector<double> f;
    while (in >> token) {
        s.push_back(std::stod(token));
        in >> token;
        f.push_back(std::stod(token.substr(1)));
    }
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

} // namespace

TEST(MeasuredSpectrum, CompassMappingIsEastXSouthZ) {
    // From the north: toward the south = +z (90 deg); from the west: toward the east = +x.
    EXPECT_NEAR(thetaFromNautical(0.0), kPi / 2, 1e-15);
    EXPECT_NEAR(thetaFromNautical(270.0), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(thetaFromNautical(90.0)), kPi, 1e-15);
    EXPECT_NEAR(nauticalFromTheta(thetaFromNautical(123.0)), 123.0, 1e-12);
}

TEST(MeasuredSpectrum, RecordTimesAreNormalised) {
    EXPECT_EQ(normaliseRecordTime("2020-06-08 03:50"), "2020-06-08 03:50");
    EXPECT_EQ(normaliseRecordTime("2020 06 08 03 50"), "2020-06-08 03:50");
    EXPECT_EQ(normaliseRecordTime("2020-06-08T03:50Z"), "2020-06-08 03:50");
    EXPECT_EQ(normaliseRecordTime("2000-01-01 02"), "2000-01-01 02:00");
    EXPECT_THROW(normaliseRecordTime("yesterday"), std::invalid_argument);
    EXPECT_THROW(normaliseRecordTime("2020-13-01 00:00"), std::invalid_argument);
}

TEST(MeasuredSpectrum, HsOfEveryRealTimeRecordEqualsTheFilesOwnM0) {
    const RealTime rt;
    const std::string text = readData("41010.data_spec");
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line); // header
    std::size_t record = 0;
    while (std::getline(lines, line)) {
        ASSERT_LT(record, rt.density.times.size());
        const double hsFile = hsOfRealTimeLine(line);
        const MeasuredSpectrum m = ndbcRecord(rt.files(), rt.density.times[record]);
        const ComponentSet set = buildComponents(measuredSea(m));
        const SeaDiagnostics d = diagnose(set);
        // Same sums in another order: rounding only (1e-9 relative is far above it).
        EXPECT_NEAR(d.hsComponents, hsFile, 1e-9 * hsFile) << rt.density.times[record];
        EXPECT_NEAR(d.hsFull, hsFile, 1e-9 * hsFile) << rt.density.times[record];
        ++record;
    }
    EXPECT_EQ(record, rt.density.times.size());
    EXPECT_EQ(record, 149U);
}

TEST(MeasuredSpectrum, HistoricalRecordWithoutMinutes) {
    const NdbcTable t = parseNdbcTable(readData("44004w2000.txt"), "44004w2000.txt");
    ASSERT_EQ(t.times.size(), 3U);
    EXPECT_EQ(t.times[2], "2000-01-01 02:00");
    EXPECT_FALSE(t.realTime);
    const MeasuredSpectrum m = ndbcRecord({&t}, "2000-01-01 02:00");
    ASSERT_EQ(m.bins.size(), 38U);
    // Uniform 0.01 Hz steps: every bin is 0.01 Hz wide, the first from 0.025 Hz.
    EXPECT_NEAR(m.bins[0].wLow, kTwoPi * 0.025, 1e-12);
    for (const MeasuredBin& b : m.bins) {
        EXPECT_NEAR(b.dw(), kTwoPi * 0.01, 1e-12);
    }
    // Third record, 0.16 Hz: 1.47 m^2/Hz.
    EXPECT_NEAR(m.bins[13].density * kTwoPi, 1.47, 1e-12);
    EXPECT_FALSE(m.directional());
}

TEST(MeasuredSpectrum, UnevenBinsTakeTheirWidthsFromTheFile) {
    const RealTime rt;
    const MeasuredSpectrum m = ndbcRecord(rt.files(), "");
    EXPECT_EQ(m.time, "2020-06-08 03:50");
    // 0.093 -> 0.100 -> 0.110 Hz: the 0.100 Hz bin spans 0.0965 to 0.105 Hz.
    const MeasuredBin& b = m.bins[13];
    EXPECT_NEAR(b.w, kTwoPi * 0.100, 1e-12);
    EXPECT_NEAR(b.wLow, kTwoPi * 0.0965, 1e-12);
    EXPECT_NEAR(b.wHigh, kTwoPi * 0.105, 1e-12);
    EXPECT_NEAR(b.density * kTwoPi, 0.060, 1e-15); // S(f) = 0.060 m^2/Hz
    // Bins tile the band: each begins where the previous one ends.
    for (std::size_t i = 1; i < m.bins.size(); ++i) {
        EXPECT_DOUBLE_EQ(m.bins[i].wLow, m.bins[i - 1].wHigh);
    }
}

TEST(MeasuredSpectrum, FourierCoefficientsMapToSeaStateDirections) {
    const RealTime rt;
    const MeasuredSpectrum m = ndbcRecord(rt.files(), "2020-06-08 03:50");
    // 0.100 Hz: alpha1 140 deg, alpha2 104 deg (coming from), r1 0.35, r2 0.06.
    const MeasuredBin& b = m.bins[13];
    EXPECT_EQ(b.directional, BinDirectional::Fourier);
    EXPECT_NEAR(b.alpha1, thetaFromNautical(140.0), 1e-15);
    EXPECT_NEAR(b.alpha2, thetaFromNautical(104.0), 1e-15);
    EXPECT_DOUBLE_EQ(b.r1, 0.35);
    EXPECT_DOUBLE_EQ(b.r2, 0.06);
    // 0.033 Hz has 999 (missing) coefficients: isotropic.
    EXPECT_EQ(m.bins[0].r1, 0.0);
    EXPECT_EQ(m.bins[0].r2, 0.0);
}

TEST(MeasuredSpectrum, ComponentsReproduceEachUnclippedBinsFirstMomentExactly) {
    // Where D >= 0 everywhere no clipping happens, and the midpoint rule over 2m >= 6 equal
    // cells integrates cos and cos 2 harmonics exactly: the components' first moment of each bin
    // is r1 (cos, sin)(alpha1) to rounding.
    const RealTime rt;
    int checked = 0;
    for (const char* time : {"2020-06-08 03:50", "2020-06-01 00:50"}) {
        const MeasuredSpectrum m = ndbcRecord(rt.files(), time);
        const ComponentSet set = buildComponents(measuredSea(m));
        for (const MeasuredBin& b : m.bins) {
            if (b.density <= 0.0 || b.r1 + b.r2 > 0.5) {
                continue; // 1/2 - r1 - r2 < 0 may clip
            }
            double c = 0.0;
            double s = 0.0;
            double variance = 0.0;
            for (const WaveComponent& w : set.components) {
                if (w.w == b.w) {
                    c += 0.5 * w.amplitude * w.amplitude * std::cos(w.theta);
                    s += 0.5 * w.amplitude * w.amplitude * std::sin(w.theta);
                    variance += 0.5 * w.amplitude * w.amplitude;
                }
            }
            EXPECT_NEAR(variance, b.variance(), 1e-12 * b.variance());
            EXPECT_NEAR(c / variance, b.r1 * std::cos(b.alpha1), 1e-12);
            EXPECT_NEAR(s / variance, b.r1 * std::sin(b.alpha1), 1e-12);
            ++checked;
        }
    }
    EXPECT_GT(checked, 5);
}

TEST(MeasuredSpectrum, ComponentsReproduceTheRecordsMeanDirection) {
    // Clipping the negative lobes of the truncated series moves a bin's mean direction; the
    // components must match the clipped, renormalised distribution's mean direction (computed
    // here by a fine midpoint rule, 36000 steps) up to the cells' midpoint-rule error, and at
    // 256 directions the two agree to 0.01 deg. The unclipped mean (the file's) is reported.
    const RealTime rt;
    for (const char* time : {"2020-06-08 03:50", "2020-06-05 12:50", "2020-06-01 00:50"}) {
        const MeasuredSpectrum m = ndbcRecord(rt.files(), time);
        double c = 0.0;
        double s = 0.0;
        for (const MeasuredBin& b : m.bins) {
            const int steps = 36000;
            double sum = 0.0;
            double bc = 0.0;
            double bs = 0.0;
            for (int j = 0; j < steps; ++j) {
                const double theta = -kPi + kTwoPi * (j + 0.5) / steps;
                const double d = std::max(0.0, b.directionDensity(theta));
                sum += d;
                bc += d * std::cos(theta);
                bs += d * std::sin(theta);
            }
            c += b.variance() * bc / sum;
            s += b.variance() * bs / sum;
        }
        const double clippedMean = std::atan2(s, c);
        const double fine = meanDirection(buildComponents(measuredSea(m, 256)).components);
        EXPECT_NEAR(wrapAngle(fine - clippedMean), 0.0, degToRad(0.01)) << time;
        const double coarse = meanDirection(buildComponents(measuredSea(m, 16)).components);
        EXPECT_NEAR(wrapAngle(coarse - clippedMean), 0.0, degToRad(0.5)) << time;
        // And the file's own (unclipped) mean is within a few degrees of it.
        EXPECT_NEAR(wrapAngle(m.meanDirection() - clippedMean), 0.0, degToRad(5.0)) << time;
    }
}

TEST(MeasuredSpectrum, HistoricalCoefficientsAreStoredTimesHundred) {
    // The first 2019 record, 0.1000 Hz: d 22, i 10, j 73, k 48.
    const auto t = [](const char* text, const char* name) { return parseNdbcTable(text, name); };
    const std::string header = "#YY  MM DD hh mm  .0900  .1000\n";
    const NdbcTable w = t((header + "2019 02 06 00 40   1.21   1.78\n").c_str(), "w");
    const NdbcTable d = t((header + "2019 02 06 00 40     36     22\n").c_str(), "d");
    const NdbcTable i = t((header + "2019 02 06 00 40     25     10\n").c_str(), "i");
    const NdbcTable j = t((header + "2019 02 06 00 40     64     73\n").c_str(), "j");
    const NdbcTable k = t((header + "2019 02 06 00 40     57     48\n").c_str(), "k");
    const MeasuredSpectrum m = ndbcRecord({&w, &d, &i, &j, &k}, "2019-02-06 00:40");
    EXPECT_DOUBLE_EQ(m.bins[1].r1, 0.73);
    EXPECT_DOUBLE_EQ(m.bins[1].r2, 0.48);
    EXPECT_NEAR(m.bins[1].alpha1, thetaFromNautical(22.0), 1e-15);
}

TEST(MeasuredSpectrum, BadOrTruncatedFilesNameTheLine) {
    const auto message = [](const std::string& text) {
        try {
            parseNdbcTable(text, "f.txt");
        } catch (const SpectrumFileError& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    const std::string rtHeader = "#YY  MM DD hh mm Sep_Freq  < spec_1 (freq_1) ... >\n";
    EXPECT_EQ(message(rtHeader + "2020 06 08 03 50 0.225 0.1 (0.033) 0.2 (0.0"),
              "f.txt line 2: expected a frequency in brackets, found \"(0.0\" (a truncated "
              "line?)");
    EXPECT_EQ(message(rtHeader + "2020 06 08 03 50 0.225 0.1 (0.033) 0.2"),
              "f.txt line 2: expected `value (frequency)` pairs, found an odd number of fields (a "
              "truncated line?)");
    EXPECT_EQ(message(rtHeader + "2020 06 08 03 50 0.225 0.1 (0.040) 0.2 (0.033)"),
              "f.txt line 2: expected frequencies > 0 Hz in increasing order, found 0.033000 Hz "
              "at position 2");
    EXPECT_EQ(message(rtHeader + "2020 06 08 03 50 0.225 0.1 (0.033) 0.2 (0.038) 0.3 (0.043)\n" +
                      "2020 06 08 02 50 0.225 0.1 (0.033) 0.2 (0.038)"),
              "f.txt line 3: expected 3 `value (frequency)` pairs as on the line before, found 2 "
              "on an unterminated last line (truncated)");
    const std::string hHeader = "YYYY MM DD hh .030 .040 .050\n";
    EXPECT_EQ(message(hHeader + "2000 01 01 00 .1 .2 .3\n2000 01 01 01 .1 .2\n"),
              "f.txt line 3: expected 3 values (one per frequency of the header), found 2 "
              "(truncated)");
    EXPECT_EQ(message(hHeader + "2000 01 01 00 .1 x .3\n"),
              "f.txt line 2: expected a number for a value, found \"x\"");
    EXPECT_EQ(message(hHeader + "2000 13 01 00 .1 .2 .3\n"),
              "f.txt line 2: expected a valid date and time, found \"2000 13 01 00 .1\"");
    EXPECT_EQ(message("hello world\n"),
              "f.txt line 1: expected an NDBC header starting with the date columns (#YY MM DD "
              "hh mm or YYYY MM DD hh), found \"hello world\"");
    EXPECT_EQ(message(""), "f.txt: expected an NDBC spectral file, found an empty file");
    EXPECT_EQ(message(hHeader), "f.txt: expected at least one record after the header");
}

TEST(MeasuredSpectrum, RecordErrorsNameTheFileAndLine) {
    const RealTime rt;
    try {
        ndbcRecord(rt.files(), "2020-07-01 00:00");
        FAIL();
    } catch (const SpectrumFileError& error) {
        EXPECT_STREQ(error.what(), "41010.data_spec: no record at 2020-07-01 00:00 (the file has "
                                   "149 records, from 2020-06-08 03:50 to 2020-06-01 00:50)");
    }
    const NdbcTable w = parseNdbcTable("YYYY MM DD hh .030 .040\n2000 01 01 00 .1 999.00\n", "w");
    try {
        ndbcRecord({&w}, "");
        FAIL();
    } catch (const SpectrumFileError& error) {
        EXPECT_STREQ(error.what(), "w line 2: expected a spectral density >= 0 m^2/Hz at "
                                   "0.040000 Hz, found the missing-value mark");
    }
    // A companion whose record has other frequencies than the density's.
    const NdbcTable w2 = parseNdbcTable("YYYY MM DD hh .030 .040\n2000 01 01 00 .1 .2\n", "w");
    const NdbcTable d = parseNdbcTable("YYYY MM DD hh .030 .050\n2000 01 01 00 10 20\n", "d");
    try {
        ndbcRecord({&w2, &d, &d, &d, &d}, "");
        FAIL();
    } catch (const SpectrumFileError& error) {
        EXPECT_STREQ(error.what(), "d line 2: expected the frequencies of w line 2 (2 from "
                                   "0.030000 Hz), found 2 others");
    }
}

TEST(MeasuredSpectrum, CsvInHzAndInRadPerSecondGiveTheSameSea) {
    const MeasuredSpectrum hz =
        parseSpectrumCsv("# a comment\nf,S\n0.1,2.0\n0.12,4.0\n0.15,1.0\n", "hz.csv");
    std::ostringstream rad;
    rad.precision(17);
    rad << "w,S\n";
    for (const auto& [f, s] : {std::pair{0.1, 2.0}, {0.12, 4.0}, {0.15, 1.0}}) {
        rad << kTwoPi * f << ',' << s / kTwoPi << '\n';
    }
    const MeasuredSpectrum w = parseSpectrumCsv(rad.str(), "rad.csv");
    ASSERT_EQ(hz.bins.size(), 3U);
    // m0 = 2 * 0.02 + 4 * 0.025 + 1 * 0.03 = 0.17 m^2.
    EXPECT_NEAR(hz.variance(), 0.17, 1e-15);
    EXPECT_NEAR(w.variance(), 0.17, 1e-14);
    const SeaDiagnostics d = diagnose(buildComponents(measuredSea(hz)));
    EXPECT_NEAR(d.hsComponents, 4.0 * std::sqrt(0.17), 1e-12);
    EXPECT_NEAR(d.tp, 1.0 / 0.12, 1e-12);
}

TEST(MeasuredSpectrum, CsvMeanDirectionAndSpreadAreReproduced) {
    // Waves from 225 deg true (south-west), spread 30 deg: toward the north-east, theta = -45 deg.
    const MeasuredSpectrum m = parseSpectrumCsv(
        "f,S,dir_from_deg,spread_deg\n0.1,1,225,30\n0.11,2,225,30\n0.12,1,225,30\n", "dir.csv");
    EXPECT_NEAR(m.meanDirection(), degToRad(-45.0), 1e-12);
    const ComponentSet set = buildComponents(measuredSea(m, 64));
    EXPECT_NEAR(meanDirection(set.components), degToRad(-45.0), 1e-9);
    // Circular spread sqrt(2 (1 - r1)) of the components: r1 = |first moment| / variance.
    double c = 0.0;
    double s = 0.0;
    for (const WaveComponent& w : set.components) {
        c += w.amplitude * w.amplitude * std::cos(w.theta);
        s += w.amplitude * w.amplitude * std::sin(w.theta);
    }
    const double r1 = std::hypot(c, s) / (2.0 * componentVariance(set.components));
    EXPECT_NEAR(radToDeg(std::sqrt(2.0 * (1.0 - r1))), 30.0, 0.01);
}

TEST(MeasuredSpectrum, CsvErrorsNameTheLine) {
    const auto message = [](const std::string& text) {
        try {
            parseSpectrumCsv(text, "t.csv");
        } catch (const SpectrumFileError& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("f,S\n0.1,1\n0.2\n"),
              "t.csv line 3: expected 2 columns, found 1 (truncated?)");
    EXPECT_EQ(message("f,S\n0.1,1\n0.2,-1\n"),
              "t.csv line 3: expected a spectral density >= 0, found -1");
    EXPECT_EQ(message("f,S\n0.2,1\n0.1,1\n"),
              "t.csv line 3: expected a frequency > 0 above the previous row's, found 0.1");
    EXPECT_EQ(message("f,S\n0.1,nan\n"), "t.csv line 2: expected a number for S (m^2/Hz), found "
                                         "\"nan\"");
    EXPECT_EQ(message("freq,S\n"), "t.csv line 1: expected the header f,S or w,S, optionally "
                                   "followed by direction_deg,spread_deg or "
                                   "dir_from_deg,spread_deg");
    EXPECT_EQ(message("f,S\n0.1,1\n"), "t.csv: expected at least two frequency rows");
    EXPECT_EQ(message("f,S,direction_deg,spread_deg\n0.1,1,0,90\n0.2,1,0,10\n"),
              "t.csv line 2: expected a spread in [2.6, 81) deg, found 90");
}

namespace {

/// Lygre and Krogstad (1986) in real arithmetic, by Cramer's rule on the Yule-Walker equations
/// [[1, c1*], [c1, 1]] (phi1, phi2) = (c1, c2) (independent of core's complex form):
/// D = (1 - Re(phi1 c1* + phi2 c2*)) / (2 pi |1 - phi1 e^-i theta - phi2 e^-2i theta|^2).
double memByHand(double a1, double b1, double a2, double b2, double theta) {
    const double det = 1.0 - a1 * a1 - b1 * b1;
    // c1 - c1* c2 = (a1 + i b1) - (a1 - i b1)(a2 + i b2)
    const double p1 = (a1 - (a1 * a2 + b1 * b2)) / det;
    const double q1 = (b1 - (a1 * b2 - b1 * a2)) / det;
    // c2 - c1^2
    const double p2 = (a2 - (a1 * a1 - b1 * b1)) / det;
    const double q2 = (b2 - 2.0 * a1 * b1) / det;
    const double numerator = 1.0 - (p1 * a1 + q1 * b1) - (p2 * a2 + q2 * b2);
    const double c = std::cos(theta), s = std::sin(theta);
    const double c2 = std::cos(2.0 * theta), s2 = std::sin(2.0 * theta);
    const double re = 1.0 - (p1 * c + q1 * s) - (p2 * c2 + q2 * s2);
    const double im = -(q1 * c - p1 * s) - (q2 * c2 - p2 * s2);
    return numerator / (2.0 * kPi * (re * re + im * im));
}

/// Every record of the real-time 41010 files.
std::vector<MeasuredSpectrum> allRecords(const RealTime& rt) {
    std::vector<MeasuredSpectrum> out;
    for (const std::string& time : rt.density.times) {
        out.push_back(ndbcRecord(rt.files(), time));
    }
    return out;
}

/// The components' resultant length |sum a^2 e^(i n theta)| / sum a^2 for the bin at w:
/// r1 (n = 1) or r2 (n = 2) of the distribution the sea carries.
double componentResultant(const ComponentSet& set, double w, int n) {
    std::complex<double> sum = 0.0;
    double variance = 0.0;
    for (const WaveComponent& c : set.components) {
        if (c.w == w) {
            sum += c.amplitude * c.amplitude * std::polar(1.0, n * c.theta);
            variance += c.amplitude * c.amplitude;
        }
    }
    return variance > 0.0 ? std::abs(sum) / variance : 0.0;
}

} // namespace

TEST(MeasuredSpectrum, MaximumEntropyIsThePublishedFormulaAndReproducesEachBinsCoefficients) {
    const RealTime rt;
    int bins = 0, negative = 0, notRealisable = 0;
    double energy = 0.0, negativeEnergy = 0.0, worstMoment = 0.0, worstFormula = 0.0;
    constexpr int kPoints = 4096; // the trapezoid rule on a periodic function: spectral accuracy
    for (const MeasuredSpectrum& m : allRecords(rt)) {
        for (const MeasuredBin& b : m.bins) {
            if (b.density <= 0.0 || b.directional != BinDirectional::Fourier) {
                continue;
            }
            ++bins;
            energy += b.variance();
            double lowest = 1.0;
            for (int i = 0; i < 360; ++i) {
                lowest = std::min(lowest, b.directionDensity(kTwoPi * i / 360.0));
            }
            negative += lowest < 0.0 ? 1 : 0;
            negativeEnergy += lowest < 0.0 ? b.variance() : 0.0;
            const MaximumEntropyDistribution mem = b.mem();
            if (!mem.realisable()) {
                ++notRealisable;
                continue;
            }
            double moments[5] = {0, 0, 0, 0, 0};
            for (int i = 0; i < kPoints; ++i) {
                const double theta = kTwoPi * i / kPoints;
                const double d = mem.density(theta);
                ASSERT_GE(d, 0.0);
                worstFormula = std::max(
                    worstFormula,
                    std::abs(d - memByHand(mem.a1, mem.b1, mem.a2, mem.b2, theta)) / (1.0 + d));
                const double w = d * kTwoPi / kPoints;
                moments[0] += w;
                moments[1] += w * std::cos(theta);
                moments[2] += w * std::sin(theta);
                moments[3] += w * std::cos(2.0 * theta);
                moments[4] += w * std::sin(2.0 * theta);
            }
            const double expected[5] = {1.0, b.r1 * std::cos(b.alpha1), b.r1 * std::sin(b.alpha1),
                                        b.r2 * std::cos(2.0 * b.alpha2),
                                        b.r2 * std::sin(2.0 * b.alpha2)};
            for (int k = 0; k < 5; ++k) {
                worstMoment = std::max(worstMoment, std::abs(moments[k] - expected[k]));
            }
        }
    }
    std::printf("41010: %d bins with energy, %.1f %% with negative Fourier lobes (%.1f %% of the "
                "energy), %d not realisable; MEM moments within %.2g, formula within %.2g\n",
                bins, 100.0 * negative / bins, 100.0 * negativeEnergy / energy, notRealisable,
                worstMoment, worstFormula);
    EXPECT_LT(worstFormula, 1e-12);
    EXPECT_LT(worstMoment, 1e-9);
    EXPECT_GT(static_cast<double>(negative) / bins, 0.8); // negative lobes are the rule
    EXPECT_EQ(parseName<DirectionEstimator>("mem"), DirectionEstimator::MaximumEntropy);
    EXPECT_EQ(parseName<DirectionEstimator>("fourier"), DirectionEstimator::Fourier);
}

TEST(MeasuredSpectrum, TheDefaultSeaKeepsTheFilesSpreadWhereClippingBroadensIt) {
    // Per bin with energy, the components' r1 against the file's: maximum entropy (the default)
    // keeps it to the discretisation of 2 m = 72 cells, clipping lowers it.
    const RealTime rt;
    std::vector<double> memError, clipDrop;
    for (const char* time : {"2020-06-08 03:50", "2020-06-04 12:50", "2020-06-01 00:50"}) {
        const MeasuredSpectrum m = ndbcRecord(rt.files(), time);
        SeaParams p = measuredSea(m, 36, DirectionEstimator::Fourier);
        p.directionEstimator = SeaParams{}.directionEstimator; // the default
        const ComponentSet mem = buildComponents(p);
        const ComponentSet clipped = buildComponents(measuredSea(m, 36));
        double e = 0.0, r1File = 0.0, r1Mem = 0.0, r1Clip = 0.0, r2File = 0.0;
        for (const MeasuredBin& b : m.bins) {
            if (b.density <= 0.0 || !b.mem().realisable()) {
                continue;
            }
            const double memR1 = componentResultant(mem, b.w, 1);
            const double clipR1 = componentResultant(clipped, b.w, 1);
            memError.push_back(std::abs(memR1 - b.r1));
            clipDrop.push_back(b.r1 - clipR1);
            e += b.variance();
            r1File += b.variance() * b.r1;
            r2File += b.variance() * b.r2;
            r1Mem += b.variance() * memR1;
            r1Clip += b.variance() * clipR1;
        }
        // Kuik et al. (1988)'s spread sqrt(2 (1 - r1)) of the energy-weighted r1, in degrees.
        const auto spread = [](double r1) { return radToDeg(std::sqrt(2.0 * (1.0 - r1))); };
        std::printf("%s: file r1 %.3f r2 %.3f; spread file %.1f, MEM %.1f, clipped %.1f deg\n",
                    time, r1File / e, r2File / e, spread(r1File / e), spread(r1Mem / e),
                    spread(r1Clip / e));
    }
    std::sort(memError.begin(), memError.end());
    std::sort(clipDrop.begin(), clipDrop.end());
    const double memMedian = memError[memError.size() / 2];
    const double clipMedian = clipDrop[clipDrop.size() / 2];
    std::printf("per bin: MEM |r1 error| median %.4f, largest %.4f; clipping lowers r1 by a "
                "median %.4f\n",
                memMedian, memError.back(), clipMedian);
    EXPECT_LT(memError.back(), 0.01);
    EXPECT_GT(clipMedian, 0.02);
}

TEST(MeasuredSpectrum, NdbcBandwidthsRaiseHsByAFifthOfAPercent) {
    // Published bandwidths against midpoints: they differ at 0.1 Hz (0.01 against 0.00875 Hz)
    // and at 0.35 / 0.365 Hz (0.01 / 0.02 against 0.0125 / 0.0175 Hz); the bins meet.
    EXPECT_DOUBLE_EQ(ndbcBandwidth(0.0201), 0.010);
    EXPECT_DOUBLE_EQ(ndbcBandwidth(0.0925), 0.005);
    EXPECT_DOUBLE_EQ(ndbcBandwidth(0.1), 0.010);
    EXPECT_DOUBLE_EQ(ndbcBandwidth(0.35), 0.010);
    EXPECT_DOUBLE_EQ(ndbcBandwidth(0.365), 0.020);
    const RealTime rt;
    double smallest = 1.0, largest = 0.0, sum = 0.0;
    int n = 0;
    for (const std::string& time : rt.density.times) {
        const MeasuredSpectrum mid = ndbcRecord(rt.files(), time);
        const MeasuredSpectrum ndbc = ndbcRecord(rt.files(), time, BinEdges::Ndbc);
        ndbc.validate();
        const double ratio = std::sqrt(ndbc.variance() / mid.variance());
        smallest = std::min(smallest, ratio - 1.0);
        largest = std::max(largest, ratio - 1.0);
        sum += ratio - 1.0;
        ++n;
    }
    std::printf("NDBC bandwidths: Hs %+.3f %% on average (%+.3f to %+.3f %%) over %d records\n",
                100.0 * sum / n, 100.0 * smallest, 100.0 * largest, n);
    EXPECT_GT(sum / n, 0.0);
    EXPECT_LT(sum / n, 0.01);
}
