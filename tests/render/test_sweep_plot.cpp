// Sweep folders as data and as figures: results.csv's columns of docs/model.md §10 (format 2) read
// with older files tolerated, the success map's contours drawn on margin_ft (its zero contour
// where the margin changes sign), the Monte Carlo histograms on miss_ft.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "fixture.hpp"
#include "tres/common/error.hpp"
#include "tres/image/image.hpp"
#include "tres/render/sweep_plot.hpp"

namespace fs = std::filesystem;
using namespace tres::render;

namespace {

FigureMaker& maker() {
  // Made at once, not on a worker: a FigureMaker that outlives main must have Mesa set up before
  // its destructor is registered (sheets.hpp).
  static FigureMaker m(std::make_unique<Renderer>(), std::make_unique<TextEngine>());
  return m;
}

constexpr const char* kOldColumns = "extracted,clear,success,clearance_ft,peak_gees,dri,emergence_s";
constexpr const char* kNewColumns =
    "egress_s,miss_ft,miss_part,tail_clearance_ft,envelope_ft,inside_envelope,snatch_peak_g,tow_mean_gmm2_g,"
    "recontact_late_strike,line_fouled,margin_ft";

void write_sweep_json(const fs::path& dir, const std::string& sampling, const std::string& variables) {
  std::ofstream(dir / "sweep.json") << fmt::format(
      R"({{"format": "tres-sweep", "format_version": 1, "title": "test sweep", "sampling": "{}", "runs": 0,
  "tres_version": "0.1.0", "fingerprint": "f", "seed": {}, "variables": [{}]}})",
      sampling, sampling == "grid" ? "null" : "7", variables);
}

/// A grid over airspeed x (100 to 500 kt by 50) and tilt y (0 to 40 deg by 10) whose margin is
/// (x - 275 kt) / 10 ft per kt: zero at x = 275, half-way between the cells at 250 and 300.
/// Runs with a negative margin struck (clear false); the run at x = 100 was never extracted
/// (its clear, clearance, miss and margin cells empty).
fs::path grid_sweep(bool with_new_columns) {
  const fs::path dir = tres::render::test_support::temp_dir(with_new_columns ? "sweep_grid_new" : "sweep_grid_old");
  write_sweep_json(
      dir, "grid",
      R"({"name": "airspeed", "unit": "kt", "column": "airspeed [kt]", "values": [100, 150, 200, 250, 300, 350, 400, 450, 500]},
                      {"name": "tilt", "unit": "deg", "column": "tilt [deg]", "values": [0, 10, 20, 30, 40]})");
  std::string csv = fmt::format("run,airspeed [kt],tilt [deg],{}{}{}\n", kOldColumns, with_new_columns ? "," : "",
                                with_new_columns ? kNewColumns : "");
  int run = 0;
  for (int j = 0; j <= 4; ++j) {
    for (int i = 0; i <= 8; ++i) {
      const double x = 100.0 + 50.0 * i, y = 10.0 * j;
      const double margin = (x - 275.0) / 10.0;
      const bool extracted = !(i == 0 && j == 0);
      const bool clear = margin > 0.0;
      std::string row = fmt::format("{},{},{},{},{},{},", run++, x, y, extracted,
                                    extracted ? (clear ? "true" : "false") : "", extracted && clear);
      // The old clearance: the cockpit's constant 0.5 ft when clear, the strike depth otherwise.
      row += extracted ? fmt::format("{}", clear ? 0.5 : margin) : "";
      row += fmt::format(",20,15,{}", extracted ? "0.25" : "");
      if (with_new_columns) {
        if (extracted) {
          row += fmt::format(",0.33,{},{},31.5,{},{},24.7,9.1,false,false,{}", clear ? fmt::format("{}", margin) : "",
                             clear ? "wing_left" : "", 3.0 + y / 10.0, y > 25.0 ? "true" : "false", margin);
        } else {
          row += ",,,,,,,24.7,,,false,";
        }
      }
      csv += row + "\n";
    }
  }
  std::ofstream(dir / "results.csv") << csv;
  return dir;
}

}  // namespace

