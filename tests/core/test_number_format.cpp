// The three number forms: shortest round trip, significant digits, fixed decimals.
#include "core/number_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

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
