// The OpenFOAM v1912 waveProperties writer: the file read back by a small reader of its own,
// summed with irregularMultiDirectional's formula (its wavelength iteration included) and compared
// with SeaState's linear elevation and velocity (core Kinematics), the conversions on one
// component, and bad options.
#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/interop/OpenFoamWaves.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Dispersion.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <gmock/gmock.h>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace seastate::core;

namespace {

constexpr double kOpenFoamGravity = 9.8;

/// The four nested lists of one patch dictionary, as OpenFOAM would read them.
struct FoamWaves {
    std::vector<std::vector<double>> periods, heights, phases, dirs;
    std::string model;
    double depth = 0.0;
    double ramp = 0.0;
};

/// Splits OpenFOAM dictionary text into tokens: words, numbers, ( ) { } ;, no // comments.
std::vector<std::string> tokens(const std::string& text) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
            i = text.find('\n', i);
            if (i == std::string::npos) {
                break;
            }
        } else if (std::isspace(static_cast<unsigned char>(c)) != 0) {
            ++i;
        } else if (c == '(' || c == ')' || c == '{' || c == '}' || c == ';') {
            out.emplace_back(1, c);
            ++i;
        } else {
            const std::size_t end = text.find_first_of(" \t\n(){};", i);
            out.push_back(text.substr(i, end - i));
            i = end;
        }
    }
    return out;
}

std::vector<std::vector<double>> nestedList(const std::vector<std::string>& t, std::size_t& i) {
    const auto n = std::stoul(t.at(i++));
    EXPECT_EQ(t.at(i++), "(");
    std::vector<std::vector<double>> rows(n);
    for (auto& row : rows) {
        EXPECT_EQ(t.at(i++), "(");
        while (t.at(i) != ")") {
            row.push_back(std::stod(t.at(i++)));
        }
        ++i;
    }
    EXPECT_EQ(t.at(i++), ")");
    EXPECT_EQ(t.at(i++), ";");
    return rows;
}

FoamWaves readWaves(const std::string& text, const std::string& patch) {
    const auto t = tokens(text);
    FoamWaves w;
    std::size_t i = 0;
    while (i < t.size() && !(t[i] == patch && i + 1 < t.size() && t[i + 1] == "{")) {
        ++i;
    }
    EXPECT_LT(i, t.size()) << "no dictionary for patch " << patch;
    for (i += 2; i < t.size() && t[i] != "}";) {
        const std::string& key = t[i++];
        if (key == "wavePeriods") {
            w.periods = nestedList(t, i);
        } else if (key == "waveHeights") {
            w.heights = nestedList(t, i);
        } else if (key == "wavePhases") {
            w.phases = nestedList(t, i);
        } else if (key == "waveDirs") {
            w.dirs = nestedList(t, i);
        } else {
            const std::string& value = t.at(i++);
            EXPECT_EQ(t.at(i++), ";");
            if (key == "waveModel") {
                w.model = value;
            } else if (key == "waterDepthRef") {
                w.depth = std::stod(value);
            } else if (key == "rampTime") {
                w.ramp = std::stod(value);
            }
        }
    }
    return w;
}

/// irregularMultiDirectional::waveLength of v1912: 100 fixed-point steps L = L0 tanh(2 pi h / L).
double foamWaveLength(double h, double period) {
    const double l0 = kOpenFoamGravity * period * period / kTwoPi;
    double l = l0;
    for (int i = 1; i <= 100; ++i) {
        l = l0 * std::tanh(kTwoPi * h / l);
    }
    return l;
}

