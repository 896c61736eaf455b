#pragma once
// Units inside tres::sim: ft, slug, lbf, s, rad (docs/model.md §1). Degrees and named units exist
// only at the edges (units.hpp converts them on reading, the writers on output).
#include <numbers>

namespace tres::sim {
inline constexpr double kG0_ft_s2 = 32.174;          ///< g of docs/model.md §1 (weights: W / g = mass)
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;
inline constexpr double kFtPerM = 1.0 / 0.3048;       ///< exact by definition of the foot
inline constexpr double kKg_per_slug = 14.59390294;   ///< 1 slug = 1 lbf s^2 / ft
inline constexpr double kFtPerS_per_kt = 1852.0 / 0.3048 / 3600.0;  ///< 1 knot = 1 nmi/h
}  // namespace tres::sim
