#pragma once
// The time history of a run (docs/model.md §8): the report's columns in its order, then ours.
#include <array>
#include <cmath>
#include <span>
#include <string_view>
#include <vector>

namespace tres::sim {

/// Column names of history.csv, in order (docs/file-format.md).
inline constexpr std::array<std::string_view, 59> kHistoryColumns{
    "T",    "PA1",  "PA2",  "PA3",  "DPA1", "DPA2", "DPA3", "THAV", "THAB", "THAR", "WA1",  "WA2",
    "WA3",  "TL",   "PR1",  "PR2",  "PR3",  "DPR1", "DPR2", "DPR3", "THRV", "THRB", "WR1",  "WR2",
    "WR3",  "PM1",  "PM2",  "PM3",  "DPM1", "DPM2", "DPM3", "WM1",  "WM2",  "WM3",  "AMA1", "AMA2",
    "AMA3", "GMM1", "GMM2", "GMM3", "GEES", "GMMV", "GMMB", "ARA1", "ARA2", "ARA3", "TENSION",
    "THRUST", "S",  "LINE", "CREW", "QR0",  "QR1",  "QR2",  "QR3",  "QM0",  "QM1",  "QM2",  "QM3"};

/// Units of each column, same order.
inline constexpr std::array<std::string_view, 59> kHistoryUnits{
    "s",     "ft",    "ft",    "ft",    "ft/s",  "ft/s",  "ft/s",  "deg",   "deg",   "deg",   "deg/s", "deg/s",
    "deg/s", "ft",    "ft",    "ft",    "ft",    "ft/s",  "ft/s",  "ft/s",  "deg",   "deg",   "deg/s", "deg/s",
    "deg/s", "ft",    "ft",    "ft",    "ft/s",  "ft/s",  "ft/s",  "deg/s", "deg/s", "deg/s", "ft",    "ft",
    "ft",    "g",     "g",     "g",     "g",     "deg",   "deg",   "ft",    "ft",    "ft",    "lbf",
    "lbf",   "ft",    "",      "",      "",      "",      "",      "",      "",      "",      "",      ""};

enum Column : int {
  T, PA1, PA2, PA3, DPA1, DPA2, DPA3, THAV, THAB, THAR, WA1, WA2, WA3, TL, PR1, PR2, PR3, DPR1, DPR2,
  DPR3, THRV, THRB, WR1, WR2, WR3, PM1, PM2, PM3, DPM1, DPM2, DPM3, WM1, WM2, WM3, AMA1, AMA2, AMA3,
  GMM1, GMM2, GMM3, GEES, GMMV, GMMB, ARA1, ARA2, ARA3, TENSION, THRUST, S, LINE, CREW, QR0, QR1, QR2,
  QR3, QM0, QM1, QM2, QM3, kColumnCount
};
static_assert(kColumnCount == kHistoryColumns.size());

using HistoryRow = std::array<double, kColumnCount>;  ///< S is NaN once the crewman is free

struct History {
  std::vector<HistoryRow> rows;
};

}  // namespace tres::sim
