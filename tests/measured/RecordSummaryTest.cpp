// Lines about measured records: the record picker's Hs, Tp and mean direction, and the note for a
// file without directional data, in the compass convention of docs/directions.md.
#include <seastate/app/measured/MeasuredFiles.h>
#include <seastate/app/measured/RecordSummary.h>
#include <seastate/core/common/Compass.h>
#include <seastate/core/measured/SpectrumText.h>

#include <gtest/gtest.h>

#include <cmath>

namespace seastate::app {
namespace {

const std::string kNdbc = SEASTATE_SOURCE_DIR "/data/ndbc/";

} // namespace

TEST(Compass, BearingsOfSeaStatesDirections) {
    // theta from +x (east) toward +z (south): 0 points east, 90 deg south.
    EXPECT_DOUBLE_EQ(core::bearingToward(0.0), 90.0);
    EXPECT_DOUBLE_EQ(core::bearingToward(core::degToRad(90.0)), 180.0);
    EXPECT_DOUBLE_EQ(core::bearingFrom(core::degToRad(90.0)), 0.0); // toward south: from north
    EXPECT_NEAR(core::bearingFrom(core::thetaFromNautical(159.0)), 159.0, 1e-9);
    EXPECT_STREQ(core::compassPoint(159.0), "SSE");
    EXPECT_STREQ(core::compassPoint(359.0), "N");
    EXPECT_STREQ(core::compassPoint(270.0), "W");
}

TEST(RecordSummary, GivesHsTpAndTheMeanDirectionFromTheRecord) {
    const MeasuredSource source(kNdbc + "41010.data_spec");
    const auto record = source.record("2020-06-08 03:50");
    const RecordSummary s = summarizeRecord(*record);
    EXPECT_EQ(s.time, "2020-06-08 03:50");
    EXPECT_NEAR(s.hs, 4.0 * std::sqrt(record->variance()), 1e-12);
    EXPECT_TRUE(s.directional);
    // docs/measured-spectra.md: the file's mean direction is from 158.6 deg true.
    EXPECT_NEAR(core::bearingFrom(s.meanDirection), 158.6, 0.05);
    const std::string facts = recordFacts(s);
    EXPECT_NE(facts.find("from 159 deg true (SSE)"), std::string::npos) << facts;
    EXPECT_NE(facts.find("Hs "), std::string::npos) << facts;
    EXPECT_NE(facts.find("Tp "), std::string::npos) << facts;
}

TEST(RecordSummary, ThePickerListsEveryRecordWithItsFacts) {
    const MeasuredSource source(kNdbc + "41010.data_spec");
    const std::vector<RecordChoice> choices = recordChoices(source);
    ASSERT_EQ(choices.size(), source.times().size());
    bool found = false;
    for (const RecordChoice& choice : choices) {
        EXPECT_EQ(choice.label.rfind(choice.time + "   Hs ", 0), 0U) << choice.label;
        if (choice.time == "2020-06-08 03:50") {
            found = true;
            EXPECT_EQ(choice.label, "2020-06-08 03:50   " +
                                        recordFacts(summarizeRecord(*source.record(choice.time))));
            EXPECT_NE(choice.label.find("from 159 deg true (SSE)"), std::string::npos);
        }
    }
    EXPECT_TRUE(found);
}

TEST(RecordSummary, AFileWithoutDirectionsSaysWhatWasAssumed) {
    const MeasuredSource source(kNdbc + "44004w2000.txt");
    core::SeaParams sea;
    sea.spectrum = core::SpectrumModel::Measured;
    sea.measured = source.record("");
    EXPECT_FALSE(sea.measured->directional());
    EXPECT_NE(recordFacts(summarizeRecord(*sea.measured)).find("no directional data"),
              std::string::npos);
    EXPECT_EQ(assumedDirectionNote(sea),
              "44004w2000.txt has no directional data: ITTC cos^2 spreading assumed around "
              "toward 0 deg, from 270 deg true (W)");
    const MeasuredSource directional(kNdbc + "41010.data_spec");
    sea.measured = directional.record("");
    EXPECT_EQ(assumedDirectionNote(sea), "");
}

} // namespace seastate::app
