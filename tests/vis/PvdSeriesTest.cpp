// The .pvd index's time steps (vis/src/export/PvdSeries.h): each is the shortest decimal text that
// reads back as the frame's time, so ParaView shows the times the run computed.
#include "export/PvdSeries.h"

#include "ExportTestUtil.h"
#include "export/OutputFolder.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace seastate::vis {
namespace {

/// The timestep attributes of a .pvd, as text.
std::vector<std::string> timestepTexts(const std::filesystem::path& path) {
    std::vector<std::string> texts;
    const std::string key = "timestep=\"";
    for (const std::string& line : test::readLines(path)) {
        const std::size_t at = line.find(key);
        if (at != std::string::npos) {
            const std::size_t begin = at + key.size();
            texts.push_back(line.substr(begin, line.find('"', begin) - begin));
        }
    }
    return texts;
}

TEST(PvdSeries, TimestepsAreTheShortestTextsThatReadBackExactly) {
    test::ScratchDir dir;
    const detail::OutputFolder folder(dir.str());
    const std::vector<double> times{0.0,    0.1,          0.1 + 0.2,   1.0 / 3.0, 60.0,
                                    1.0e-5, 123456.78125, 4.0e9 / 7.0, 5e-324,    1.0e300};
    {
        detail::PvdSeries series(folder, "surface.pvd");
        for (std::size_t i = 0; i < times.size(); ++i) {
            series.add(times[i], "surface_" + std::to_string(i) + ".vtp");
        }
        series.write(false);
    }
    const auto texts = timestepTexts(dir.path() / "surface.pvd");
    ASSERT_EQ(texts.size(), times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        EXPECT_EQ(std::strtod(texts[i].c_str(), nullptr), times[i]) << texts[i];
        // No text with fewer significant digits reads back as the same time.
        std::string mantissa;
        for (const char c : texts[i].substr(0, texts[i].find('e'))) {
            if (c >= '0' && c <= '9') {
                mantissa += c;
            }
        }
        mantissa.erase(0, mantissa.find_first_not_of('0'));
        mantissa.erase(mantissa.find_last_not_of('0') + 1);
        const std::size_t digits = mantissa.size();
        for (std::size_t fewer = 1; fewer < digits; ++fewer) {
            char shorter[40];
            std::snprintf(shorter, sizeof shorter, "%.*g", static_cast<int>(fewer), times[i]);
            EXPECT_NE(std::strtod(shorter, nullptr), times[i]) << texts[i] << " vs " << shorter;
        }
    }
    EXPECT_EQ(texts[1], "0.1");
    EXPECT_EQ(texts[2], "0.30000000000000004");
    EXPECT_EQ(texts[4], "60");
    EXPECT_EQ(texts[8], "5e-324"); // a subnormal: 15 digits would not be the shortest
}

} // namespace
} // namespace seastate::vis
