// The three number forms: shortest round trip, significant digits, fixed decimals.
#include "core/number_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

using namespace walker;

TEST(NumberFormat, ShortestTextReadsBackExactly) {
  EXPECT_EQ(shortest_text(0.1), "0.1");
  EXPECT_EQ(shortest_text(1e-05), "1e-05");
  EXPECT_EQ(shortest_text(2.0), "2");
  EXPECT_EQ(shortest_text(std::numeric_limits<double>::infinity()), "inf");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(shortest_text(third)), third);
}

TEST(NumberFormat, SignificantTextRoundsAndDashesNonFinite) {
  EXPECT_EQ(significant_text(0.333333), "0.333");
  EXPECT_EQ(significant_text(1234.5), "1.23e+03");
  EXPECT_EQ(significant_text(0.0046416, 3), "0.00464");
  EXPECT_EQ(significant_text(0.05, 6), "0.05");
  EXPECT_EQ(significant_text(std::nan(""), 3), "–");
  EXPECT_EQ(significant_text(-std::numeric_limits<double>::infinity()), "–");
}

TEST(NumberFormat, FixedTextKeepsItsDecimals) {
  EXPECT_EQ(fixed_text(1.0, 2), "1.00");
  EXPECT_EQ(fixed_text(-0.125, 1), "-0.1");
  EXPECT_EQ(fixed_text(3.14159), "3.14");
}

// What the options and number lists read (issue 23: strtod took hex floats, 0x1.2p0).
TEST(NumberFormat, ParseDecimalTakesDecimalsOnly) {
  double v = -7;
  for (const auto& [text, want] : std::vector<std::pair<std::string, double>>{
           {"1", 1}, {"-1.5", -1.5}, {"+2", 2}, {".5", 0.5}, {"5.", 5}, {"1e3", 1000}, {"1E-2", 0.01}, {"0", 0}}) {
    EXPECT_TRUE(parse_decimal(text, v)) << text;
    EXPECT_EQ(v, want) << text;
  }
  for (const std::string text : {"", "0x1.2p0", "0X10", "inf", "nan", "infinity", " 1", "1 ", "1.5x", "e3", ".", "-", "1e",
                                 "1e+", "1e999", "--1", "1,5"}) {
    v = -7;
    EXPECT_FALSE(parse_decimal(text, v)) << "'" << text << "'";
    EXPECT_EQ(v, -7) << "untouched on failure: " << text;
  }
}
