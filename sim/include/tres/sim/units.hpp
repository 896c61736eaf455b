#pragma once
// Quantities with units at the input boundary (docs/model.md §9): "250 kt", "90 kg", "13 deg",
// "3.2 in", "2 g0", "lbf/(ft/s)", "slug ft^2". Parsed into tres's internal units
// (ft, slug, s, rad; lbf = slug ft/s^2) with a dimension check.
#include <optional>
#include <string>
#include <string_view>

namespace tres::sim {

/// Exponents of length, mass, time and angle. Force is {1, 1, -2, 0}.
struct Dimension {
  int L = 0, M = 0, T = 0, A = 0;
  friend bool operator==(const Dimension&, const Dimension&) = default;
};

namespace dim {
inline constexpr Dimension none{};
inline constexpr Dimension length{1, 0, 0, 0};
inline constexpr Dimension time{0, 0, 1, 0};
inline constexpr Dimension mass{0, 1, 0, 0};
inline constexpr Dimension angle{0, 0, 0, 1};
inline constexpr Dimension force{1, 1, -2, 0};
inline constexpr Dimension speed{1, 0, -1, 0};
inline constexpr Dimension acceleration{1, 0, -2, 0};
inline constexpr Dimension angular_rate{0, 0, -1, 1};
inline constexpr Dimension area{2, 0, 0, 0};
inline constexpr Dimension inertia{2, 1, 0, 0};
inline constexpr Dimension stiffness{0, 1, -2, 0};   ///< lbf/ft
inline constexpr Dimension damping{0, 1, -1, 0};     ///< lbf/(ft/s)
inline constexpr Dimension force_rate{1, 1, -3, 0};  ///< lbf/s (burn rate of weight)
}  // namespace dim

/// A parsed unit expression: multiply a number in it by `scale` to get internal units.
struct Unit {
  double scale = 1.0;
  Dimension dimension;
};

/// Parses a unit expression ("ft/s^2", "slug*ft^2", "lbf/(ft/s)", "kt"); nullopt if unknown.
[[nodiscard]] std::optional<Unit> parse_unit(std::string_view text);

/// Human-readable name of a dimension, for messages ("speed", "L^2 M").
[[nodiscard]] std::string dimension_name(const Dimension& d);

/// How a field's value is read: its dimension, the unit of a bare number, and whether a mass
/// may stand for a weight (converted with standard gravity, docs/model.md §9).
struct FieldUnit {
  Dimension dimension;
  std::string_view bare_unit;  ///< the unit of a bare number, e.g. "deg/s"
  bool weight = false;         ///< force field that also accepts mass (and mass/time) units
};

/// Reads text that is either a bare number (in field.bare_unit) or "NUMBER UNIT". Returns the
/// value in internal units; on failure returns nullopt and a message saying what is wrong and
/// what was expected.
[[nodiscard]] std::optional<double> parse_quantity(std::string_view text, const FieldUnit& field, std::string& error);

/// Scale of a field's bare unit (e.g. pi/180 for "deg"): internal = bare * scale.
[[nodiscard]] double bare_scale(const FieldUnit& field);

/// The inverse of parse_quantity for one unit: the number that, written as "NUMBER UNIT" (a bare
/// number when `unit_text` is empty), parse_quantity reads back as exactly `internal`, with the
/// fewest significant digits ("77" deg for THARV's default, not 77.00000000000001); when no
/// decimal reads back exactly, the quotient itself. nullopt when the unit does not fit the field.
[[nodiscard]] std::optional<double> number_in_unit(double internal, const FieldUnit& field, std::string_view unit_text);

}  // namespace tres::sim