/// v1912's level (eta) and velocity at (X, Y) and height Z above the bed (m) at time t (s):
/// eta = sum H/2 cos(ph), u = sum H/2 w cos(ph) cosh(K Z)/sinh(K h) (cos b, sin b),
/// w = sum H/2 w sin(ph) sinh(K Z)/sinh(K h), ph = K (X cos b + Y sin b) - w t + psi.
std::array<double, 4> foamSum(const FoamWaves& f, double x, double y, double z, double t) {
    std::array<double, 4> out{};
    for (std::size_t i = 0; i < f.periods.size(); ++i) {
        for (std::size_t j = 0; j < f.periods[i].size(); ++j) {
            const double k = kTwoPi / foamWaveLength(f.depth, f.periods[i][j]);
            const double w = kTwoPi / f.periods[i][j];
            const double b = degToRad(f.dirs[i][j]);
            const double half = 0.5 * f.heights[i][j];
            const double ph = k * x * std::cos(b) + k * y * std::sin(b) - w * t + f.phases[i][j];
            out[0] += half * std::cos(ph);
            const double horizontal =
                half * w * std::cos(ph) * std::cosh(k * z) / std::sinh(k * f.depth);
            out[1] += horizontal * std::cos(b);
            out[2] += horizontal * std::sin(b);
            out[3] += half * w * std::sin(ph) * std::sinh(k * z) / std::sinh(k * f.depth);
        }
    }
    return out;
}

ComponentSet seaOnDepth(double depth, FrequencySampling sampling = FrequencySampling::Centre) {
    SeaParams p;
    p.windSpeed = 6.0;
    p.direction = degToRad(35.0);
    p.directions = 8;
    p.depth = depth;
    p.frequencies = sampling;
    return buildComponents(p);
}

/// Largest differences (eta in m, velocity in m/s) between the file summed by v1912's formula and
/// SeaState's linear sea, over points and times of OpenFOAM's frame mapped to SeaState's:
/// x = X - X0, z = Y0 - Y, y = Z - h, t = t_of + t0.
std::array<double, 2> largestDifference(const std::vector<WaveComponent>& components,
                                        const OpenFoamWaveOptions& options,
                                        const std::string& text) {
    const FoamWaves f = readWaves(text, options.patch);
    KinematicsParams kp;
    kp.gravity = options.gravity;
    kp.depth = options.waterDepth;
    const Kinematics sea(components, kp);
    std::array<double, 2> worst{};
    for (const double xo : {0.0, 3.5, -40.0}) {
        for (const double yo : {0.0, -7.25, 22.0}) {
            for (const double zo : {0.0, 0.3 * options.waterDepth, 0.7 * options.waterDepth}) {
                for (const double to : {0.0, 1.3, 47.9}) {
                    const auto foam = foamSum(f, xo, yo, zo, to);
                    const KinematicsSample s =
                        sea.atPoint(xo - options.originX, zo - options.waterDepth,
                                    options.originY - yo, to + options.startTime);
                    worst[0] = std::max(worst[0], std::abs(foam[0] - s.elevation));
                    EXPECT_TRUE(s.wet) << "points below the troughs only";
                    const std::array<double, 3> u{s.velocity[0], -s.velocity[2], s.velocity[1]};
                    for (int c = 0; c < 3; ++c) {
                        worst[1] = std::max(worst[1], std::abs(foam[c + 1] - u[c]));
                    }
                }
            }
        }
    }
    return worst;
}

} // namespace

// The file, read back and summed with v1912's formula, is SeaState's sea to 1e-6 m and 1e-6 m/s
// (printed with 17 digits; the wavelength iteration converges to rounding at these k h).
TEST(OpenFoamWaves, FileSummedAsOpenFoamIsSeaStatesSea) {
    const ComponentSet set = seaOnDepth(12.0);
    OpenFoamWaveOptions o;
    o.waterDepth = 12.0;
    o.originX = 4.0;
    o.originY = -2.5;
    o.startTime = 30.0;
    o.rampTime = 1e-6;
    const std::string text = openFoamWaveProperties(set.components, o);
    const FoamWaves f = readWaves(text, "inlet");
    EXPECT_EQ(f.model, "irregularMultiDirectional");
    EXPECT_DOUBLE_EQ(f.depth, 12.0);
    EXPECT_DOUBLE_EQ(f.ramp, 1e-6);
    // Bin-centre frequencies: one row per frequency, one column per direction.
    ASSERT_EQ(f.periods.size(), set.components.size() / 8);
    for (const auto* list : {&f.periods, &f.heights, &f.phases, &f.dirs}) {
        ASSERT_EQ(list->size(), f.periods.size());
        for (const auto& row : *list) {
            EXPECT_EQ(row.size(), 8U);
        }
    }
    const auto worst = largestDifference(set.components, o, text);
    EXPECT_LT(worst[0], 1e-6);
    EXPECT_LT(worst[1], 1e-6);
}

