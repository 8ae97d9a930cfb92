// File names in one-line messages (core/Quoted.h): plain names as they are, anything that could
// split or forge a line quoted and escaped; UTF-8 checking.
#include <seastate/core/common/Quoted.h>

#include <gtest/gtest.h>

#include <string>

using seastate::core::firstBadByte;
using seastate::core::quotePath;

TEST(Quoted, PlainNamesStayAsTheyAreOthersAreQuotedAndEscaped) {
    EXPECT_EQ(quotePath("data/storm.json"), "data/storm.json");
    EXPECT_EQ(quotePath("tempête.json"), "tempête.json");
    EXPECT_EQ(quotePath("two\nlines.json"), R"("two\nlines.json")");
    EXPECT_EQ(quotePath("a b\t\r\x01\x7f.json"), R"("a b\t\r\x01\x7f.json")");
    EXPECT_EQ(quotePath(R"(say "hi"\.json)"), R"("say \"hi\"\\.json")");
    EXPECT_EQ(quotePath("bad\xC3(.json"), R"("bad\xc3(.json")");
    EXPECT_EQ(quotePath(""), R"("")");
}

TEST(Quoted, FirstBadByteFindsBrokenUtf8AndNulBytes) {
    bool isNul = false;
    EXPECT_EQ(firstBadByte("tempête", isNul), std::string::npos);
    EXPECT_EQ(firstBadByte("ab\xC3(", isNul), 2U);
    EXPECT_FALSE(isNul);
    EXPECT_EQ(firstBadByte(std::string("ab\0c", 4), isNul), 2U);
    EXPECT_TRUE(isNul);
    EXPECT_EQ(firstBadByte("\xC0\x80", isNul), 0U);         // overlong NUL
    EXPECT_EQ(firstBadByte("\xED\xA0\x80", isNul), 0U);     // a surrogate
    EXPECT_EQ(firstBadByte("\xF4\x90\x80\x80", isNul), 0U); // beyond U+10FFFF
}
