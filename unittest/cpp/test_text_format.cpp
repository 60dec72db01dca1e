// Unit tests of the fast dump text (src/WOODBEAM/text_format.h) against snprintf.
// No LAMMPS needed: g++ -std=c++17 -I src/WOODBEAM test_text_format.cpp -lgtest -lgtest_main -pthread

#include "text_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace WoodBeam;

namespace {

std::string fast_g(double v)
{
  char buf[64];
  return std::string(buf, put_g(buf, v));
}

std::string printf_g(double v)
{
  char buf[64];
  snprintf(buf, sizeof(buf), "%g ", v);
  return buf;
}

}    // namespace

TEST(TextFormat, GMatchesPrintfOnRandomAndSpecialValues)
{
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> mant(-10.0, 10.0);
  std::uniform_int_distribution<int> expo(-320, 310);
  std::vector<double> v = {0.0, -0.0, 1.0, -1.0, 0.1, 1e-5, 1e-4, 123456.0, 1234567.0, 999999.5, 9999995.0,
                           0.00001234565, 1e300, 5e-324, std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::min(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  for (int k = 0; k < 200000; k++) v.push_back(mant(rng) * std::pow(10.0, expo(rng) % 40));
  for (int k = 0; k < 20000; k++) v.push_back(mant(rng) * std::pow(10.0, expo(rng)));
  for (int k = 0; k < 20000; k++) v.push_back(std::round(mant(rng) * 1e6) / 1e6 * 1000.0);    // positions
  for (double x : v) ASSERT_EQ(fast_g(x), printf_g(x)) << x;
  if (FAST_TEXT) EXPECT_EQ(text_format("%g ", false), TEXT_G);
}

TEST(TextFormat, NanHasPrintfsSpelling)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fast_g(nan), printf_g(nan));
  EXPECT_EQ(fast_g(-nan), printf_g(-nan));
}

TEST(TextFormat, IntegersMatchPrintf)
{
  for (long long x : {0LL, 1LL, -1LL, 43682LL, 2147483647LL, -2147483648LL, 1LL << 40}) {
    char a[64], b[64];
    std::string fast(a, put_d(a, x));
    snprintf(b, sizeof(b), "%lld ", x);
    EXPECT_EQ(fast, b);
  }
}

TEST(TextFormat, OnlyTheDefaultFormatsTakeTheFastPath)
{
  EXPECT_EQ(text_format("%.8g ", false), TEXT_PRINTF);
  EXPECT_EQ(text_format("%g", false), TEXT_PRINTF);    // no trailing space: not a dump column format
  EXPECT_EQ(text_format("%5d ", true), TEXT_PRINTF);
  EXPECT_EQ(text_format("%g ", true), TEXT_PRINTF);
  EXPECT_EQ(text_format("%d ", true), FAST_TEXT ? TEXT_D : TEXT_PRINTF);
}
