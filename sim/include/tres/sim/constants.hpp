#pragma once
// Units inside tres::sim: ft, slug, lbf, s, rad (docs/model.md §1). Degrees and named units exist
// only at the edges (units.hpp converts them on reading, the writers on output).
#include "tres/model/constants.hpp"

namespace tres::sim {
using model::kDegToRad;
using model::kG0_ft_s2;  ///< g of docs/model.md §1 (weights: W / g = mass), stated in tres/model/constants.hpp
using model::kPi;
using model::kRadToDeg;
inline constexpr double kFtPerM = 1.0 / 0.3048;                     ///< exact by definition of the foot
inline constexpr double kKg_per_slug = 14.59390294;                 ///< 1 slug = 1 lbf s^2 / ft
inline constexpr double kFtPerS_per_kt = 1852.0 / 0.3048 / 3600.0;  ///< 1 knot = 1 nmi/h
}  // namespace tres::sim
