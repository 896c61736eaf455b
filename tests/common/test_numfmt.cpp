// shortest() against its definition, std::to_chars(double) (shortest_reference): the fast
// path (Dragonbox digits, our own layout) must give the same bytes for every double.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "tres/common/error.hpp"
#include "tres/common/numfmt.hpp"

namespace {

void expect_same(double x) {
  ASSERT_EQ(tres::shortest(x), tres::shortest_reference(x)) << std::bit_cast<std::uint64_t>(x);
}

TEST(Shortest, EdgesOfTheLayout) {
  // Zero, the %f / %e boundaries (ties go to %f), whole numbers up to and past 10^15 and
  // 2^53, the three-digit exponents, subnormals and the extremes.
  for (const double x : {0.0,
                         -0.0,
                         1.0,
                         -1.0,
                         0.5,
                         0.1,
                         0.2,
                         0.3,
                         1e-4,
                         1e-5,
                         1.5e-5,
                         0.0001234,
                         12345.0,
                         99999.0,
                         100000.0,
                         123456.0,
                         1e5,
                         1.2e5,
                         1e15,
                         1e16,
                         123456789012345.0,
                         1234567890123456.0,
                         12345678901234567.0,
                         9007199254740992.0,
                         9007199254740993.0,
                         1e21,
                         1e22,
                         1e23,
                         1.7976931348623157e308,
                         5e-324,
                         2.2250738585072014e-308,
                         1e100,
                         1e-100,
                         1e99,
                         1e-99,
                         185.65908428113153,
                         0.005,
                         2.36,
                         -1.7,
                         1.0 / 3.0,
                         2.0 / 3.0,
                         1e300 * 3.0}) {
    expect_same(x);
    expect_same(-x);
  }
  EXPECT_EQ(tres::shortest(-0.0), "0");
  EXPECT_EQ(tres::shortest(100000.0), "1e+05");
  EXPECT_EQ(tres::shortest(12345.0), "12345");
  EXPECT_THROW((void)tres::shortest(std::numeric_limits<double>::quiet_NaN()), tres::InternalError);
  EXPECT_THROW((void)tres::shortest(std::numeric_limits<double>::infinity()), tres::InternalError);
}

TEST(Shortest, EveryPowerOfTenAndTwoAndTheirNeighbours) {
  for (int k = -325; k <= 308; ++k) {
    const double p = std::pow(10.0, k);
    for (double x = p, i = 0; i < 4 && std::isfinite(x); ++i, x = std::nextafter(x, 0.0)) expect_same(x);
    for (double x = p, i = 0; i < 4 && std::isfinite(x); ++i, x = std::nextafter(x, INFINITY)) expect_same(x);
  }
  for (int k = -1074; k <= 1023; ++k) expect_same(std::ldexp(1.0, k));
}

TEST(Shortest, RandomBitPatterns) {
  std::mt19937_64 rng(18);
  for (int i = 0; i < 2'000'000; ++i) {
    const double x = std::bit_cast<double>(rng());
    if (std::isfinite(x)) expect_same(x);
  }
}

TEST(Shortest, RandomValuesOfTheSizeAHistoryHolds) {
  // Decimal-looking numbers (few digits: where ties between layouts are common) and
  // results of arithmetic, between 1e-9 and 1e7.
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> exp10(-9.0, 7.0);
  std::uniform_int_distribution<int> digits(0, 99999);
  for (int i = 0; i < 2'000'000; ++i) {
    const double x = std::pow(10.0, exp10(rng));
    expect_same(x);
    expect_same(digits(rng) * std::pow(10.0, static_cast<int>(exp10(rng))));
    expect_same(digits(rng) / 1000.0);
  }
}

}  // namespace
