// The one number formatter, CSV splitter and escaper of core (NumberText.h, CsvText.h,
// Quoted.h): their exact forms.
#include <seastate/core/common/CsvText.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/core/common/Quoted.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace seastate::core;

TEST(TextForms, FormatDecimalIsPrintfsGWithTheGivenDigits) {
    EXPECT_EQ(formatDecimal(0.1, 6), "0.1");
    EXPECT_EQ(formatDecimal(1.0 / 3.0, 6), "0.333333");
    EXPECT_EQ(formatDecimal(2.1351607116, 6), "2.13516");
    EXPECT_EQ(formatDecimal(1.5e-7, 6), "1.5e-07");
    EXPECT_EQ(formatDecimal(1234567.0, 6), "1.23457e+06");
    EXPECT_EQ(formatDecimal(-0.5, 1), "-0.5");
    EXPECT_EQ(formatDecimal(1.0 / 3.0, 0), "0.3");            // clamped to 1 digit
    EXPECT_EQ(formatDecimal(0.1, 40), "0.10000000000000001"); // clamped to 17
    EXPECT_EQ(formatDecimal(HUGE_VAL, 6), "inf");
    EXPECT_EQ(formatDecimal(-HUGE_VAL, 6), "-inf");
    EXPECT_EQ(formatDecimal(-std::numeric_limits<double>::quiet_NaN(), 6), "nan");
    // 17 digits read back as the same double.
    for (const double x : {0.1, 2.0 / 3.0, 1e-300, 6.02214076e23}) {
        double back = 0.0;
        ASSERT_TRUE(readDecimal(formatDecimal(x, 17), back));
        EXPECT_EQ(back, x);
    }
}

TEST(TextForms, SplitCsvLineTrimsEveryFieldAndKeepsATrailingEmptyOne) {
    EXPECT_EQ(splitCsvLine("t (s), eta_1 (m) ,\tfolded_1\r"),
              (std::vector<std::string>{"t (s)", "eta_1 (m)", "folded_1"}));
    EXPECT_EQ(splitCsvLine("1,,2,"), (std::vector<std::string>{"1", "", "2", ""}));
    EXPECT_EQ(splitCsvLine(" "), (std::vector<std::string>{""}));
    EXPECT_TRUE(splitCsvLine("").empty());
}

TEST(TextForms, OneEscaperWritesMessagesAndJson) {
    const std::string text = "a\"b\\c\nd\x01\x7f";
    std::string message, json, controls;
    appendEscaped(message, text, EscapeStyle::Message);
    appendEscaped(json, text, EscapeStyle::Json);
    appendEscaped(controls, text, EscapeStyle::Controls);
    EXPECT_EQ(message, R"(a\"b\\c\nd\x01\x7f)");
    EXPECT_EQ(json, "a\\\"b\\\\c\\nd\\u0001\x7f"); // JSON may hold DEL as it is
    EXPECT_EQ(controls, "a\"b\\c\\nd\\x01\\x7f");
    std::string notUtf8;
    appendEscaped(notUtf8, "caf\xe9", EscapeStyle::Json);
    EXPECT_EQ(notUtf8, "caf\\u00e9");
    std::string utf8;
    appendEscaped(utf8, "caf\xc3\xa9", EscapeStyle::Json);
    EXPECT_EQ(utf8, "caf\xc3\xa9");
}
