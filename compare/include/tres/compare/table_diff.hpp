#pragma once
// Numbers: CSV tables (a run's history.csv above all) column by column, with absolute and
// relative tolerances. A value differs beyond tolerance when |new - base| > abs + rel * |base|.
//
// A table with a T column is compared on the base's time grid: for every base row the new
// table is interpolated linearly in T (the last row at an equal T, i.e. the right limit at an
// event), so an event row that moved by a step does not misalign every later row. Angle
// columns (docs/file-format.md: THAV THAB THAR THRV THRB GMMV GMMB) are interpolated and
// differenced across their +-180 deg wrap; the discrete columns LINE and CREW are held (the
// value of the last new row at or before T). A table without T is compared row by row.
// An empty cell is "no value" (S once the crewman is free): two empty cells are equal, an
// empty cell against a number is a difference beyond any tolerance.
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace tres::compare {

struct Tolerance {
  double abs = 0.0;  ///< in the column's unit
  double rel = 0.0;  ///< of |base|
};

/// Per-name overrides (a CSV column, a JSON path such as "events.deploy" or a JSON key).
using Tolerances = std::map<std::string, Tolerance, std::less<>>;

/// The default tolerance of a history.csv column (see docs/compare.md for the table):
/// T 1e-9 s; positions 1e-6 ft (+1e-9 rel); velocities 1e-6 ft/s; angles 1e-6 deg;
/// rates 1e-6 deg/s; g columns 1e-6 g; TENSION, THRUST 1e-6 lbf (all +1e-9 rel);
/// quaternions 1e-9; LINE, CREW exact; any other column 1e-9 abs + 1e-9 rel.
[[nodiscard]] Tolerance default_column_tolerance(std::string_view column);
/// An override from `overrides` when one names the column, else the default.
[[nodiscard]] Tolerance column_tolerance(std::string_view column, const Tolerances& overrides);

/// A parsed CSV: a header line of names, then numeric cells; column-major; NaN = empty cell.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  ///< values[column][row]
  [[nodiscard]] std::size_t rows() const noexcept { return values.empty() ? 0 : values[0].size(); }
  [[nodiscard]] int column_index(std::string_view name) const noexcept;
};

/// Parses CSV text; `name` is the file for messages. Throws tres::InputError
/// "FILE:LINE: COLUMN: ..." for a cell that is neither a number nor empty, or a short row.
[[nodiscard]] Table parse_csv(std::string_view text, const std::string& name);

/// The largest difference found in one column and where.
struct ColumnDiff {
  std::string column;
  Tolerance tolerance;
  double max_abs = 0.0;                                 ///< largest |new - base| (infinity: empty against a value)
  double base_value = 0.0, new_value = 0.0;             ///< at that place (new: interpolated)
  double t = std::numeric_limits<double>::quiet_NaN();  ///< T there, when the table has T
  std::int64_t row = -1;                                ///< base data row there, 1-based (file line - 1)
  std::int64_t beyond = 0;                              ///< rows beyond tolerance
};

struct TableDiff {
  bool on_time_grid = false;
  std::int64_t base_rows = 0, new_rows = 0;
  double base_t_end = 0.0, new_t_end = 0.0;  ///< last T of each, when on the time grid
  std::vector<std::string> added_columns, removed_columns;
  std::vector<ColumnDiff> columns;    ///< every shared column, in the base's order
  std::vector<std::string> problems;  ///< reasons for a change other than a column
  [[nodiscard]] bool changed() const noexcept;
};

[[nodiscard]] TableDiff diff_tables(const Table& base, const Table& next, const Tolerances& overrides = {});

}  // namespace tres::compare
