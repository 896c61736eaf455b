#include "tres/sim/atmosphere.hpp"

#include <array>
#include <cmath>
#include <cstddef>

#include "tres/sim/constants.hpp"

namespace tres::sim {
namespace {
// US 1976 constants, in its own SI units; converted to slug/ft^3 only at the end.
constexpr double kG0 = 9.80665;             // m/s^2
constexpr double kM0 = 28.9644;             // kg/kmol
constexpr double kRstar = 8314.32;          // J/(kmol K)
constexpr double kT0 = 288.15;              // K
constexpr double kP0 = 101325.0;            // Pa
constexpr double kLapse = -0.0065;          // K/m, 0 to 11 km
constexpr double kH1 = 11000.0;             // m, tropopause
constexpr double kT1 = kT0 + kLapse * kH1;  // 216.65 K
constexpr double kSlugFt3_per_KgM3 = 0.3048 * 0.3048 * 0.3048 / kKg_per_slug;

double geopotential_m(double z_ft) noexcept { return geopotential_ft(z_ft) / kFtPerM; }

// Pressure at the tropopause, from the troposphere formula.
double p1() noexcept { return kP0 * std::pow(kT1 / kT0, -kG0 * kM0 / (kRstar * kLapse)); }
}  // namespace

double geopotential_ft(double z_ft) noexcept { return kEarthRadiusUS1976_ft * z_ft / (kEarthRadiusUS1976_ft + z_ft); }

double air_temperature_K(double z_ft) noexcept {
  const double h = geopotential_m(z_ft);
  return h < kH1 ? kT0 + kLapse * h : kT1;
}

double air_pressure_Pa(double z_ft) noexcept {
  const double h = geopotential_m(z_ft);
  if (h < kH1) return kP0 * std::pow((kT0 + kLapse * h) / kT0, -kG0 * kM0 / (kRstar * kLapse));
  static const double p_tropopause = p1();
  return p_tropopause * std::exp(-kG0 * kM0 * (h - kH1) / (kRstar * kT1));
}

namespace {
// rho = rho0 theta^(n - 1) in the troposphere (theta = T / T0, n = -g0 M0 / (R* L)): the same
// formulas as pressure / temperature with the constants folded.
constexpr double kN = -kG0 * kM0 / (kRstar * kLapse);
constexpr double kRho0 = kP0 * kM0 / (kRstar * kT0) * kSlugFt3_per_KgM3;
constexpr double kLapsePerFt = kLapse / kT0 / kFtPerM;  // d theta / dH
constexpr double kH1_ft = kH1 * kFtPerM;
constexpr double kStratK_per_ft = kG0 * kM0 / (kRstar * kT1) / kFtPerM;

}  // namespace

double air_density_exact_slug_ft3(double z_ft) noexcept {
  const double rho_kg_m3 = air_pressure_Pa(z_ft) * kM0 / (kRstar * air_temperature_K(z_ft));
  return rho_kg_m3 * kSlugFt3_per_KgM3;
}

// The troposphere's rho0 theta^(n - 1) from a table and a short series, because the model
// asks for three densities in every derivative evaluation and glibc's pow was a sixth of a
// whole run (docs/performance.md, "Simulation"). Nodes every kNodeStep_ft of geopotential
// altitude hold rho_j = rho0 theta_j^(n - 1); between them theta / theta_j = 1 + e with
// |e| <= 1/2 kNodeStep_ft |dtheta/dH| / theta_j < 3e-4, and (1 + e)^a is its binomial series
// to e^5: the first term left out is below 1e-20 relative, so the result differs from pow's
// by rounding alone (a few 1e-16; tests/sim/test_geometry.cpp checks it against pow).
namespace {
constexpr double kNodeStep_ft = 64.0;
constexpr double kTableBottom_ft = -8192.0;  // below the Dead Sea; lower altitudes use pow
constexpr int kNodes = static_cast<int>((kH1_ft - kTableBottom_ft) / kNodeStep_ft) + 2;

struct DensityNode {
  double rho;         // rho0 theta_j^(n - 1)
  double dtheta_rel;  // (d theta / dH) / theta_j, per ft
};

const std::array<DensityNode, kNodes>& density_nodes() {
  static const std::array<DensityNode, kNodes> nodes = [] {
    std::array<DensityNode, kNodes> t{};
    for (int j = 0; j < kNodes; ++j) {
      const double theta = 1.0 + kLapsePerFt * (kTableBottom_ft + j * kNodeStep_ft);
      t[static_cast<std::size_t>(j)] = {kRho0 * std::pow(theta, kN - 1.0), kLapsePerFt / theta};
    }
    return t;
  }();
  return nodes;
}

double troposphere_density_pow(double H_ft) noexcept { return kRho0 * std::pow(1.0 + kLapsePerFt * H_ft, kN - 1.0); }
}  // namespace

double air_density_slug_ft3(double z_ft) noexcept {
  const double H_ft = geopotential_ft(z_ft);
  if (H_ft < kH1_ft) {
    if (!(H_ft >= kTableBottom_ft)) return troposphere_density_pow(H_ft);
    const double x = (H_ft - kTableBottom_ft) / kNodeStep_ft;
    const int j = static_cast<int>(x + 0.5);  // nearest node
    const DensityNode& node = density_nodes()[static_cast<std::size_t>(j)];
    const double e = node.dtheta_rel * (H_ft - (kTableBottom_ft + j * kNodeStep_ft));
    constexpr double a = kN - 1.0;
    // (1 + e)^a = 1 + a e (1 + (a-1)/2 e (1 + (a-2)/3 e (1 + (a-3)/4 e (1 + (a-4)/5 e))))
    constexpr double c2 = (a - 1.0) / 2.0, c3 = (a - 2.0) / 3.0, c4 = (a - 3.0) / 4.0, c5 = (a - 4.0) / 5.0;
    return node.rho * (1.0 + a * e * (1.0 + c2 * e * (1.0 + c3 * e * (1.0 + c4 * e * (1.0 + c5 * e)))));
  }
  static const double rho1 = p1() * kM0 / (kRstar * kT1) * kSlugFt3_per_KgM3;
  return rho1 * std::exp(-kStratK_per_ft * (H_ft - kH1_ft));
}

double air_density_pow_slug_ft3(double z_ft) noexcept {
  const double H_ft = geopotential_ft(z_ft);
  if (H_ft < kH1_ft) return troposphere_density_pow(H_ft);
  return air_density_slug_ft3(z_ft);
}

}  // namespace tres::sim
