// NASA TM-2015-218675 atmospheric check cases (tests/data/nesc/README.md), run through the
// code the crewman uses: free_body_rate + Dopri5 for the propagation and air_density_slug_ft3
// for the air, with each case's own forces, moments and gravity plugged in.
//
// The tools model a rotating ellipsoidal earth; here the earth is flat and non-rotating (E:
// north, up, east) with the case's local effective gravity (gravity less the centrifugal term)
// at the drop point, 31.9951 ft/s^2 at 30,000 ft on the equator, falling off with the inverse
// square of the distance from the earth's centre:
//     g(h) = 31.9951 ((R + 30,000 ft) / (R + h))^2,  R = 20,925,646 ft.
// That is the reading of the README that reproduces the tools. Measured on cases 1 and 6
// (altitude / vertical-speed errors over 30 s), against the alternatives:
//     this model                                          5.3e-4 ft / 3.5e-5 ft/s   1.4e-3 ft / 6.7e-5 ft/s
//     31.9951 (R / (R + h))^2 (scaled from the surface)     41 ft / 2.7 ft/s           37 ft / 2.2 ft/s
//     constant 31.9951                                     3.3 ft / 0.44 ft/s          3.0 ft / 0.37 ft/s
//     localGravity column ((R+h0)/(R+h))^2 - w_earth^2 r   0.019 ft / 2.5e-3 ft/s     0.016 ft / 2.0e-3 ft/s
// (the last drops the tools' J2 term's share of the variation with height).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "csv.hpp"
#include "integrate.hpp"
#include "tres/sim/atmosphere.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/free_body.hpp"

