// The tornado page of a one_at_a_time sweep: rows sorted by |high - low| (largest on top), bars
// from the base run's value with lengths in proportion to the change, "n/a" where a run has no
// value, and the page drawn with those bars in their colours at the layout's pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "fixture.hpp"
#include "tres/common/error.hpp"
#include "tres/image/image.hpp"
#include "tres/render/sweep_plot.hpp"
#include "tres/render/tornado_plot.hpp"

namespace fs = std::filesystem;
using namespace tres::render;

namespace {

FigureMaker& maker() {
  // Made at once, not on a worker: a FigureMaker that outlives main must have Mesa set up before
  // its destructor is registered (sheets.hpp).
  static FigureMaker m(std::make_unique<Renderer>(), std::make_unique<TextEngine>());
  return m;
}

constexpr const char* kHeader =
    "run,TL [ft],LJTMAX "
    "[lbf],ROCKET_AERO,extracted,clear,success,clearance_ft,peak_gees,dri,emergence_s,egress_s,miss_ft,"
    "miss_part,tail_clearance_ft,envelope_ft,inside_envelope,snatch_peak_g,tow_mean_gmm2_g,recontact_late_strike,"
    "line_fouled,margin_ft";

/// Three factors with known margins: base 10 ft; TL 8 / 12 ft gives 9 / 12 (|high - low| 3),
/// LJTMAX 1600 / 2400 lbf gives never extracted / 16 (6 from the base on one side only),
/// ROCKET_AERO cg / distributed gives 10 / 4 (6). The emergence of the LJTMAX low run is empty.
fs::path tornado_sweep() {
  const fs::path dir = test_support::temp_dir("tornado");
  std::ofstream(dir / "sweep.json") << R"({"format": "tres-sweep", "format_version": 1, "title": "Sensitivity, test",
  "sampling": "one_at_a_time", "runs": 7, "tres_version": "0.1.0", "fingerprint": "f", "seed": null, "variables": [
  {"name": "TL", "unit": "ft", "column": "TL [ft]", "low": 8, "high": 12, "base": 10},
  {"name": "LJTMAX", "unit": "lbf", "column": "LJTMAX [lbf]", "low": 1600, "high": 2400, "base": 2000},
  {"name": "ROCKET_AERO", "unit": "", "column": "ROCKET_AERO", "low": "cg", "high": "distributed", "base": "cg",
   "levels": ["cg", "distributed"]}]})";
  struct R {
    const char *tl, *lj, *aero;
    double margin, snatch, emergence;
  };
  const R rows[] = {{"10", "2000", "cg", 10, 24, 0.26},          {"8", "2000", "cg", 9, 23, 0.27},
                    {"12", "2000", "cg", 12, 26, 0.25},          {"10", "1600", "cg", std::nan(""), 20, std::nan("")},
                    {"10", "2400", "cg", 16, 30, 0.22},          {"10", "2000", "cg", 10, 24, 0.26},
                    {"10", "2000", "distributed", 4, 24.5, 0.26}};
  std::string csv = std::string(kHeader) + "\n";
  int run = 0;
  for (const auto& r : rows) {
    const bool ext = !std::isnan(r.margin);
    const std::string m = ext ? fmt::format("{}", r.margin) : "";
    const std::string em = std::isnan(r.emergence) ? "" : fmt::format("{}", r.emergence);
    csv += fmt::format("{},{},{},{},{},{},{},{},25,17,{},{},{},{},30,2,false,{},9,,false,{}\n", run++, r.tl, r.lj,
                       r.aero, ext, ext ? "true" : "", ext, ext ? "0.5" : "", em, ext ? "0.33" : "", m,
                       ext ? "fin" : "", r.snatch, m);
  }
  std::ofstream(dir / "results.csv") << csv;
  return dir;
}

bool near_colour(const tres::image::Image& img, double x, double y, std::uint32_t hex) {
  const auto* p = img.at(static_cast<int>(x), static_cast<int>(y));
  const int r = static_cast<int>(hex >> 16 & 0xFF), g = static_cast<int>(hex >> 8 & 0xFF),
            b = static_cast<int>(hex & 0xFF);
  return std::abs(p[0] - r) <= 6 && std::abs(p[1] - g) <= 6 && std::abs(p[2] - b) <= 6;
}

}  // namespace

