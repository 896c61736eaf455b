// Launch, rail and exposure geometry (docs/model.md §4, §6.1), rotations (§2), atmosphere (§9).
#include <gtest/gtest.h>

#include <cmath>

#include "tres/sim/atmosphere.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/crewman.hpp"
#include "tres/sim/parameters.hpp"
#include "tres/sim/rocket.hpp"
#include "tres/sim/rotation.hpp"

using namespace tres::sim;

TEST(Rotation, ForwardAxisMatchesModelFormula) {
  const double psi = 0.3, theta = -0.4, phi = 1.1;
  const Mat3 R = R_EA_from_angles(psi, theta, phi);
  const Vec3 fwd(std::cos(theta) * std::cos(psi), std::sin(theta), std::cos(theta) * std::sin(psi));
  EXPECT_LT((R.col(0) - fwd).norm(), 1e-15);                        // docs/model.md §2 closed form
  EXPECT_LT((R * R.transpose() - Mat3::Identity()).norm(), 1e-15);  // orthonormal
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
}

TEST(Rotation, PositiveBankPutsTheRightWingDown) {
  const Mat3 R = R_EA_from_angles(0.0, 0.0, 30.0 * kDegToRad);
  EXPECT_LT(R.col(2).y(), 0.0);  // right wing (A axis 3) below the horizon
}

TEST(Rotation, AnglesRoundTrip) {
  for (double psi : {-3.0, -1.0, 0.0, 0.5, 3.1})
    for (double theta : {-1.5, -0.3, 0.0, 0.7, 1.5})
      for (double phi : {-3.1, -1.0, 0.0, 2.0, 3.1}) {
        const AttitudeAngles a = angles_from_R_EA(R_EA_from_angles(psi, theta, phi));
        EXPECT_LT((R_EA_from_angles(a.heading_rad, a.pitch_rad, a.bank_rad) - R_EA_from_angles(psi, theta, phi)).norm(),
                  1e-12);
        EXPECT_NEAR(a.pitch_rad, theta, 1e-12);
      }
}

