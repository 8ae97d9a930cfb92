// The compiled-in sea-state table (paper Table 1 with the class-6 step corrected).
#include <seastate/core/spectra/SeaStateTable.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace seastate::core;

TEST(SeaStateTable, EveryClassMatchesThePaper) {
    struct Row {
        int number;
        double uLo, uHi, wLo, wHi, dw;
        int count;
    };
    const Row expected[] = {{1, 0, 5.5, 1.2, 6.0, 0.2, 24},  {2, 5.5, 8, 0.6, 4.0, 0.2, 17},
                            {3, 8, 11.5, 0.4, 2.5, 0.1, 21}, {4, 11.5, 14, 0.4, 1.8, 0.1, 14},
                            {5, 14, 17, 0.3, 1.4, 0.05, 22}, {6, 17, INFINITY, 0.2, 1.2, 0.05, 20}};
    const auto& classes = SeaStateTable::builtin().classes();
    ASSERT_EQ(classes.size(), 6U);
    for (std::size_t i = 0; i < 6; ++i) {
        const Row& r = expected[i];
        const SeaStateClass& c = classes[i];
        EXPECT_EQ(c.number, r.number);
        EXPECT_EQ(c.uLo, r.uLo);
        EXPECT_EQ(c.uHi, r.uHi);
        EXPECT_EQ(c.band.wMin, r.wLo);
        EXPECT_EQ(c.band.wMax, r.wHi);
        EXPECT_EQ(c.band.dw, r.dw);
        EXPECT_EQ(c.band.count, r.count);
        // Bin centres stay inside the band: first at wMin + dw/2, last at wMax - dw/2.
        EXPECT_NEAR(c.band.centre(0), r.wLo + r.dw / 2, 1e-15);
        EXPECT_NEAR(c.band.centre(r.count - 1), r.wHi - r.dw / 2, 1e-13);
    }
}

TEST(SeaStateTable, BoundsAreHalfOpen) {
    const SeaStateTable& table = SeaStateTable::builtin();
    EXPECT_EQ(table.lookup(0.0).number, 1);
    EXPECT_EQ(table.lookup(5.4999).number, 1);
    EXPECT_EQ(table.lookup(5.5).number, 2);
    EXPECT_EQ(table.lookup(8.0).number, 3);
    EXPECT_EQ(table.lookup(11.5).number, 4);
    EXPECT_EQ(table.lookup(14.0).number, 5);
    EXPECT_EQ(table.lookup(17.0).number, 6);
    EXPECT_EQ(table.lookup(60.0).number, 6);
    EXPECT_THROW(table.lookup(-0.1), std::invalid_argument);
    EXPECT_THROW(table.lookup(NAN), std::invalid_argument);
}

TEST(SeaStateTable, MalformedCsvIsRejectedWithTheLine) {
    const std::string header = "class,name,u_lo,u_hi,w_lo,w_hi,dw,count\n";
    try {
        SeaStateTable::fromCsv(header + "1,a,0,inf,1.2,6.0,0.2,23\n");
        FAIL() << "a count that disagrees with its band must be rejected";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
    EXPECT_THROW(SeaStateTable::fromCsv(header + "1,a,0,5,1.2,6.0,0.2,24\n"),
                 std::invalid_argument);
    EXPECT_THROW(SeaStateTable::fromCsv(header + "1,a,0,inf,1.2,x,0.2,24\n"),
                 std::invalid_argument);
    EXPECT_THROW(SeaStateTable::fromCsv("u,v\n"), std::invalid_argument);
    EXPECT_NO_THROW(SeaStateTable::fromCsv("# comment\n" + header + "1,a,0,inf,1.2,6.0,0.2,24\n"));
}

TEST(FrequencyBand, FromEdgesChecksTheStep) {
    EXPECT_EQ(FrequencyBand::fromEdges(0.3, 1.4, 0.05).count, 22);
    EXPECT_THROW(FrequencyBand::fromEdges(1.0, 1.0, 0.1), std::invalid_argument);
    EXPECT_THROW(FrequencyBand::fromEdges(1.0, 2.0, 0.0), std::invalid_argument);
    EXPECT_THROW(FrequencyBand::fromEdges(1.0, 2.0, 0.3), std::invalid_argument);
    EXPECT_THROW(FrequencyBand::fromEdges(0.0, 1e3, 1e-5), std::invalid_argument);
}
