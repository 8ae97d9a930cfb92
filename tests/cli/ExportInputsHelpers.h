// Shared helpers of the export-inputs tests: a scratch folder, small readers of the written files
// (independent of the writers), the test sea as CLI arguments and as core builds it, and
// SeaState's linear elevation at the tools' (X, Y).
#pragma once

#include "CliRunner.h"
#include "TempDir.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace seastate::test::inputs {

namespace fs = std::filesystem;
using core::kPi;
inline constexpr double kTolerance = 1e-6; // m (and m/s)

using test::TempDir;

inline std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The whitespace-separated words of each line.
inline std::vector<std::vector<std::string>> lines(const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::vector<std::string> row;
        std::string word;
        while (words >> word) {
            row.push_back(word);
        }
        out.push_back(row);
    }
    return out;
}

/// Rows of numbers, skipping lines that start with '!' and the first `header` lines.
inline std::vector<std::vector<double>> numberRows(const std::string& text,
                                                   std::size_t header = 0) {
    std::vector<std::vector<double>> rows;
    const auto all = lines(text);
    for (std::size_t i = header; i < all.size(); ++i) {
        if (all[i].empty() || all[i][0][0] == '!' || std::isalpha(all[i][0][0]) != 0) {
            continue;
        }
        std::vector<double> row;
        for (const std::string& w : all[i]) {
            row.push_back(std::stod(w));
        }
        rows.push_back(row);
    }
    return rows;
}

/// Deep or finite-depth wave number by Newton on w^2 = g k tanh(k h), the test's own.
inline double waveNumber(double w, double g, double depth) {
    double k = w * w / g;
    if (!std::isfinite(depth)) {
        return k;
    }
    for (int i = 0; i < 100; ++i) {
        const double f = g * k * std::tanh(k * depth) - w * w;
        const double df =
            g * std::tanh(k * depth) + g * k * depth / std::pow(std::cosh(k * depth), 2);
        k -= f / df;
    }
    return k;
}

/// The sea the CLI arguments below describe, as core builds it.
inline core::SeaParams seaParams(double depth = core::kDeepWater, double gravity = 9.8) {
    core::SeaParams p;
    p.windSpeed = 12.0;
    p.direction = core::degToRad(30.0);
    p.directions = 8;
    p.seed = 3;
    p.frequencies = core::FrequencySampling::Periodic;
    p.repeatPeriod = 3600.0;
    p.depth = depth;
    p.gravity = gravity;
    return p;
}

inline std::vector<std::string> seaArgs(double depth = core::kDeepWater, double gravity = 9.8) {
    std::vector<std::string> a{"--wind",
                               "12",
                               "--direction",
                               "30",
                               "--directions",
                               "8",
                               "--seed",
                               "3",
                               "--frequencies",
                               "periodic",
                               "--frequency-period",
                               "3600",
                               "--gravity",
                               std::to_string(gravity)};
    if (std::isfinite(depth)) {
        a.insert(a.end(), {"--depth", std::to_string(depth)});
    }
    return a;
}

inline core::Kinematics seaKinematics(const core::SeaParams& p) {
    core::KinematicsParams k;
    k.gravity = p.gravity;
    k.depth = p.depth;
    return {core::buildComponents(p).components, k};
}

/// SeaState's linear elevation at the tools' (X, Y): x = X, z = -Y.
inline double seaElevation(const core::Kinematics& sea, double x, double y, double t) {
    return sea.atPoint(x, 0.0, -y, t).elevation; // eta is given wet or dry
}

inline test::CliResult exportInputs(const std::string& tool, const std::string& out,
                                    std::vector<std::string> args) {
    std::vector<std::string> all{"export-inputs", "--tool", tool, "--out", out};
    all.insert(all.end(), args.begin(), args.end());
    return runCli(seastateExecutable(), all);
}

inline const std::vector<std::array<double, 2>> kPlaces{{0.0, 0.0}, {13.5, -7.25}, {-40.0, 25.0}};
inline const std::vector<double> kTimes{0.0, 7.3, 123.4, 1000.0};

} // namespace seastate::test::inputs
