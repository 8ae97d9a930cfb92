// The component states' look: every state has its own marker shape, and their colours stay apart
// for viewers with deuteranopia or protanopia (simulated with Machado, Oliveira and Fernandes 2009,
// severity 1, in linear RGB).
#include <seastate/vis/charts/ComponentStates.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

using namespace seastate::vis;

namespace {

using Matrix = std::array<std::array<double, 3>, 3>;

constexpr Matrix kDeuteranopia{{{0.367322, 0.860646, -0.227968},
                                {0.280085, 0.672501, 0.047413},
                                {-0.011820, 0.042940, 0.968881}}};
constexpr Matrix kProtanopia{{{0.152286, 1.052583, -0.204868},
                              {0.114503, 0.786281, 0.099216},
                              {-0.003882, -0.048116, 1.051998}}};

double toLinear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double toSrgb(double c) {
    c = std::min(std::max(c, 0.0), 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

std::array<double, 3> seenWith(const Matrix& m, const std::array<unsigned char, 3>& rgb) {
    std::array<double, 3> linear{};
    for (int i = 0; i < 3; ++i) {
        linear[i] = toLinear(rgb[i] / 255.0);
    }
    std::array<double, 3> out{};
    for (int i = 0; i < 3; ++i) {
        out[i] = toSrgb(m[i][0] * linear[0] + m[i][1] * linear[1] + m[i][2] * linear[2]);
    }
    return out;
}

} // namespace

TEST(ComponentStateStyle, EveryStateHasItsOwnMarker) {
    for (std::size_t a = 0; a < kComponentStates; ++a) {
        for (std::size_t b = a + 1; b < kComponentStates; ++b) {
            EXPECT_NE(kStateMarkers[a], kStateMarkers[b])
                << kStateLabels[a] << ", " << kStateLabels[b];
        }
    }
}

TEST(ComponentStateStyle, ColoursStayApartUnderColourBlindness) {
    // 0.3 of the unit RGB cube's scale apart, as simulated sRGB: the old palette's green and red
    // (growing, dying) came within 0.17 of each other under deuteranopia.
    for (const Matrix* m : {&kDeuteranopia, &kProtanopia}) {
        for (std::size_t a = 0; a < kComponentStates; ++a) {
            for (std::size_t b = a + 1; b < kComponentStates; ++b) {
                const auto ca = seenWith(*m, kStateColours[a]);
                const auto cb = seenWith(*m, kStateColours[b]);
                const double distance =
                    std::sqrt(std::pow(ca[0] - cb[0], 2) + std::pow(ca[1] - cb[1], 2) +
                              std::pow(ca[2] - cb[2], 2));
                EXPECT_GT(distance, 0.3) << kStateLabels[a] << ", " << kStateLabels[b];
            }
        }
    }
}
