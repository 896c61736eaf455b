// The exposed fraction of the crewman on the rail (docs/model.md §6.1): the length of his
// feet-to-head segment above the structure height HTSTR, measured along his body, over
// HMH + HMF. Points computed by hand.
//
// A body point at distance lambda from the CG along m2 (lambda in [-HMF, HMH]) is at height
// (s + lambda) cos GAMM above the seated CG, so the exposed part is lambda > c - s with
// c = HTSTR / cos GAMM, and the fraction is clamp(HMH - max(-HMF, c - s), 0, L) / L, L = 6 ft.
#include <gtest/gtest.h>

#include <cmath>

#include "integrate.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/crewman.hpp"

namespace tres::verification {
namespace {

// Tolerance 1e-14 on every hand value (pure arithmetic); measured 0.
constexpr double kTol = 1e-14;

TEST(ExposedFraction, DefaultGeometryAtHandComputedPoints) {
  const sim::Parameters p;                                // HTSTR 0.5, GAMM 7 deg, HMH 2.5, HMF 3.5
  const double c = 0.5 / std::cos(7.0 * sim::kDegToRad);  // 0.50375 ft of travel to lift a point 0.5 ft
  // Seated: the head is above the structure, the rest is inside: (2.5 - 0.50375) / 6 = 0.33271.
  EXPECT_NEAR(sim::exposed_fraction(p, 0.0), (2.5 - c) / 6.0, kTol);
  EXPECT_NEAR(sim::exposed_fraction(p, 0.0), 0.332707, 1e-6);
  // Halfway: s = 2 ft, (2.5 - (c - 2)) / 6 = 0.66604.
  EXPECT_NEAR(sim::exposed_fraction(p, 2.0), (4.5 - c) / 6.0, kTol);
  // The fraction grows linearly at 1/L per foot of travel while both ends are on either side.
  EXPECT_NEAR(sim::exposed_fraction(p, 1.0) - sim::exposed_fraction(p, 0.5), 0.5 / 6.0, kTol);
  // At emergence (s = HMF + c = 4.00375 ft, the feet at the structure) it is exactly 1, and stays 1.
  const double s_emerge = sim::emergence_travel_ft(p);
  EXPECT_NEAR(s_emerge, 3.5 + c, kTol);
  EXPECT_NEAR(sim::exposed_fraction(p, s_emerge), 1.0, kTol);
  EXPECT_NEAR(sim::exposed_fraction(p, s_emerge - 0.06), 1.0 - 0.01, kTol);
  EXPECT_EQ(sim::exposed_fraction(p, s_emerge + 0.5), 1.0);
  EXPECT_EQ(sim::exposed_fraction(p, 50.0), 1.0);
  measured("exposed fraction, default geometry, worst error",
           std::max({std::abs(sim::exposed_fraction(p, 0.0) - (2.5 - c) / 6.0),
                     std::abs(sim::exposed_fraction(p, 2.0) - (4.5 - c) / 6.0),
                     std::abs(sim::exposed_fraction(p, s_emerge) - 1.0)}));
}

TEST(ExposedFraction, ZeroWhileTheHeadIsBelowTheStructure) {
  // A tall structure, HTSTR = 3 ft, vertical rail: c = 3 ft, the head (2.5 ft above the CG) is
  // 0.5 ft below the top when seated. Fraction 0 up to s = 0.5, then (s - 0.5) / 6, 1 from s = 6.5.
  sim::Parameters p;
  p.HTSTR = 3.0;
  p.GAMM = 0.0;
  EXPECT_EQ(sim::exposed_fraction(p, 0.0), 0.0);
  EXPECT_EQ(sim::exposed_fraction(p, 0.3), 0.0);
  EXPECT_NEAR(sim::exposed_fraction(p, 0.5), 0.0, kTol);
  EXPECT_NEAR(sim::exposed_fraction(p, 1.7), 1.2 / 6.0, kTol);
  EXPECT_NEAR(sim::exposed_fraction(p, 3.5), 0.5, kTol);
  EXPECT_NEAR(sim::emergence_travel_ft(p), 6.5, kTol);
  EXPECT_NEAR(sim::exposed_fraction(p, 6.5), 1.0, kTol);
  EXPECT_EQ(sim::exposed_fraction(p, 7.0), 1.0);
  // Measured along the body, not as a vertical extent: with the rail tilted 30 deg the same
  // 0.5 ft of vertical travel exposes 0.5 / cos 30 = 0.57735 ft of body.
  sim::Parameters tilted = p;
  tilted.GAMM = 30.0 * sim::kDegToRad;
  const double c30 = 3.0 / std::cos(30.0 * sim::kDegToRad);  // 3.4641 ft
  EXPECT_EQ(sim::exposed_fraction(tilted, c30 - 2.5 - 0.01), 0.0);
  EXPECT_NEAR(sim::exposed_fraction(tilted, c30 - 2.5 + 0.5 / std::cos(30.0 * sim::kDegToRad)),
              0.5 / std::cos(30.0 * sim::kDegToRad) / 6.0, kTol);
  EXPECT_NEAR(sim::exposed_fraction(tilted, sim::emergence_travel_ft(tilted)), 1.0, kTol);
}

}  // namespace
}  // namespace tres::verification
