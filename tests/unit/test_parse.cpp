// Strict reading of numbers from input words (physics/parse.h).
#include <gtest/gtest.h>

#include "parse.h"

TEST(Parse, NumberTakesWholeWordsOnly)
{
  double v = -1.0;
  EXPECT_TRUE(mcg::parse_number("0.001", v));
  EXPECT_DOUBLE_EQ(v, 0.001);
  EXPECT_TRUE(mcg::parse_number("-2.5e3", v));
  EXPECT_DOUBLE_EQ(v, -2500.0);
  v = 7.0;
  for (const char *bad : {"", "abc", "1e-3x", "0.1 ", " ", "1..2", "nan", "inf", "1e999", "--1"}) {
    EXPECT_FALSE(mcg::parse_number(bad, v)) << "'" << bad << "'";
    EXPECT_DOUBLE_EQ(v, 7.0) << "a refused word leaves the value alone";
  }
  EXPECT_FALSE(mcg::parse_number(nullptr, v));
}

TEST(Parse, IntegerRefusesFractionsAndOverflow)
{
  int n = 0;
  EXPECT_TRUE(mcg::parse_int("250", n));
  EXPECT_EQ(n, 250);
  EXPECT_TRUE(mcg::parse_int("-3", n));
  EXPECT_EQ(n, -3);
  n = 9;
  for (const char *bad : {"", "1.5", "10x", "1e3", "99999999999", "x"}) {
    EXPECT_FALSE(mcg::parse_int(bad, n)) << "'" << bad << "'";
    EXPECT_EQ(n, 9);
  }
}
