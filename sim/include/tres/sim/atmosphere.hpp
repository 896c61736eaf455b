#pragma once
// US Standard Atmosphere 1976 below 65,617 ft (20 km geopotential): the troposphere and the
// isothermal lower stratosphere (docs/model.md §9).

namespace tres::sim {
inline constexpr double kAtmosphereTop_ft = 65617.0;
inline constexpr double kEarthRadiusUS1976_ft = 20855531.0;  ///< r0 of the geopotential conversion

/// Air density at geometric altitude z above sea level, slug/ft^3. Altitudes below 0 use the
/// troposphere formula extended downward; above the top, the stratosphere layer's.
[[nodiscard]] double air_density_slug_ft3(double z_ft) noexcept;
/// The same with the troposphere's power taken by std::pow, for tests of the tabulated one above.
[[nodiscard]] double air_density_pow_slug_ft3(double z_ft) noexcept;
/// The same from the textbook formulas P M0 / (R* T), for tests of the folded one above.
[[nodiscard]] double air_density_exact_slug_ft3(double z_ft) noexcept;
/// Geopotential altitude H = r0 z / (r0 + z), ft.
[[nodiscard]] double geopotential_ft(double z_ft) noexcept;
/// Temperature, K, and pressure, Pa, for the check cases.
[[nodiscard]] double air_temperature_K(double z_ft) noexcept;
[[nodiscard]] double air_pressure_Pa(double z_ft) noexcept;
}  // namespace tres::sim
