// Peaks, time above thresholds and onset rate (docs/model.md §10 item 3) on synthetic tracks whose
// answers are known by hand. Each bound states its tolerance and the measured error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <span>
#include <vector>

#include "tres/judge/forces.hpp"

namespace {

using tres::judge::ForceResult;
using tres::judge::judge_forces;
using tres::judge::peak_onset_rate;
using tres::judge::PoseSample;
using tres::judge::time_above;
using tres::judge::Track;

Track make_track(const std::vector<double>& t, const std::vector<double>& gees) {
  Track track;
  for (std::size_t i = 0; i < t.size(); ++i) {
    PoseSample s;
    s.t_s = t[i];
    s.gees_g = gees[i];
    s.gmm_g = Eigen::Vector3d(0.0, gees[i], 0.0);
    s.gmm2_g = gees[i];
    track.samples.push_back(s);
  }
  return track;
}

TEST(ForcePeaks, LargestAndLeastByAxisWithTimes) {
  // GMM1 reaches +8 and −12, GMM2 +9 and −4, GMM3 +5 and −5. Exact values from the samples
  // (tolerance 0: the extremes are sample values); the first occurrence wins a tie.
  Track track;
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.3, 0.3, 0.5};
  const std::vector<Eigen::Vector3d> gmm = {{0, 1, 0}, {8, 3, 5}, {-2, 9, 1}, {-12, -4, 0}, {1, 2, -5}, {0, 1, 0}};
  for (std::size_t i = 0; i < t.size(); ++i) {
    PoseSample s;
    s.t_s = t[i];
    s.gmm_g = gmm[i];
    s.gmm2_g = gmm[i].y();
    s.gees_g = gmm[i].norm();
    track.samples.push_back(s);
  }
  const ForceResult r = judge_forces(track);
  EXPECT_EQ(r.axes[0].min.value, -12.0);
  EXPECT_EQ(r.axes[0].min.t_s, 0.3);
  EXPECT_EQ(r.axes[0].max.value, 8.0);
  EXPECT_EQ(r.axes[0].max.t_s, 0.1);
  EXPECT_EQ(r.axes[1].max.value, 9.0);
  EXPECT_EQ(r.axes[1].max.t_s, 0.2);
  EXPECT_EQ(r.axes[1].min.value, -4.0);
  EXPECT_EQ(r.axes[1].min.t_s, 0.3);
  EXPECT_EQ(r.axes[2].max.value, 5.0);
  EXPECT_EQ(r.axes[2].max.t_s, 0.1);
  EXPECT_EQ(r.axes[2].min.value, -5.0);
  EXPECT_EQ(r.axes[2].min.t_s, 0.3);
  EXPECT_DOUBLE_EQ(r.gees.value, std::sqrt(144.0 + 16.0));
  EXPECT_EQ(r.gees.t_s, 0.3);
}

TEST(ForceTimeAbove, TrianglePulse) {
  // GEES 0 → 30 g → 0 over 2 s: above X for 2 (1 − X/30) s: 4/3, 1, 2/3 s.
  // Tolerance 1e-12 s; measured ≤ 2.2e-16 s.
  const Track track = make_track({0.0, 1.0, 2.0}, {0.0, 30.0, 0.0});
  const ForceResult r = judge_forces(track);
  EXPECT_NEAR(r.time_above_gees_s[0], 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.time_above_gees_s[1], 1.0, 1e-12);
  EXPECT_NEAR(r.time_above_gees_s[2], 2.0 / 3.0, 1e-12);
  EXPECT_EQ(r.gees.value, 30.0);
  EXPECT_EQ(r.gees.t_s, 1.0);
}