TEST(TornadoPlot, RowsSortedByTheSwingAndBarsInProportion) {
  const tres::SweepData d = tres::read_sweep_results(tornado_sweep());
  const tres::Sensitivity s = tres::sensitivity_of(d);
  const TornadoLayout l = tornado_layout(maker().text(), s, 200.0);
  EXPECT_EQ(l.width_px, 1700);
  ASSERT_EQ(l.panels.size(), 5U);
  const TornadoPanel& m = l.panels[0];  // margin_ft
  EXPECT_EQ(m.output, 0U);
  ASSERT_EQ(m.rows.size(), 3U);
  // |high - low|: ROCKET_AERO 6, LJTMAX 6 from the base (its low is n/a), TL 3. Ties keep file order.
  EXPECT_EQ(m.rows[0].factor, 1U);
  EXPECT_EQ(m.rows[1].factor, 2U);
  EXPECT_EQ(m.rows[2].factor, 0U);
  EXPECT_LT(m.rows[0].y1, m.rows[1].y0 + 0.5);
  EXPECT_LT(m.rows[1].y1, m.rows[2].y0 + 0.5);
  // The axis spans 4..16 ft on nice ticks; one ft is this many px.
  const double px_per_ft = m.frame.width() / (m.x_ticks.hi - m.x_ticks.lo);
  EXPECT_LE(m.x_ticks.lo, 4.0);
  EXPECT_GE(m.x_ticks.hi, 16.0);
  EXPECT_NEAR(m.base_x, m.frame.x0 + (10.0 - m.x_ticks.lo) * px_per_ft, 1e-9);
  const TornadoRow& aero = m.rows[1];
  EXPECT_NEAR(aero.low_bar.width(), 0.0, 1e-9);               // cg is the base's own law: no change
  EXPECT_NEAR(aero.high_bar.width(), 6.0 * px_per_ft, 1e-9);  // 10 -> 4 ft, to the left of the base
  EXPECT_NEAR(aero.high_bar.x1, m.base_x, 1e-9);
  const TornadoRow& tl = m.rows[2];
  EXPECT_NEAR(tl.low_bar.width(), 1.0 * px_per_ft, 1e-9);  // 10 -> 9
  EXPECT_NEAR(tl.low_bar.x1, m.base_x, 1e-9);
  EXPECT_NEAR(tl.high_bar.width(), 2.0 * px_per_ft, 1e-9);  // 10 -> 12
  EXPECT_NEAR(tl.high_bar.x0, m.base_x, 1e-9);
  EXPECT_LT(tl.low_bar.y1, tl.high_bar.y0 + 0.5);  // low above high
  const TornadoRow& lj = m.rows[0];
  EXPECT_TRUE(lj.low_na);
  EXPECT_FALSE(lj.high_na);
  EXPECT_NEAR(lj.high_bar.width(), 6.0 * px_per_ft, 1e-9);
  // Snatch: LJTMAX swings 10 g (20 -> 30), TL 3, ROCKET_AERO 0.5.
  const TornadoPanel& sn = l.panels[1];
  EXPECT_EQ(sn.rows[0].factor, 1U);
  EXPECT_EQ(sn.rows[1].factor, 0U);
  EXPECT_EQ(sn.rows[2].factor, 2U);
  // Emergence: the LJTMAX low run never emerged.
  EXPECT_TRUE(l.panels[3].rows[0].low_na || l.panels[3].rows[1].low_na || l.panels[3].rows[2].low_na);

  // Drawn: the same bars in the low and high colours at their centres, white beside them.
  const Figure fig = sweep_figure(maker(), d);
  ASSERT_EQ(fig.image.width, l.width_px);
  ASSERT_EQ(fig.image.height, l.height_px);
  auto centre = [](const Rect& r) { return std::pair{0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)}; };
  const auto [hx, hy] = centre(aero.high_bar);
  EXPECT_TRUE(near_colour(fig.image, hx, hy, 0xE08A2E)) << "ROCKET_AERO high bar";
  const auto [lx, ly] = centre(tl.low_bar);
  EXPECT_TRUE(near_colour(fig.image, lx, ly, 0x4A7CC9)) << "TL low bar";
  const auto [tx, ty] = centre(tl.high_bar);
  EXPECT_TRUE(near_colour(fig.image, tx, ty, 0xE08A2E)) << "TL high bar";
  // Right of the TL high bar's end (12 ft) at its height, up to 16 ft: background, no bar.
  EXPECT_FALSE(near_colour(fig.image, tl.high_bar.x1 + 2.0 * px_per_ft, ty, 0xE08A2E));
  EXPECT_FALSE(near_colour(fig.image, tl.high_bar.x1 + 2.0 * px_per_ft, ty, 0x4A7CC9));
  EXPECT_EQ(fig.metadata.at("Title"), "Sensitivity, test");
  tres::image::write_png(fs::path(TRES_BINARY_DIR) / "sweep-tornado.png", fig.image);
}

TEST(TornadoPlot, AnIncompleteSetIsAnInputError) {
  const fs::path dir = tornado_sweep();
  std::string csv;
  {
    std::ifstream in(dir / "results.csv");
    std::string line;
    for (int i = 0; std::getline(in, line); ++i)
      if (i != 4) csv += line + "\n";  // run 3 left out
  }
  std::ofstream(dir / "results.csv") << csv;
  EXPECT_THROW((void)sweep_figure(maker(), dir), tres::InputError);
}
