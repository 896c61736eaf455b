#pragma once
// The history's schema (docs/model.md §8, docs/file-format.md): history.csv's columns in order,
// the report's names first and then tres's own, with their units, and the meaning of the
// discrete columns LINE and CREW. The simulation writes by it; the judge and the renderer read
// the file by its names.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace tres::model {

/// The columns of history.csv, in file order.
enum class Column : int {
  T,
  PA1,
  PA2,
  PA3,
  DPA1,
  DPA2,
  DPA3,
  THAV,
  THAB,
  THAR,
  WA1,
  WA2,
  WA3,
  TL,
  PR1,
  PR2,
  PR3,
  DPR1,
  DPR2,
  DPR3,
  THRV,
  THRB,
  WR1,
  WR2,
  WR3,
  PM1,
  PM2,
  PM3,
  DPM1,
  DPM2,
  DPM3,
  WM1,
  WM2,
  WM3,
  AMA1,
  AMA2,
  AMA3,
  GMM1,
  GMM2,
  GMM3,
  GEES,
  GMMV,
  GMMB,
  ARA1,
  ARA2,
  ARA3,
  TENSION,
  THRUST,
  S,
  LINE,
  CREW,
  QR0,
  QR1,
  QR2,
  QR3,
  QM0,
  QM1,
  QM2,
  QM3
};
inline constexpr std::size_t kColumnCount = static_cast<std::size_t>(Column::QM3) + 1;

/// Column names, same order as Column (the CSV header).
inline constexpr std::array<std::string_view, kColumnCount> kColumnNames{
    "T",    "PA1",  "PA2",  "PA3",  "DPA1", "DPA2", "DPA3", "THAV", "THAB", "THAR", "WA1",     "WA2",
    "WA3",  "TL",   "PR1",  "PR2",  "PR3",  "DPR1", "DPR2", "DPR3", "THRV", "THRB", "WR1",     "WR2",
    "WR3",  "PM1",  "PM2",  "PM3",  "DPM1", "DPM2", "DPM3", "WM1",  "WM2",  "WM3",  "AMA1",    "AMA2",
    "AMA3", "GMM1", "GMM2", "GMM3", "GEES", "GMMV", "GMMB", "ARA1", "ARA2", "ARA3", "TENSION", "THRUST",
    "S",    "LINE", "CREW", "QR0",  "QR1",  "QR2",  "QR3",  "QM0",  "QM1",  "QM2",  "QM3"};

/// Units of each column, same order (history.units.json); "" for the codes and quaternions.
inline constexpr std::array<std::string_view, kColumnCount> kColumnUnits{
    "s",     "ft", "ft", "ft", "ft/s", "ft/s", "ft/s", "deg",   "deg",   "deg",   "deg/s", "deg/s",
    "deg/s", "ft", "ft", "ft", "ft",   "ft/s", "ft/s", "ft/s",  "deg",   "deg",   "deg/s", "deg/s",
    "deg/s", "ft", "ft", "ft", "ft/s", "ft/s", "ft/s", "deg/s", "deg/s", "deg/s", "ft",    "ft",
    "ft",    "g",  "g",  "g",  "g",    "deg",  "deg",  "ft",    "ft",    "ft",    "lbf",   "lbf",
    "ft",    "",   "",   "",   "",     "",     "",     "",      "",      "",      ""};

[[nodiscard]] constexpr std::size_t index(Column c) noexcept { return static_cast<std::size_t>(c); }
[[nodiscard]] constexpr std::string_view name(Column c) noexcept { return kColumnNames[index(c)]; }
[[nodiscard]] constexpr std::string_view unit(Column c) noexcept { return kColumnUnits[index(c)]; }
/// The k-th column after c: the components of a vector (DPA1 + i, i = 0, 1, 2).
[[nodiscard]] constexpr Column operator+(Column c, int k) noexcept {
  return static_cast<Column>(static_cast<int>(c) + k);
}
/// The column of a header name; none for a name that is not in the schema.
[[nodiscard]] std::optional<Column> column_named(std::string_view name) noexcept;

/// LINE: the towline's mode (docs/model.md §5).
enum class LineCode : int { payout = 0, deployed = 1, released = 2 };
/// CREW: where the crewman is (docs/model.md §6).
enum class CrewCode : int { seated = 0, rail = 1, free = 2 };

/// The codes as the history stores them (a double) and as a reader rounds them back.
[[nodiscard]] constexpr double code_value(LineCode c) noexcept { return static_cast<double>(static_cast<int>(c)); }
[[nodiscard]] constexpr double code_value(CrewCode c) noexcept { return static_cast<double>(static_cast<int>(c)); }
/// "paying out", "deployed", "released"; "seated", "on the rail", "free" (docs/model.md §8).
[[nodiscard]] std::string_view meaning(LineCode c) noexcept;
[[nodiscard]] std::string_view meaning(CrewCode c) noexcept;

}  // namespace tres::model
