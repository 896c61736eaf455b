#pragma once
// The time history of a run (docs/model.md §8): the report's columns in its order, then ours. The
// schema (names, units, the LINE and CREW codes) is tres/model/history_schema.hpp; a row is
// indexed by its Column.
#include <array>
#include <cmath>
#include <span>
#include <string_view>
#include <vector>

#include "tres/model/history_schema.hpp"

namespace tres::sim {

using model::Column;
using enum model::Column;  // row[GEES], row[LINE]: the schema's names, as the report writes them
inline constexpr std::size_t kColumnCount = model::kColumnCount;

/// Column names of history.csv, in order (docs/file-format.md).
inline constexpr const auto& kHistoryColumns = model::kColumnNames;
/// Units of each column, same order.
inline constexpr const auto& kHistoryUnits = model::kColumnUnits;

/// One output row, indexed by Column (or by position, 0 .. kColumnCount - 1, in file order).
/// S is NaN once the crewman is free.
struct HistoryRow : std::array<double, kColumnCount> {
  using std::array<double, kColumnCount>::operator[];
  [[nodiscard]] constexpr double& operator[](Column c) noexcept { return (*this)[model::index(c)]; }
  [[nodiscard]] constexpr const double& operator[](Column c) const noexcept { return (*this)[model::index(c)]; }
};

struct History {
  std::vector<HistoryRow> rows;
};

}  // namespace tres::sim