TEST(SweepResults, ReadsTheNewColumns) {
  const tres::SweepData d = tres::read_sweep_results(grid_sweep(true));
  ASSERT_EQ(d.rows.size(), 45U);
  EXPECT_TRUE(d.has_column("margin_ft"));
  EXPECT_TRUE(d.has_column("miss_part"));
  EXPECT_FALSE(d.has_column("no_such_column"));
  // Run 0: never extracted, clear empty, the figures null.
  const auto& r0 = d.rows[0];
  EXPECT_FALSE(r0.extracted);
  EXPECT_FALSE(r0.clear);
  EXPECT_TRUE(std::isnan(r0.margin_ft));
  EXPECT_TRUE(std::isnan(r0.miss_ft));
  EXPECT_TRUE(r0.miss_part.empty());
  EXPECT_FALSE(r0.inside_envelope.has_value());
  EXPECT_FALSE(r0.recontact_late_strike.has_value());
  EXPECT_EQ(r0.line_fouled, std::optional<bool>(false));  // the line is judged without emergence
  EXPECT_DOUBLE_EQ(r0.snatch_peak_g, 24.7);
  // Run 3 (250 kt, 0 deg): struck, margin -2.5 = clearance, no miss distance.
  const auto& r3 = d.rows[3];
  EXPECT_TRUE(r3.extracted);
  EXPECT_FALSE(r3.clear);
  EXPECT_DOUBLE_EQ(r3.margin_ft, -2.5);
  EXPECT_DOUBLE_EQ(r3.clearance_ft, -2.5);
  EXPECT_TRUE(std::isnan(r3.miss_ft));
  // Run 4 + 9 * 3 (300 kt, 30 deg): clear by a miss of 2.5 ft on wing_left, inside the envelope.
  const auto& r = d.rows[4 + 9 * 3];
  EXPECT_DOUBLE_EQ(r.values[0], 300.0);
  EXPECT_DOUBLE_EQ(r.values[1], 30.0);
  EXPECT_TRUE(r.success);
  EXPECT_DOUBLE_EQ(r.miss_ft, 2.5);
  EXPECT_DOUBLE_EQ(r.margin_ft, 2.5);
  EXPECT_EQ(r.miss_part, "wing_left");
  EXPECT_DOUBLE_EQ(r.egress_s, 0.33);
  EXPECT_DOUBLE_EQ(r.tail_clearance_ft, 31.5);
  EXPECT_DOUBLE_EQ(r.envelope_ft, 6.0);
  EXPECT_EQ(r.inside_envelope, std::optional<bool>(true));
  EXPECT_DOUBLE_EQ(r.tow_mean_gmm2_g, 9.1);
  EXPECT_EQ(r.recontact_late_strike, std::optional<bool>(false));
  EXPECT_EQ(r.line_fouled, std::optional<bool>(false));
}

TEST(SweepResults, OlderFilesWithoutTheNewColumnsStillRead) {
  const tres::SweepData d = tres::read_sweep_results(grid_sweep(false));
  ASSERT_EQ(d.rows.size(), 45U);
  EXPECT_FALSE(d.has_column("margin_ft"));
  for (const auto& r : d.rows) {
    EXPECT_TRUE(std::isnan(r.margin_ft));
    EXPECT_TRUE(std::isnan(r.miss_ft));
    EXPECT_FALSE(r.recontact_late_strike.has_value());
  }
  EXPECT_DOUBLE_EQ(d.rows[8].clearance_ft, 0.5);
}

TEST(SweepResults, ABadCellNamesItsLineAndColumn) {
  const fs::path dir = grid_sweep(true);
  std::ofstream(dir / "results.csv", std::ios::app) << "45,100,0,true,true,true,0.5,20,15,0.25,0.33,far,,,,,,,,,\n";
  try {
    (void)tres::read_sweep_results(dir);
    FAIL() << "no InputError";
  } catch (const tres::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("results.csv:47"), std::string::npos) << msg;
    EXPECT_NE(msg.find("miss_ft"), std::string::npos) << msg;
  }
}

