// Every enum's name table: names round-trip, are unique, and an unknown name is rejected with the
// list of accepted ones.
#include <seastate/core/common/Compression.h>
#include <seastate/core/common/Names.h>
#include <seastate/core/session/Scenario.h>
#include <seastate/core/spectra/SeaParams.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/core/spectra/Spreading.h>

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

namespace seastate::core {
namespace {

template <typename E>
class NameTableTest : public ::testing::Test {};

using Enums = ::testing::Types<SpectrumModel, SpreadingModel, FrequencySampling, WindChange,
                               TransitionMode, Compression>;
TYPED_TEST_SUITE(NameTableTest, Enums);

TYPED_TEST(NameTableTest, EveryValueRoundTrips) {
    for (const NamedValue<TypeParam>& row : NameTable<TypeParam>::kTable) {
        EXPECT_EQ(parseName<TypeParam>(toString(row.value)), row.value) << row.name;
        EXPECT_FALSE(labelOf(row.value).empty()) << row.name;
    }
}

TYPED_TEST(NameTableTest, NamesAndValuesAreUnique) {
    std::set<std::string> names;
    std::set<TypeParam> values;
    for (const NamedValue<TypeParam>& row : NameTable<TypeParam>::kTable) {
        EXPECT_TRUE(names.insert(row.name).second) << row.name;
        EXPECT_TRUE(values.insert(row.value).second) << row.name;
    }
    EXPECT_EQ(namesOf<TypeParam>().size(), NameTable<TypeParam>::kTable.size());
}

TYPED_TEST(NameTableTest, UnknownNameListsTheAcceptedOnes) {
    try {
        (void)parseName<TypeParam>("no-such-name");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& error) {
        const std::string expected = std::string(NameTable<TypeParam>::kWhat) + " must be one of " +
                                     joinedNames<TypeParam>() + " (got \"no-such-name\")";
        EXPECT_EQ(error.what(), expected);
        for (const std::string& name : namesOf<TypeParam>()) {
            EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << name;
        }
    }
}

TEST(Names, ExceptedValuesAreNeitherAcceptedNorListed) {
    const std::vector<SpectrumModel> except{SpectrumModel::Measured};
    EXPECT_EQ(joinedNames<SpectrumModel>("", except), "pm, jonswap, tma");
    EXPECT_EQ(parseName<SpectrumModel>("tma", except), SpectrumModel::Tma);
    try {
        (void)parseName<SpectrumModel>("measured", except);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& error) {
        EXPECT_STREQ(error.what(), "spectrum must be one of pm, jonswap, tma (got \"measured\")");
    }
}

TEST(Names, QuotedListAsScenarioMessagesShowIt) {
    EXPECT_EQ(joinedNames<WindChange>("\""), "\"step\", \"ramp\"");
}

TEST(Names, ModelObjectsReportTheirTableName) {
    EXPECT_EQ(makeSpectrum({})->name(), toString(SpectrumModel::PiersonMoskowitz));
    EXPECT_EQ(makeSpreading({SpreadingModel::Cos2s, 10.0})->name(),
              toString(SpreadingModel::Cos2s));
}

} // namespace
} // namespace seastate::core