// Random in-bin frequencies: every component its own row; still the same sea.
TEST(OpenFoamWaves, RandomFrequenciesGiveOneRowPerComponent) {
    const ComponentSet set = seaOnDepth(30.0, FrequencySampling::Random);
    OpenFoamWaveOptions o;
    o.waterDepth = 30.0;
    const std::string text = openFoamWaveProperties(set.components, o);
    EXPECT_EQ(readWaves(text, "inlet").periods.size(), set.components.size());
    const auto worst = largestDifference(set.components, o, text);
    EXPECT_LT(worst[0], 1e-6);
    EXPECT_LT(worst[1], 1e-6);
}

// The conversions on one component: beta = -theta in (-180, 180], psi = phi - w t0 - k X0 ...,
// H = 2 a, T = 2 pi / w.
TEST(OpenFoamWaves, ConvertsOneComponent) {
    WaveComponent c;
    c.w = 1.2;
    c.k = waveNumber(c.w, kOpenFoamGravity, 10.0);
    c.theta = degToRad(60.0);
    c.phase = 1.0;
    c.amplitude = 0.4;
    OpenFoamWaveOptions o;
    o.waterDepth = 10.0;
    auto rows = openFoamWaves({c}, o);
    ASSERT_EQ(rows.size(), 1U);
    EXPECT_NEAR(rows[0][0].directionDeg, -60.0, 1e-12);
    EXPECT_NEAR(rows[0][0].phase, 1.0, 1e-15);
    EXPECT_NEAR(rows[0][0].height, 0.8, 1e-15);
    EXPECT_NEAR(rows[0][0].period, kTwoPi / 1.2, 1e-14);
    c.theta = degToRad(180.0);
    EXPECT_NEAR(openFoamWaves({c}, o)[0][0].directionDeg, 180.0, 1e-12);
    c.theta = degToRad(270.0);
    EXPECT_NEAR(openFoamWaves({c}, o)[0][0].directionDeg, 90.0, 1e-12);
    o.startTime = 2.0;
    o.originX = 3.0;
    c.theta = 0.0;
    const double expected = std::fmod(1.0 - 1.2 * 2.0 - c.k * 3.0 + 4.0 * kTwoPi, kTwoPi);
    EXPECT_NEAR(openFoamWaves({c}, o)[0][0].phase, expected, 1e-12);
}

// A sea built for another depth, or options out of range, are refused with the name.
TEST(OpenFoamWaves, RefusesBadInput) {
    const ComponentSet deep = seaOnDepth(kDeepWater);
    OpenFoamWaveOptions o;
    o.waterDepth = 5.0;
    EXPECT_THAT([&] { (void)openFoamWaves(deep.components, o); },
                testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("waterDepth")));
    const ComponentSet set = seaOnDepth(5.0);
    const auto bad = [&](auto change, const char* name) {
        OpenFoamWaveOptions b = o;
        change(b);
        EXPECT_THAT([&] { (void)openFoamWaveProperties(set.components, b); },
                    testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr(name)));
    };
    bad([](OpenFoamWaveOptions& b) { b.rampTime = 0.0; }, "rampTime");
    bad([](OpenFoamWaveOptions& b) { b.waterDepth = kDeepWater; }, "waterDepth");
    bad([](OpenFoamWaveOptions& b) { b.paddles = 0; }, "paddles");
    bad([](OpenFoamWaveOptions& b) { b.patch = "in let"; }, "patch");
    bad([](OpenFoamWaveOptions& b) { b.alpha = "a;b"; }, "alpha");
    bad([](OpenFoamWaveOptions& b) { b.originY = std::nan(""); }, "origin");
    auto broken = set.components;
    broken[3].phase = std::nan("");
    EXPECT_THAT([&] { (void)openFoamWaves(broken, o); },
                testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("component 3")));
}