TEST(ForceTimeAbove, StepsAtRepeatedTimesAndIrregularSamples) {
  // A plateau of 25 g between two discontinuities at 0.1 s and 0.35 s (repeated times), then a
  // ramp from 25 g at 0.5 s to 5 g at 0.7 s (crosses 20 at 0.55, 15 at 0.6, 10 at 0.65), on
  // irregular samples. Above 20: 0.25 + 0.05; above 15: 0.25 + 0.1; above 10: 0.25 + 0.15.
  // A value exactly on the threshold does not count (strictly above). Tolerance 1e-12 s;
  // measured ≤ 5.6e-17 s.
  const std::vector<double> t = {0.0, 0.1, 0.1, 0.2, 0.35, 0.35, 0.5, 0.5, 0.53, 0.7, 0.9};
  const std::vector<double> g = {1.0, 1.0, 25.0, 25.0, 25.0, 10.0, 10.0, 25.0, 22.0, 5.0, 5.0};
  EXPECT_NEAR(time_above(t, g, 20.0), 0.30, 1e-12);
  EXPECT_NEAR(time_above(t, g, 15.0), 0.35, 1e-12);
  EXPECT_NEAR(time_above(t, g, 10.0), 0.40, 1e-12);
}

TEST(ForceOnset, RampOnIrregularSamples) {
  // GEES 1 g until 0.1 s, then a ramp of 200 g/s to 21 g at 0.2 s, then held; samples irregular.
  // The 10 ms moving average rises at 200 g/s whenever its window lies in the ramp.
  // Tolerance 1e-9 g/s; measured 1.7e-13 g/s. The reported time is a window centre in the ramp.
  const std::vector<double> t = {0.0, 0.05, 0.1, 0.1031, 0.117, 0.15, 0.1502, 0.19, 0.2, 0.21, 0.4};
  std::vector<double> g;
  for (const double tk : t) g.push_back(tk <= 0.1 ? 1.0 : (tk >= 0.2 ? 21.0 : 1.0 + 200.0 * (tk - 0.1)));
  const auto onset = peak_onset_rate(t, g, 0.010);
  std::printf("ramp onset %.15g g/s at %.6f s\n", onset.value, onset.t_s);
  EXPECT_NEAR(onset.value, 200.0, 1e-9);
  EXPECT_GE(onset.t_s, 0.105 - 1e-12);
  EXPECT_LE(onset.t_s, 0.195 + 1e-12);
}

TEST(ForceOnset, LineSnatchStepIsReportedAsStepOverWindow) {
  // A step of 20 g (the line snatch at deployment) shows as 20 g / W whatever the sampling:
  // as a repeated time, as a grid row followed by an event row 0.3 ms later, and on a 5 ms grid
  // where window ends fall on samples only up to rounding. Tolerance 1e-9 g/s; measured 0 in all three.
  const double window_s = 0.010;
  {
    const std::vector<double> t = {0.0, 0.087, 0.087, 0.3};
    const std::vector<double> g = {1.0, 1.0, 21.0, 21.0};
    EXPECT_NEAR(peak_onset_rate(t, g, window_s).value, 2000.0, 1e-9);
    EXPECT_NEAR(peak_onset_rate(t, g, 0.020).value, 1000.0, 1e-9);
  }
  {
    const std::vector<double> t = {0.0, 0.085, 0.0853, 0.09, 0.3};
    const std::vector<double> g = {1.0, 1.0, 21.0, 21.0, 21.0};
    EXPECT_NEAR(peak_onset_rate(t, g, window_s).value, 2000.0, 1e-9);
  }
  {
    std::vector<double> t, g;
    for (int k = 0; k <= 80; ++k) {
      const double tk = 0.005 * k;
      t.push_back(tk);
      g.push_back(k < 20 ? 1.0 : 21.0);
      if (k == 19) {
        t.push_back(0.005 * 20);
        g.push_back(1.0);
      }  // left value at the step time
    }
    const auto onset = peak_onset_rate(t, g, window_s);
    std::printf("grid snatch onset %.15g g/s at %.6f s\n", onset.value, onset.t_s);
    EXPECT_NEAR(onset.value, 2000.0, 1e-9);
  }
  // Through judge_forces with its default window.
  const ForceResult r = judge_forces(make_track({0.0, 0.087, 0.087, 0.3}, {1.0, 1.0, 21.0, 21.0}));
  EXPECT_EQ(r.onset_window_s, 0.010);
  EXPECT_NEAR(r.onset[0].value, 2000.0, 1e-9);
  EXPECT_GE(r.onset[0].t_s, 0.087 - 0.005 - 1e-12);
  EXPECT_LE(r.onset[0].t_s, 0.087 + 0.005 + 1e-12);
}

