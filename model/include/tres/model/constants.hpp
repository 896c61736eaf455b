#pragma once
// The constants of docs/model.md §1 that every module needs. Units inside tres: ft, slug, lbf, s,
// rad.
#include <numbers>

namespace tres::model {
inline constexpr double kG0_ft_s2 = 32.174;  ///< standard gravity g0 (weights: W / g0 = mass)
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;  ///< the one conversion factor (x * kDegToRad, never x * pi / 180)
inline constexpr double kRadToDeg = 180.0 / kPi;
}  // namespace tres::model
