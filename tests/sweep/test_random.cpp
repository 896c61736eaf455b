// The portable random streams (docs/sweeps.md, "Random streams"): golden values pin the
// generator, the seed-sequence and the transforms, so a compiler or library that computed
// them differently fails here. References from an independent Python implementation of the
// same algorithms and from Python's statistics.NormalDist.inv_cdf (itself AS 241).
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "tres/sweep/random.hpp"

using namespace tres::sweep;

TEST(SweepRandom, SeedSequenceAndXoshiroMatchTheReference) {
  EXPECT_EQ(stream_key(1, 0), 0x48294f70ccf5e4fcULL);
  Xoshiro256 g(stream_key(1, 0));
  EXPECT_EQ(g.next(), 0x8f5af92613efff44ULL);
  EXPECT_EQ(g.next(), 0xa7b25967699b10efULL);
  EXPECT_EQ(g.next(), 0x2760175e20551ae8ULL);
  Xoshiro256 h(stream_key(1, 0));
  EXPECT_EQ(h.uniform(), 0.5599818914378716);
}

TEST(SweepRandom, NeighbouringRunsGetUnrelatedKeys) {
  std::set<std::uint64_t> keys;
  for (std::uint64_t i = 0; i < 10000; ++i) keys.insert(stream_key(7, i));
  EXPECT_EQ(keys.size(), 10000U);
  // Not seed + i: run 1 of seed 1 is not run 0 of seed 2.
  EXPECT_NE(stream_key(1, 1), stream_key(2, 0));
}

TEST(SweepRandom, UniformStaysInsideTheOpenInterval) {
  Xoshiro256 g(stream_key(3, 3));
  double lo = 1, hi = 0, sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = g.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);  // 5 sigma of the mean is 0.0046
}

TEST(SweepRandom, BoundedIntegersCoverTheirRange) {
  Xoshiro256 g(stream_key(5, 0));
  int counts[7] = {};
  for (int i = 0; i < 70000; ++i) ++counts[g.below(7)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);  // 5 sigma = 462
}

TEST(SweepRandom, PortableLogIsWithinTwoUlpOfTheLibrary) {
  for (double x :
       {1e-300, 2.5e-300, 1e-10, 0.001, 0.3, 0.5, 0.7071067811865476, 1.0, 1.4142135623730951, 2.0, 10.0, 1e10}) {
    const double ref = std::log(x);
    EXPECT_LE(std::fabs(portable_log(x) - ref), 2.0 * std::fabs(std::nextafter(ref, 2 * ref + 1) - ref) + 1e-300) << x;
  }
  EXPECT_EQ(portable_log(1.0), 0.0);
  // Subnormal input.
  EXPECT_NEAR(portable_log(4.9406564584124654e-324), -744.4400719213812, 1e-12);
}

TEST(SweepRandom, NormalQuantileMatchesAS241) {
  // Python statistics.NormalDist().inv_cdf (AS 241); ours uses portable_log in the tails, so
  // allow a few ulp there.
  EXPECT_NEAR(normal_quantile(0.5599818914378716), 0.15092330398934886, 1e-16);
  EXPECT_NEAR(normal_quantile(0.975), 1.9599639845400536, 4e-16);
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306167813, 4e-15);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 8e-15);
  EXPECT_NEAR(normal_quantile(0.3), -0.5244005127080407, 1e-16);
  EXPECT_NEAR(normal_quantile(0.9999999), 5.199337582290662, 8e-15);
  EXPECT_NEAR(normal_quantile(2.5e-300), -37.02237291093849, 1e-13);
  EXPECT_EQ(normal_quantile(0.5), 0.0);
}
