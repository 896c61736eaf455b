#include "tres/sim/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "tres/common/numfmt.hpp"
#include "tres/sim/constants.hpp"

namespace tres::sim {
namespace {

struct NamedUnit {
  std::string_view name;
  double scale;
  Dimension dimension;
};

constexpr double kSlugPerKg = 1.0 / kKg_per_slug;
constexpr double kLbfPerN = kSlugPerKg * kFtPerM;  // N = kg m/s^2

// Every name a user may write. "lb" is the pound-force: the model's weights are forces.
// "g" is the gram; for an acceleration field a lone "g" is read as standard gravity (g0).
constexpr std::array kUnits{
    NamedUnit{"ft", 1.0, dim::length},
    NamedUnit{"in", 1.0 / 12.0, dim::length},
    NamedUnit{"yd", 3.0, dim::length},
    NamedUnit{"mi", 5280.0, dim::length},
    NamedUnit{"nmi", 1852.0 * kFtPerM, dim::length},
    NamedUnit{"m", kFtPerM, dim::length},
    NamedUnit{"cm", 0.01 * kFtPerM, dim::length},
    NamedUnit{"mm", 0.001 * kFtPerM, dim::length},
    NamedUnit{"km", 1000.0 * kFtPerM, dim::length},
    NamedUnit{"s", 1.0, dim::time},
    NamedUnit{"ms", 1e-3, dim::time},
    NamedUnit{"min", 60.0, dim::time},
    NamedUnit{"h", 3600.0, dim::time},
    NamedUnit{"slug", 1.0, dim::mass},
    NamedUnit{"kg", kSlugPerKg, dim::mass},
    NamedUnit{"g", 1e-3 * kSlugPerKg, dim::mass},
    NamedUnit{"lbm", 0.45359237 * kSlugPerKg, dim::mass},
    NamedUnit{"lbf", 1.0, dim::force},
    NamedUnit{"lb", 1.0, dim::force},
    NamedUnit{"N", kLbfPerN, dim::force},
    NamedUnit{"kN", 1000.0 * kLbfPerN, dim::force},
    NamedUnit{"rad", 1.0, dim::angle},
    NamedUnit{"deg", kDegToRad, dim::angle},
    NamedUnit{"rev", 2.0 * kPi, dim::angle},
    NamedUnit{"kt", kFtPerS_per_kt, dim::speed},
    NamedUnit{"kn", kFtPerS_per_kt, dim::speed},
    NamedUnit{"mph", 5280.0 / 3600.0, dim::speed},
    NamedUnit{"fps", 1.0, dim::speed},
    NamedUnit{"g0", kG0_ft_s2, dim::acceleration},
    NamedUnit{"rpm", 2.0 * kPi / 60.0, dim::angular_rate},
};

Dimension operator+(Dimension a, Dimension b) { return {a.L + b.L, a.M + b.M, a.T + b.T, a.A + b.A}; }
Dimension operator*(Dimension a, int k) { return {a.L * k, a.M * k, a.T * k, a.A * k}; }

// A small recursive-descent parser over: expr := factor ((' ' | '*' | '/') factor)*,
// factor := (NAME | '(' expr ')') ('^' INT)?
class UnitParser {
 public:
  explicit UnitParser(std::string_view text) : s_(text) {}
  std::optional<Unit> parse() {
    auto u = expr();
    skip_space();
    if (!u || pos_ != s_.size()) return std::nullopt;
    return u;
  }

 private:
  std::string_view s_;
  std::size_t pos_ = 0;

  void skip_space() {
    while (pos_ < s_.size() && s_[pos_] == ' ') ++pos_;
  }
  std::optional<Unit> expr() {
    auto u = factor();
    if (!u) return std::nullopt;
    for (;;) {
      const std::size_t before = pos_;
      skip_space();
      if (pos_ >= s_.size() || s_[pos_] == ')') {
        pos_ = pos_ < s_.size() ? pos_ : before;
        break;
      }
      bool divide = false;
      if (s_[pos_] == '/') {
        divide = true;
        ++pos_;
      } else if (s_[pos_] == '*') {
        ++pos_;
      } else if (pos_ == before)
        return std::nullopt;  // two names with nothing between
      skip_space();
      auto v = factor();
      if (!v) return std::nullopt;
      if (divide) {
        u->scale /= v->scale;
        u->dimension = u->dimension + v->dimension * -1;
      } else {
        u->scale *= v->scale;
        u->dimension = u->dimension + v->dimension;
      }
    }
    return u;
  }
  std::optional<Unit> factor() {
    skip_space();
    std::optional<Unit> u;
    if (pos_ < s_.size() && s_[pos_] == '(') {
      ++pos_;
      u = expr();
      skip_space();
      if (!u || pos_ >= s_.size() || s_[pos_] != ')') return std::nullopt;
      ++pos_;
    } else {
      const std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) != 0)) ++pos_;
      const std::string_view name = s_.substr(start, pos_ - start);
      for (const auto& nu : kUnits)
        if (nu.name == name) u = Unit{nu.scale, nu.dimension};
      if (!u) return std::nullopt;
    }
    if (pos_ < s_.size() && s_[pos_] == '^') {
      ++pos_;
      int k = 0;
      const auto res = std::from_chars(s_.data() + pos_, s_.data() + s_.size(), k);
      if (res.ec != std::errc{}) return std::nullopt;
      pos_ = static_cast<std::size_t>(res.ptr - s_.data());
      u->scale = std::pow(u->scale, k);
      u->dimension = u->dimension * k;
    }
    return u;
  }
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) s.remove_suffix(1);
  return s;
}

}  // namespace