TEST(Rotation, WrapIsHalfOpen) {
  EXPECT_DOUBLE_EQ(wrap_pi(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_pi(-kPi), kPi);  // (-180, 180]
  EXPECT_NEAR(wrap_pi(3 * kPi / 2), -kPi / 2, 1e-15);
}

TEST(Launch, LauncherAxisAndRocketTriad) {
  const Parameters p;
  const Vec3 l = launcher_axis_A(p);
  EXPECT_NEAR(l.x(), std::cos(77 * kDegToRad), 1e-15);  // 13 deg ahead of vertical
  EXPECT_NEAR(l.y(), std::sin(77 * kDegToRad), 1e-15);
  const Mat3 R = R_AR_launch(p);
  EXPECT_LT((R.col(0) - l).norm(), 1e-15);
  EXPECT_LT((R.col(2) - Vec3(0, 0, 1)).norm(), 1e-15);  // r3 = right wing when THARB = 0
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
}

TEST(Rail, AxesAndEmergence) {
  const Parameters p;
  const Mat3 R = R_AM_seated(p);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  EXPECT_LT((R.col(1) - Vec3(-std::sin(p.GAMM), std::cos(p.GAMM), 0)).norm(), 1e-15);
  // HMF + HTSTR / cos GAMM = 3.5 + 0.5 / cos 7 deg = 4.003754... ft ("4.0 ft with the defaults")
  EXPECT_NEAR(emergence_travel_ft(p), 3.5 + 0.5 / std::cos(7 * kDegToRad), 1e-15);
  EXPECT_NEAR(emergence_travel_ft(p), 4.0038, 1e-4);
}

TEST(Rail, ExposedFractionAlongTheBody) {
  const Parameters p;
  const double c = std::cos(p.GAMM);
  // Seated: the head end above HTSTR is HMH - HTSTR / cos GAMM = 2.5 - 0.50375 ft of 6 ft.
  EXPECT_NEAR(exposed_fraction(p, 0.0), (2.5 - 0.5 / c) / 6.0, 1e-15);
  EXPECT_NEAR(exposed_fraction(p, 1.0), (2.5 - (0.5 / c - 1.0)) / 6.0, 1e-15);
  EXPECT_DOUBLE_EQ(exposed_fraction(p, emergence_travel_ft(p)), 1.0);  // feet at the rim: all of him
  EXPECT_DOUBLE_EQ(exposed_fraction(p, 10.0), 1.0);
  Parameters deep = p;
  deep.HTSTR = 3.0;  // the structure above his head: nothing exposed while seated
  EXPECT_DOUBLE_EQ(exposed_fraction(deep, 0.0), 0.0);
}

TEST(Rail, FrictionIsOnTheNormalPartOfTheEffectiveForce) {
  const Parameters p;
  const Vec3 u(0, 1, 0);
  const RailForces f = rail_forces(p, Vec3(30, 100, -40), u);
  EXPECT_DOUBLE_EQ(f.along_lbf, 100.0);
  EXPECT_NEAR(f.friction_lbf, 0.1 * 50.0, 1e-12);  // |(30, 0, -40)| = 50
}

TEST(Parameters, InitialTieDistanceAndTheTLCheck) {
  Parameters p;
  // Tie point: DR - XLR l; harness: XLM2 above the seated CG along the rail.
  const Vec3 tie = Vec3(-1.7, 2.6, 0) - 1.2 * launcher_axis_A(p);
  const Vec3 harness = 1.5 * Vec3(-std::sin(p.GAMM), std::cos(p.GAMM), 0);
  EXPECT_NEAR(initial_tie_distance_ft(p), (tie - harness).norm(), 1e-15);
  EXPECT_NEAR(initial_tie_distance_ft(p), 1.79, 0.02);  // "about 1.8 ft with the defaults"
  EXPECT_TRUE(check_consistency(p).empty());
  p.TL = 1.5;
  EXPECT_EQ(check_consistency(p).rfind("TL: ", 0), 0u);
  p = Parameters{};
  p.DWTR = 50.0;  // 25 lb of propellant from a 21 lb rocket
  EXPECT_EQ(check_consistency(p).rfind("DWTR: ", 0), 0u);
}

TEST(Parameters, TableHasEveryModelName) {
  for (const char* name : {"TL",           "DROPE",        "TKL",
                           "TVL",          "TBYO",         "TBYD",
                           "CROPE",        "WROPE",        "RL",
                           "XLR",          "WTR",          "DWTR",
                           "ACDR1",        "ACDR2",        "ACDR3",
                           "XJR1",         "XJR2",         "XJR3",
                           "TBR",          "TDB",          "TTB",
                           "TTD",          "LJTMAX",       "RELEASE_FRACTION",
                           "WTM",          "XJM1",         "XJM2",
                           "XJM3",         "ACDM1",        "ACDM2",
                           "ACDM3",        "HMH",          "HMF",
                           "HMA",          "XLM1",         "XLM2",
                           "GAMM",         "THARV",        "THARB",
                           "VRL",          "DR1",          "DR2",
                           "DR3",          "CFR1C",        "WRO",
                           "HTSTR",        "TMAX",         "BOX_MARGIN",
                           "CREW_RADIUS",  "CLEAR_MARGIN", "CHIMNEY_HEIGHT",
                           "SNATCH_WINDOW"})
    EXPECT_NE(find_parameter(name), nullptr) << name;
  EXPECT_EQ(parameter_table().size(), 52u);
}

TEST(Atmosphere, US1976SeaLevelAndLayers) {
  // Sea level: 1.2250 kg/m^3 = 0.0023769 slug/ft^3 (docs/model.md §9); tolerance 1e-6 relative.
  EXPECT_NEAR(air_density_slug_ft3(0.0) / 0.00237689, 1.0, 1e-6);
  // NASA check-case tool 04 (US 1976) at 30,000 ft: 8.90685451211e-4 slug/ft^3; tolerance
  // 1e-6 relative, measured 4.0e-7 (tests/verification compares the whole fall).
  EXPECT_NEAR(air_density_slug_ft3(30000.0) / 8.90685451211e-4, 1.0, 1e-6);
  // US 1976 table at 11 km geopotential: 0.36392 kg/m^3, printed to 5 figures (tolerance 5e-5).
  constexpr double kKgM3 = 515.378818;  // kg/m^3 per slug/ft^3
  auto geometric_ft = [](double H_m) {
    return H_m / 0.3048 * kEarthRadiusUS1976_ft / (kEarthRadiusUS1976_ft - H_m / 0.3048);
  };
  const double z11 = geometric_ft(11000.0);
  EXPECT_NEAR(air_density_slug_ft3(z11) * kKgM3 / 0.36392, 1.0, 5e-5);
  // Continuous across the tropopause (to rounding).
  EXPECT_NEAR(air_density_slug_ft3(z11 - 1e-6) / air_density_slug_ft3(z11 + 1e-6), 1.0, 1e-9);
}

TEST(Atmosphere, TabulatedTroposphereEqualsPowToRounding) {
  // The table-and-series density (sim/src/atmosphere.cpp) against std::pow at 200,001
  // altitudes from -10,000 ft (below the table: pow itself) to past the tropopause, through
  // every node and midpoint. pow's own result is off by up to about 5 ulp (its argument
  // 1 + kH is rounded and the exponent 4.26 multiplies that error), so the two may differ by
  // about 10 ulp: tolerance 2.5e-15 relative, measured 1.2e-15.
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double z = -10000.0 + 0.25 * i;
    const double tab = air_density_slug_ft3(z), ref = air_density_pow_slug_ft3(z);
    worst = std::max(worst, std::abs(tab / ref - 1.0));
  }
  for (int i = 0; i <= 100000; ++i) {  // and coarser up to 60,000 ft
    const double z = 0.6 * i;
    worst = std::max(worst, std::abs(air_density_slug_ft3(z) / air_density_pow_slug_ft3(z) - 1.0));
  }
  EXPECT_LE(worst, 2.5e-15);
  RecordProperty("worst_relative", std::to_string(worst));
}

