#include "tres/compare/table_diff.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "tres/common/error.hpp"

namespace tres::compare {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool is_angle(std::string_view c) {
  static constexpr std::array<std::string_view, 7> kAngles{"THAV", "THAB", "THAR", "THRV", "THRB", "GMMV", "GMMB"};
  return std::find(kAngles.begin(), kAngles.end(), c) != kAngles.end();
}
bool is_discrete(std::string_view c) { return c == "LINE" || c == "CREW"; }

bool starts_with_any(std::string_view c, std::initializer_list<std::string_view> prefixes) {
  return std::any_of(prefixes.begin(), prefixes.end(), [&](std::string_view p) { return c.starts_with(p); });
}

/// a - b, taken into (-180, 180] for angles in degrees.
double angle_diff(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

/// The new table's value of column `c` at time t (see the header for the rules).
double sample(const std::vector<double>& T, const std::vector<double>& v, double t, bool angle, bool hold) {
  // Last row with T <= t (upper_bound - 1): the right limit at an event instant.
  const auto it = std::upper_bound(T.begin(), T.end(), t);
  if (it == T.begin()) return kNaN;  // before the new table starts
  const auto i = static_cast<std::size_t>(it - T.begin()) - 1;
  if (T[i] == t || hold) return v[i];
  if (i + 1 >= T.size()) return kNaN;  // after the new table ends
  const double a = v[i], b = v[i + 1];
  if (std::isnan(a) || std::isnan(b)) return a;
  const double f = (t - T[i]) / (T[i + 1] - T[i]);
  if (angle) return a + f * angle_diff(b, a);
  return a + f * (b - a);
}

void record(ColumnDiff& cd, double base, double next, double t, std::int64_t row, bool angle) {
  double d;
  if (std::isnan(base) && std::isnan(next)) {
    return;
  } else if (std::isnan(base) || std::isnan(next)) {
    d = kInf;
  } else {
    d = std::abs(angle ? angle_diff(next, base) : next - base);
  }
  const double allowed = cd.tolerance.abs + cd.tolerance.rel * (std::isnan(base) ? 0.0 : std::abs(base));
  if (d > allowed) ++cd.beyond;
  if (d > cd.max_abs || (cd.row < 0 && d > 0.0)) {
    cd.max_abs = d;
    cd.base_value = base;
    cd.new_value = next;
    cd.t = t;
    cd.row = row;
  }
}

}  // namespace

Tolerance default_column_tolerance(std::string_view c) {
  constexpr double kRel = 1e-9;
  if (c == "T") return {1e-9, 0.0};
  if (is_discrete(c)) return {0.0, 0.0};
  if (is_angle(c)) return {1e-6, 0.0};                       // deg
  if (starts_with_any(c, {"QR", "QM"})) return {1e-9, 0.0};  // unit quaternions
  if (starts_with_any(c, {"DP"})) return {1e-6, kRel};       // ft/s
  if (starts_with_any(c, {"PA", "PR", "PM", "AMA", "ARA"}) || c == "TL" || c == "S") return {1e-6, kRel};  // ft
  if (starts_with_any(c, {"WA", "WR", "WM"})) return {1e-6, kRel};                                         // deg/s
  if (starts_with_any(c, {"GMM"}) || c == "GEES") return {1e-6, kRel};                                     // g
  if (c == "TENSION" || c == "THRUST") return {1e-6, kRel};                                                // lbf
  return {1e-9, kRel};
}

Tolerance column_tolerance(std::string_view column, const Tolerances& overrides) {
  if (const auto it = overrides.find(column); it != overrides.end()) return it->second;
  return default_column_tolerance(column);
}

int Table::column_index(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Table parse_csv(std::string_view text, const std::string& name) {
  Table t;
  int line_no = 0;
  std::size_t pos = 0;
  auto next_line = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_no;
    return true;
  };
  std::string_view line;
  if (!next_line(line) || line.empty())
    throw InputError(location(name, 1), "", "no header line: expected comma-separated column names");
  for (std::size_t a = 0;;) {
    const std::size_t b = line.find(',', a);
    t.columns.emplace_back(line.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a));
    if (b == std::string_view::npos) break;
    a = b + 1;
  }
  t.values.resize(t.columns.size());
  while (next_line(line)) {
    if (line.empty()) continue;
    std::size_t a = 0;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      if (a > line.size()) {
        throw InputError(location(name, line_no), t.columns[c],
                         fmt::format("the row has {} cells, expected {}", c, t.columns.size()));
      }
      std::size_t b = line.find(',', a);
      if (b == std::string_view::npos) b = line.size();
      const std::string_view cell = line.substr(a, b - a);
      double v = kNaN;
      if (!cell.empty()) {
        const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        if (r.ec != std::errc() || r.ptr != cell.data() + cell.size()) {
          throw InputError(location(name, line_no), t.columns[c], fmt::format("'{}' is not a number", cell));
        }
      }
      t.values[c].push_back(v);
      a = b + 1;
    }
    if (a <= line.size()) {
      throw InputError(location(name, line_no), "", fmt::format("the row has more than {} cells", t.columns.size()));
    }
  }
  return t;
}