TEST(SweepPlot, ZeroContourOfTheMarginLiesWhereItChangesSign) {
  const tres::SweepData d = tres::read_sweep_results(grid_sweep(true));
  const SuccessMapContours c = success_map_contours(d);
  EXPECT_EQ(c.field, ContourField::kMargin);
  const MapContour* zero = nullptr;
  for (const auto& m : c.contours) {
    if (m.level_ft == 0.0) zero = &m;
  }
  ASSERT_NE(zero, nullptr) << "the zero contour (the success boundary) is among the levels";
  ASSERT_FALSE(zero->segments.empty());
  // Linear between the cell centres at 250 and 300 kt: the crossing is at 275 kt (exact in
  // binary arithmetic here: -2.5 and 2.5 interpolate to the midpoint), the whole tilt range.
  double y_lo = 1e9, y_hi = -1e9;
  for (const auto& s : zero->segments) {
    for (const auto& p : s) {
      EXPECT_GE(p.x(), 250.0);
      EXPECT_LE(p.x(), 300.0);
      EXPECT_NEAR(p.x(), 275.0, 1e-9);
      y_lo = std::min(y_lo, p.y());
      y_hi = std::max(y_hi, p.y());
    }
  }
  EXPECT_NEAR(y_lo, 0.0, 1e-9);
  EXPECT_NEAR(y_hi, 40.0, 1e-9);
  // An older file is contoured on the clearance, whose levels lie within its range.
  const SuccessMapContours old = success_map_contours(tres::read_sweep_results(grid_sweep(false)));
  EXPECT_EQ(old.field, ContourField::kClearance);
  for (const auto& m : old.contours) {
    EXPECT_GT(m.level_ft, -17.5);
    EXPECT_LT(m.level_ft, 0.5);
  }
  // The map draws them (a picture to look at: build/sweep-map-margin.png).
  const Figure fig = sweep_figure(maker(), d);
  EXPECT_GT(fig.image.width, 0);
  tres::image::write_png(fs::path(TRES_BINARY_DIR) / "sweep-map-margin.png", fig.image);
}

TEST(SweepPlot, MonteCarloHistogramIsOfTheMissDistanceWithAFallback) {
  for (const bool with_new : {true, false}) {
    const fs::path dir = tres::render::test_support::temp_dir(with_new ? "mc_new" : "mc_old");
    write_sweep_json(dir, "monte_carlo", R"({"name": "airspeed", "unit": "kt", "column": "airspeed [kt]"})");
    std::string csv =
        fmt::format("run,airspeed [kt],{}{}{}\n", kOldColumns, with_new ? "," : "", with_new ? kNewColumns : "");
    for (int i = 0; i < 200; ++i) {
      const double x = 100.0 + 2.0 * i;
      const double miss = (x - 175.0) / 20.0;  // 38 struck runs (x <= 174), 162 clear by up to 16.15 ft
      const bool clear = miss > 0.0;
      csv += fmt::format("{},{},true,{},{},{},20,15,0.25", i, x, clear, clear, clear ? 0.5 : miss);
      if (with_new)
        csv += fmt::format(",0.33,{},{},30,4,false,24.7,9.1,false,false,{}", clear ? fmt::format("{}", miss) : "",
                           clear ? "fin" : "", miss);
      csv += "\n";
    }
    std::ofstream(dir / "results.csv") << csv;
    const tres::SweepData d = tres::read_sweep_results(dir);
    const Figure fig = sweep_figure(maker(), d);
    EXPECT_EQ(fig.metadata.at("p_success"), "162/200");
    tres::image::write_png(fs::path(TRES_BINARY_DIR) / (with_new ? "sweep-mc-miss.png" : "sweep-mc-old.png"),
                           fig.image);
  }
}