TEST(Rocket, ThrustProfileAndRelease) {
  const Parameters p;
  const Burn b = burn_schedule(p, 0.1);
  EXPECT_DOUBLE_EQ(b.t_burnout_s, 0.6);
  EXPECT_DOUBLE_EQ(thrust_lbf(p, b, 0.05), 0.0);
  EXPECT_NEAR(thrust_lbf(p, b, 0.13), 2000.0 * (1 - std::exp(-1.0)), 1e-9);
  const double F_bo = 2000.0 * (1 - std::exp(-0.5 / 0.03));
  EXPECT_NEAR(thrust_lbf(p, b, 0.6), F_bo, 1e-9);  // continuous at burnout
  EXPECT_NEAR(thrust_lbf(p, b, 0.63), F_bo * std::exp(-1.0), 1e-9);
  EXPECT_NEAR(thrust_lbf(p, b, b.t_release_s), 0.01 * 2000.0, 1e-9);  // released at 1 % of LJTMAX
  EXPECT_NEAR(rocket_mass_slug(p, b, 0.35), (21.0 - 15.5 * 0.25) / 32.174, 1e-15);
  EXPECT_NEAR(rocket_mass_slug(p, b, 2.0), (21.0 - 15.5 * 0.5) / 32.174, 1e-15);
}

TEST(Atmosphere, FoldedDensityMatchesTheTextbookFormula) {
  // The folded formula against P M0 / (R* T): tolerance 1e-14 relative (a few ulps).
  double worst = 0.0;
  for (double z = -3000.0; z <= 65000.0; z += 7.3)
    worst = std::max(worst, std::abs(air_density_slug_ft3(z) / air_density_exact_slug_ft3(z) - 1.0));
  EXPECT_LT(worst, 1e-14) << "measured " << worst;
}