std::optional<Unit> parse_unit(std::string_view text) {
  text = trim(text);
  if (text.empty() || text == "1" || text == "-") return Unit{1.0, dim::none};
  return UnitParser(text).parse();
}

std::string dimension_name(const Dimension& d) {
  struct Named {
    Dimension d;
    const char* name;
  };
  static constexpr Named names[] = {{dim::none, "dimensionless"},
                                    {dim::length, "length"},
                                    {dim::time, "time"},
                                    {dim::mass, "mass"},
                                    {dim::angle, "angle"},
                                    {dim::force, "force"},
                                    {dim::speed, "speed"},
                                    {dim::acceleration, "acceleration"},
                                    {dim::angular_rate, "angular rate"},
                                    {dim::area, "area"},
                                    {dim::inertia, "moment of inertia"},
                                    {dim::stiffness, "force per length"},
                                    {dim::damping, "force per speed"},
                                    {dim::force_rate, "force per time"}};
  for (const auto& n : names)
    if (n.d == d) return n.name;
  return fmt::format("L^{} M^{} T^{} A^{}", d.L, d.M, d.T, d.A);
}

double bare_scale(const FieldUnit& field) {
  const auto u = parse_unit(field.bare_unit);
  return u ? u->scale : 1.0;
}

std::optional<double> parse_quantity(std::string_view text, const FieldUnit& field, std::string& error) {
  text = trim(text);
  double value = 0.0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  if (res.ec != std::errc{} || res.ptr == text.data()) {
    error = fmt::format("'{}' is not a number; expected a number in {} or a number with a unit", text,
                        field.bare_unit.empty() ? "no unit" : field.bare_unit);
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    error = fmt::format("'{}' is not a finite number", text);
    return std::nullopt;
  }
  const std::string_view unit_text = trim(text.substr(static_cast<std::size_t>(res.ptr - text.data())));
  if (unit_text.empty()) return value * bare_scale(field);

  // A lone "g" on an acceleration field means standard gravity, as people write "2 g".
  std::optional<Unit> unit =
      (unit_text == "g" && field.dimension == dim::acceleration) ? parse_unit("g0") : parse_unit(unit_text);
  if (!unit) {
    error = fmt::format("unknown unit '{}'; expected a unit of {} such as {}", unit_text,
                        dimension_name(field.dimension), field.bare_unit);
    return std::nullopt;
  }
  if (unit->dimension == field.dimension) return value * unit->scale;
  // Weights are forces, but a mass is accepted and converted with standard gravity.
  if (field.weight &&
      unit->dimension == Dimension{field.dimension.L - 1, field.dimension.M, field.dimension.T + 2, field.dimension.A})
    return value * unit->scale * kG0_ft_s2;
  error = fmt::format("unit '{}' is a {}, expected a {} such as {}", unit_text, dimension_name(unit->dimension),
                      dimension_name(field.dimension), field.bare_unit);
  return std::nullopt;
}

std::optional<double> number_in_unit(double internal, const FieldUnit& field, std::string_view unit_text) {
  const std::string suffix = unit_text.empty() ? std::string() : fmt::format(" {}", unit_text);
  std::string error;
  const auto per_unit = parse_quantity(fmt::format("1{}", suffix), field, error);
  if (!per_unit || *per_unit == 0.0) return std::nullopt;
  const double quotient = internal / *per_unit;
  if (!std::isfinite(quotient)) return quotient;
  // Read back through the same text path as a file's value: a weight given in a mass unit is
  // scaled twice (unit, then g0), which one division does not undo to the last bit.
  for (int digits = 1; digits <= 17; ++digits) {
    const std::string text = fmt::format("{:.{}g}", quotient, digits);
    double candidate = 0.0;
    (void)std::from_chars(text.data(), text.data() + text.size(), candidate);
    const auto back = parse_quantity(shortest(candidate) + suffix, field, error);
    if (back && *back == internal) return candidate;
  }
  return quotient;
}

}  // namespace tres::sim