bool TableDiff::changed() const noexcept {
  if (!added_columns.empty() || !removed_columns.empty() || !problems.empty()) return true;
  return std::any_of(columns.begin(), columns.end(), [](const ColumnDiff& c) { return c.beyond > 0; });
}

TableDiff diff_tables(const Table& base, const Table& next, const Tolerances& overrides) {
  TableDiff d;
  d.base_rows = static_cast<std::int64_t>(base.rows());
  d.new_rows = static_cast<std::int64_t>(next.rows());
  for (const auto& c : next.columns) {
    if (base.column_index(c) < 0) d.added_columns.push_back(c);
  }
  const int bt = base.column_index("T"), nt = next.column_index("T");
  d.on_time_grid = bt >= 0 && nt >= 0 && base.rows() > 0 && next.rows() > 0;
  if (d.on_time_grid) {
    const auto& T = next.values[static_cast<std::size_t>(nt)];
    if (!std::is_sorted(T.begin(), T.end())) {
      d.problems.push_back("the new table's T is not in increasing order");
      d.on_time_grid = false;
    }
  }
  if (!d.on_time_grid && d.base_rows != d.new_rows) {
    d.problems.push_back(fmt::format("{} rows in the base, {} in the new table", d.base_rows, d.new_rows));
  }
  if (d.on_time_grid) {
    const auto& TB = base.values[static_cast<std::size_t>(bt)];
    const auto& TN = next.values[static_cast<std::size_t>(nt)];
    d.base_t_end = TB.back();
    d.new_t_end = TN.back();
    const Tolerance tt = column_tolerance("T", overrides);
    if (std::abs(d.new_t_end - d.base_t_end) > tt.abs + tt.rel * std::abs(d.base_t_end)) {
      d.problems.push_back(
          fmt::format("the new table ends at T = {} s, the base at T = {} s", d.new_t_end, d.base_t_end));
    }
    if (std::abs(TN.front() - TB.front()) > tt.abs + tt.rel * std::abs(TB.front())) {
      d.problems.push_back(
          fmt::format("the new table starts at T = {} s, the base at T = {} s", TN.front(), TB.front()));
    }
  }
  for (std::size_t c = 0; c < base.columns.size(); ++c) {
    const std::string& name = base.columns[c];
    const int nc = next.column_index(name);
    if (nc < 0) {
      d.removed_columns.push_back(name);
      continue;
    }
    if (d.on_time_grid && static_cast<int>(c) == bt) continue;  // the grid itself: see problems
    ColumnDiff cd;
    cd.column = name;
    cd.tolerance = column_tolerance(name, overrides);
    const bool angle = is_angle(name), hold = is_discrete(name);
    const auto& vb = base.values[c];
    const auto& vn = next.values[static_cast<std::size_t>(nc)];
    if (d.on_time_grid) {
      const auto& TB = base.values[static_cast<std::size_t>(bt)];
      const auto& TN = next.values[static_cast<std::size_t>(nt)];
      const double t_lo = TN.front(), t_hi = TN.back();
      for (std::size_t r = 0; r < vb.size(); ++r) {
        const double t = TB[r];
        if (t < t_lo || t > t_hi) continue;  // outside the new span: reported once in problems
        // Two base rows at one T (event at an output instant): compare the last (right limit).
        if (r + 1 < vb.size() && TB[r + 1] == t) continue;
        record(cd, vb[r], sample(TN, vn, t, angle, hold), t, static_cast<std::int64_t>(r) + 1, angle);
      }
    } else {
      const std::size_t rows = std::min(vb.size(), vn.size());
      for (std::size_t r = 0; r < rows; ++r) {
        record(cd, vb[r], vn[r], bt >= 0 ? base.values[static_cast<std::size_t>(bt)][r] : kNaN,
               static_cast<std::int64_t>(r) + 1, angle);
      }
    }
    d.columns.push_back(std::move(cd));
  }
  return d;
}

}  // namespace tres::compare