namespace tres::verification {
namespace {

using sim::Vec3;

constexpr double kR_ft = 20925646.0;  // equatorial radius (README)
constexpr double kDropAltitude_ft = 30000.0;
constexpr double kGeff0_ft_s2 = 31.9951;  // effective gravity at the drop point (README)
constexpr double kDeg = sim::kRadToDeg;

double effective_gravity_ft_s2(double h_ft) {
  const double k = (kR_ft + kDropAltitude_ft) / (kR_ft + h_ft);
  return kGeff0_ft_s2 * k * k;
}

// NED body axes at zero Euler angles in E (north, up, east): x north, y east, z down.
sim::Quat ned_body_at_zero_euler() {
  sim::Mat3 R_EB;
  R_EB.col(0) = Vec3(1.0, 0.0, 0.0);
  R_EB.col(1) = Vec3(0.0, 0.0, 1.0);
  R_EB.col(2) = Vec3(0.0, -1.0, 0.0);
  return sim::Quat(R_EB);
}

using WrenchFn = std::function<sim::Wrench(const sim::BodyView&)>;

// Propagates one body through the rows of `ref` (10 Hz), calling `check(row, x)` at each.
template <class Check>
void propagate(const CsvTable& ref, sim::BodyVector x, double mass, const Vec3& J, const WrenchFn& wrench, double rtol,
               Check&& check) {
  const auto f = [&](double, const sim::BodyVector& y, sim::BodyVector& dy) {
    const sim::BodyView b = sim::view_body(y);
    dy = sim::free_body_rate(b, mass, J, wrench(b));
  };
  const std::vector<double>& time = ref["time"];
  double t = time[0];
  check(0, x);
  for (std::size_t i = 1; i < ref.rows(); ++i) {
    (void)drive<13>(f, t, x, time[i], {rtol, rtol});
    t = time[i];
    check(i, x);
  }
}

sim::Wrench gravity(const sim::BodyView& b, double mass) {
  sim::Wrench w;
  w.F_E = Vec3(0.0, -mass * effective_gravity_ft_s2(b.p_E.y()), 0.0);
  return w;
}

struct FallErrors {
  double altitude = 0.0, vertical_speed = 0.0;
};

FallErrors falling_sphere(const std::string& file, double CD_S_ft2) {
  const CsvTable ref(nesc_file(file));
  const double mass = 1.0;  // slug (the case's sphere; case 1 has no drag, so mass drops out)
  const sim::BodyVector x0 =
      sim::pack_body(Vec3(0.0, ref["altitudeMsl_ft"][0], 0.0), Vec3::Zero(), sim::Quat::Identity(), Vec3::Zero());
  const WrenchFn wrench = [&](const sim::BodyView& b) {
    sim::Wrench w = gravity(b, mass);
    // Drag -1/2 rho |v| v CD S on the air-relative velocity (still air on the flat earth).
    w.F_E -= 0.5 * sim::air_density_slug_ft3(b.p_E.y()) * CD_S_ft2 * b.v_E.norm() * b.v_E;
    return w;
  };
  FallErrors e;
  propagate(ref, x0, mass, Vec3::Ones(), wrench, 1e-12, [&](std::size_t i, const sim::BodyVector& x) {
    e.altitude = std::max(e.altitude, std::abs(x(1) - ref["altitudeMsl_ft"][i]));
    e.vertical_speed = std::max(e.vertical_speed, std::abs(-x(4) - ref["feVelocity_ft_s_Z"][i]));  // NED z is down
  });
  return e;
}

TEST(NescCheckCases, Atmos01DraglessSphereVsTool01) {
  // Falls 14,400 ft in 30 s. Tolerances 2e-3 ft and 1e-4 ft/s; measured 5.3e-4 ft, 3.5e-5 ft/s.
  const FallErrors e = falling_sphere("Atmos_01_sim_01.csv", 0.0);
  EXPECT_LT(e.altitude, 2e-3);
  EXPECT_LT(e.vertical_speed, 1e-4);
  measured("Atmos_01 altitude vs tool 01, ft", e.altitude);
  measured("Atmos_01 vertical speed vs tool 01, ft/s", e.vertical_speed);
}

TEST(NescCheckCases, Atmos06SphereWithDragVsTool04) {
  // m = 1 slug, S = 0.1963495 ft^2, CD = 0.1, from 30,000 ft; falls 13,700 ft in 30 s.
  // Tolerances 2e-3 ft and 1e-4 ft/s (the README's "about 0.001 ft and 1e-4 ft/s");
  // measured 1.4e-3 ft, 6.7e-5 ft/s.
  const FallErrors e = falling_sphere("Atmos_06_sim_04.csv", 0.1 * 0.1963495);
  EXPECT_LT(e.altitude, 2e-3);
  EXPECT_LT(e.vertical_speed, 1e-4);
  measured("Atmos_06 altitude vs tool 04, ft", e.altitude);
  measured("Atmos_06 vertical speed vs tool 04, ft/s", e.vertical_speed);
}

// The brick (README): mass and principal moments, no products of inertia.
constexpr double kBrickMass_slug = 0.155404754;
const Vec3 kBrickJ(0.00189422, 0.006211019, 0.007194665);

Vec3 body_rates_deg_s(const CsvTable& ref, std::size_t i) {
  return {ref["bodyAngularRateWrtEi_deg_s_Roll"][i], ref["bodyAngularRateWrtEi_deg_s_Pitch"][i],
          ref["bodyAngularRateWrtEi_deg_s_Yaw"][i]};
}

double brick_rate_error(const std::string& file, const WrenchFn& wrench, const Vec3& w0_deg_s, double rtol) {
  const CsvTable ref(nesc_file(file));
  const sim::BodyVector x0 =
      sim::pack_body(Vec3(0.0, ref["altitudeMsl_ft"][0], 0.0), Vec3::Zero(), ned_body_at_zero_euler(), w0_deg_s / kDeg);
  double err = 0.0;
  propagate(ref, x0, kBrickMass_slug, kBrickJ, wrench, rtol, [&](std::size_t i, const sim::BodyVector& x) {
    err = std::max(err, (x.segment<3>(10) * kDeg - body_rates_deg_s(ref, i)).cwiseAbs().maxCoeff());
  });
  return err;
}

TEST(NescCheckCases, Atmos02TorqueFreeBrickBodyRates) {
  // p, q, r(0) = 10, 20, 30 deg/s; no moment (the fall does not touch the rates). Body rates
  // depend on the inertia alone, so tools 01 and 04 are references to round-off (not tool 02:
  // README). Tolerance 1e-9 deg/s over 30 s; measured 3.4e-10 (tool 01) and 3.2e-10 (tool 04).
  const WrenchFn wrench = [](const sim::BodyView& b) { return gravity(b, kBrickMass_slug); };
  for (const char* file : {"Atmos_02_sim_01.csv", "Atmos_02_sim_04.csv"}) {
    const double err = brick_rate_error(file, wrench, Vec3(10.0, 20.0, 30.0), 1e-13);
    EXPECT_LT(err, 1e-9) << file;
    measured(file, err);
  }
}

TEST(NescCheckCases, Atmos03DampedBrickThroughTheAtmosphereBodyRates) {
  // Rate damping (brick_aero.dml): L, M, N = -1/4 rho V S b^2 p, -1/4 rho V S c^2 q,
  // -1/4 rho V S b^2 r with S = 0.22222 ft^2, b = 0.33333 ft, c = 0.66667 ft, V the airspeed,
  // at least 0.5 ft/s; rho from air_density_slug_ft3 at the brick's altitude. No aerodynamic
  // force (the case's aero_bodyForce columns are zero). Initial state from the first row.
  // Tolerance 1e-3 deg/s over 30 s (the README's "about 3e-4"); measured 3.0e-4 deg/s (the
  // tools' damping sees the rates relative to the rotating air, 0.004 deg/s off these).
  const CsvTable ref(nesc_file("Atmos_03_sim_04.csv"));
  constexpr double S = 0.22222, b = 0.33333, c = 0.66667;
  const WrenchFn wrench = [&](const sim::BodyView& body) {
    sim::Wrench w = gravity(body, kBrickMass_slug);
    const double V = std::max(body.v_E.norm(), 0.5);
    const double k = -0.25 * sim::air_density_slug_ft3(body.p_E.y()) * V * S;
    w.M_B = k * Vec3(b * b * body.w_B.x(), c * c * body.w_B.y(), b * b * body.w_B.z());
    return w;
  };
  const double err = brick_rate_error("Atmos_03_sim_04.csv", wrench, body_rates_deg_s(ref, 0), 1e-12);
  EXPECT_LT(err, 1e-3);
  measured("Atmos_03 body rates vs tool 04, deg/s", err);
}

TEST(NescCheckCases, AtmosphereDensityAlongTheFallVsTool04) {
  // Tool 04 implements US 1976 (README): its airDensity column at its own altitudes, every row
  // of cases 3 and 6 (30,000 ft down to 15,600 ft). Tolerance 1e-6 relative; measured 4.0e-7.
  double worst = 0.0;
  for (const char* file : {"Atmos_03_sim_04.csv", "Atmos_06_sim_04.csv"}) {
    const CsvTable ref(nesc_file(file));
    for (std::size_t i = 0; i < ref.rows(); ++i) {
      const double expected = ref["airDensity_slug_ft3"][i];
      const double rel = std::abs(sim::air_density_slug_ft3(ref["altitudeMsl_ft"][i]) / expected - 1.0);
      worst = std::max(worst, rel);
    }
  }
  EXPECT_LT(worst, 1e-6);
  measured("air density vs tool 04 along the fall, relative", worst);
}

TEST(NescCheckCases, AtmosphereDensityVsUS1976Tables) {
  // U.S. Standard Atmosphere 1976, density at geometric altitude (kg/m^3, as the tables print
  // them, to 5 significant digits), so the tolerance on each is half a unit of its 5th digit
  // (at most 5e-5 relative); measured: the worst is 0.99 of that half unit (the formula's
  // 1.111659 printed as 1.1117 at 1 km), 4.6e-5 relative (1.006553 as 1.0066 at 2 km). The sea-level value of docs/model.md §9, 0.0023769
  // slug/ft^3 (5 digits), to the same rule.
  struct Point {
    double z_m, rho_kg_m3;
  };
  constexpr Point kTable[] = {{0.0, 1.2250},      {1000.0, 1.1117},   {2000.0, 1.0066},   {3000.0, 0.90925},
                              {5000.0, 0.73643},  {8000.0, 0.52579},  {10000.0, 0.41351}, {11000.0, 0.36480},
                              {15000.0, 0.19476}, {20000.0, 0.088910}};
  constexpr double kSlugFt3_per_KgM3 = 0.3048 * 0.3048 * 0.3048 / sim::kKg_per_slug;
  const auto half_unit_of_5th_digit = [](double v) { return 0.5e-4 * std::pow(10.0, std::floor(std::log10(v))); };
  double worst = 0.0, worst_rel = 0.0;
  for (const Point& pt : kTable) {
    const double got_kg_m3 = sim::air_density_slug_ft3(pt.z_m * sim::kFtPerM) / kSlugFt3_per_KgM3;
    const double units = std::abs(got_kg_m3 - pt.rho_kg_m3) / half_unit_of_5th_digit(pt.rho_kg_m3);
    EXPECT_LE(units, 1.0) << pt.z_m << " m";
    worst = std::max(worst, units);
    worst_rel = std::max(worst_rel, std::abs(got_kg_m3 / pt.rho_kg_m3 - 1.0));
  }
  measured("air density vs US 1976 table values, in half units of the 5th digit", worst);
  measured("air density vs US 1976 table values, relative", worst_rel);
  EXPECT_LE(std::abs(sim::air_density_slug_ft3(0.0) - 0.0023769), half_unit_of_5th_digit(0.0023769));
  // The layer boundary, 11 km geopotential: continuous to round-off.
  const double z_tropopause_ft =
      11000.0 * sim::kFtPerM * sim::kEarthRadiusUS1976_ft / (sim::kEarthRadiusUS1976_ft - 11000.0 * sim::kFtPerM);
  EXPECT_NEAR(sim::geopotential_ft(z_tropopause_ft), 11000.0 * sim::kFtPerM, 1e-8);
  EXPECT_NEAR(sim::air_density_slug_ft3(z_tropopause_ft * (1.0 + 1e-12)) /
                  sim::air_density_slug_ft3(z_tropopause_ft * (1.0 - 1e-12)),
              1.0, 1e-10);
}

}  // namespace
}  // namespace tres::verification