TEST(ForceOnset, FallsCountLikeRisesAndShortTracks) {
  // Rises and falls alike (docs/model.md §10): a fall of 9 g over 0.5 s reads 18 g/s, a falling step
  // of 20 g reads 20 g / W. A track shorter than the window uses its whole span (10 g over 4 ms
  // = 2500 g/s). Tolerance 1e-9 g/s, measured 0.
  EXPECT_NEAR(peak_onset_rate(std::vector<double>{0.0, 0.5}, std::vector<double>{10.0, 1.0}, 0.01).value, 18.0, 1e-9);
  EXPECT_NEAR(
      peak_onset_rate(std::vector<double>{0.0, 0.2, 0.2, 0.4}, std::vector<double>{21.0, 21.0, 1.0, 1.0}, 0.01).value,
      2000.0, 1e-9);
  EXPECT_NEAR(peak_onset_rate(std::vector<double>{0.0, 0.004}, std::vector<double>{0.0, 10.0}, 0.01).value, 2500.0,
              1e-9);
  EXPECT_EQ(peak_onset_rate(std::vector<double>{0.2}, std::vector<double>{3.0}, 0.01).value, 0.0);
}

/// The onset scan as it was first written: a binary search for every window end. The product
/// walks its lookups forward instead; the answer must be the same bits.
tres::judge::Peak onset_by_binary_search(std::span<const double> t, std::span<const double> g, double w) {
  const auto value = [&](double tau, bool right) {
    const auto it = right ? std::upper_bound(t.begin(), t.end(), tau) : std::lower_bound(t.begin(), t.end(), tau);
    if (it == t.begin()) return g.front();
    if (it == t.end()) return g.back();
    const auto i = static_cast<std::size_t>(it - t.begin());
    const double f = (tau - t[i - 1]) / (t[i] - t[i - 1]);
    return g[i - 1] + f * (g[i] - g[i - 1]);
  };
  const double a_min = t.front();
  const double a_max = t.back() - w;
  tres::judge::Peak best{0.0, t.front()};
  const auto consider = [&](double a, double b) {
    if (a < a_min || a > a_max) return;
    const double rate =
        std::max(std::abs(value(b, true) - value(a, true)), std::abs(value(b, false) - value(a, false))) / w;
    if (rate > best.value) best = {rate, 0.5 * (a + b)};
  };
  for (const double ti : t) {
    consider(ti, ti + w);
    consider(ti - w, ti);
  }
  consider(a_max, t.back());
  return best;
}

TEST(ForceOnset, ForwardLookupsEqualBinarySearchBitForBit) {
  // Irregular steps with repeated times (steps in g) and windows shorter and longer than the
  // steps: value and time identical (EXPECT_EQ on doubles), 200 random tracks.
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> step(0.0005, 0.02), value(-30.0, 30.0), coin(0.0, 1.0);
  for (int track = 0; track < 200; ++track) {
    std::vector<double> t{0.0}, g{value(rng)};
    for (int i = 1; i < 300; ++i) {
      t.push_back(coin(rng) < 0.05 ? t.back() : t.back() + step(rng));
      g.push_back(value(rng));
    }
    for (const double w : {0.001, 0.01, 0.05}) {
      const auto expected = onset_by_binary_search(t, g, w);
      const auto got = peak_onset_rate(t, g, w);
      ASSERT_EQ(got.value, expected.value) << "track " << track << ", window " << w;
      ASSERT_EQ(got.t_s, expected.t_s) << "track " << track << ", window " << w;
    }
  }
}

TEST(ForceJudge, DriFlagAndEmptyTrack) {
  // A 15 g step overshoots to 15 × 1.4857 = 22.3 > 18: flagged. Empty track: all zero.
  const ForceResult r = judge_forces(make_track({0.0, 0.05, 0.05, 0.6}, {1.0, 1.0, 15.0, 15.0}));
  EXPECT_TRUE(r.dri_above_18);
  EXPECT_GT(r.dri, 18.0);
  const ForceResult calm = judge_forces(make_track({0.0, 1.0}, {1.0, 1.0}));
  EXPECT_FALSE(calm.dri_above_18);
  EXPECT_NEAR(calm.dri, 1.0, 1e-12);
  const ForceResult empty = judge_forces(Track{});
  EXPECT_EQ(empty.dri, 0.0);
  EXPECT_EQ(empty.gees.value, 0.0);
}

}  // namespace
