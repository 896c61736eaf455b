// Plot engine: Heckbert ticks for known ranges, number formatting, data-to-pixel mapping
// checked on rendered pixels, unwrapping, dashes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "tres/render/plot.hpp"
#include "tres/render/renderer.hpp"

using namespace tres::render;

namespace {
Renderer& renderer() {
  static Renderer r;
  return r;
}
const GlyphAtlas kNoText;
}  // namespace

TEST(Ticks, HeckbertNiceNumbers) {
  EXPECT_DOUBLE_EQ(nice_number(30.7, false), 50.0);
  EXPECT_DOUBLE_EQ(nice_number(12.5, true), 10.0);
  EXPECT_DOUBLE_EQ(nice_number(0.45, true), 0.5);
  EXPECT_DOUBLE_EQ(nice_number(2.9, true), 2.0);
  EXPECT_DOUBLE_EQ(nice_number(1.8, false), 2.0);
}

TEST(Ticks, LooseLabellingForKnownRanges) {
  const Ticks a = loose_ticks(-3.2, 27.5, 5);  // range 50, step 10
  EXPECT_DOUBLE_EQ(a.step, 10.0);
  EXPECT_EQ(a.values, (std::vector<double>{-10, 0, 10, 20, 30}));
  EXPECT_EQ(a.decimals, 0);
  const Ticks t = loose_ticks(0.0, 1.8, 5);  // range 2, step 0.5
  EXPECT_DOUBLE_EQ(t.step, 0.5);
  ASSERT_EQ(t.values.size(), 5U);
  EXPECT_DOUBLE_EQ(t.values.back(), 2.0);
  EXPECT_EQ(t.decimals, 1);
  const Ticks g = loose_ticks(0.0, 21.7, 6);  // range 50, step 10
  EXPECT_DOUBLE_EQ(g.step, 10.0);
  EXPECT_DOUBLE_EQ(g.hi, 30.0);
  const Ticks small = loose_ticks(9980.0, 10020.0, 5);
  EXPECT_DOUBLE_EQ(small.step, 10.0);
  EXPECT_DOUBLE_EQ(small.lo, 9980.0);
  const Ticks flat = loose_ticks(4.0, 4.0, 5);  // a constant series still gets an axis
  EXPECT_LT(flat.lo, 4.0);
  EXPECT_GT(flat.hi, 4.0);
  const Ticks inner = inner_ticks(-34.85, 24.0, 5);
  EXPECT_DOUBLE_EQ(inner.lo, -34.85);
  EXPECT_DOUBLE_EQ(inner.values.front(), -20.0);
  EXPECT_DOUBLE_EQ(inner.values.back(), 20.0);
}

TEST(Ticks, LabelsUseARealMinusAndNoNegativeZero) {
  EXPECT_EQ(format_number(-5.0, 0), "\u22125");
  EXPECT_EQ(format_number(-0.0001, 1), "0.0");
  EXPECT_EQ(format_number(0.25, 2), "0.25");
}

TEST(Axes, DataPointLandsOnTheExpectedPixel) {
  // Frame [100, 300] x [50, 250] px holding x in [0, 10], y in [-1, 1].
  const Axes axes({100, 50, 300, 250}, 0.0, 10.0, -1.0, 1.0);
  const Point p = axes.to_px(2.5, 0.5);
  EXPECT_DOUBLE_EQ(p.x, 150.0);
  EXPECT_DOUBLE_EQ(p.y, 100.0);
  const Axes down({100, 50, 300, 250}, 0.0, 10.0, -1.0, 1.0, true);
  EXPECT_DOUBLE_EQ(down.to_px(2.5, 0.5).y, 200.0);

  // Draw a marker at (7.3, -0.4): expected centre (246, 190). Find the centroid of the red pixels.
  DrawList list;
  const Point c = axes.to_px(7.3, -0.4);
  list.dot(c, 4.0, rgb(0xFF0000));
  const auto img = renderer().render(list, kNoText, {.width_px = 400, .height_px = 300});
  double sx = 0, sy = 0, sw = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const double w = 255.0 - img.at(x, y)[1];  // green drops where red is painted
      sx += w * (x + 0.5);
      sy += w * (y + 0.5);
      sw += w;
    }
  }
  ASSERT_GT(sw, 0.0);
  EXPECT_NEAR(sx / sw, 246.0, 0.05);
  EXPECT_NEAR(sy / sw, 190.0, 0.05);
  // Its area is about pi r^2 (the analytic edge ramp preserves area).
  EXPECT_NEAR(sw / 255.0, M_PI * 16.0, 1.0);
}

TEST(Plot, SeriesIsClippedToTheFrame) {
  const Axes axes({20, 20, 80, 80}, 0.0, 1.0, 0.0, 1.0);
  DrawList list;
  const std::vector<double> x = {-1.0, 2.0};
  const std::vector<double> y = {0.5, 0.5};
  plot_series(list, axes, x, y, {.width_px = 3.0, .color = rgb(0x000000)});
  const auto img = renderer().render(list, kNoText, {.width_px = 100, .height_px = 100});
  EXPECT_EQ(img.at(50, 50)[0], 0);
  EXPECT_EQ(img.at(10, 50)[0], 255);  // outside the frame: nothing
  EXPECT_EQ(img.at(90, 50)[0], 255);
}

TEST(Plot, DashesAlternate) {
  DrawList list;
  const Point line[2] = {{0, 10.5}, {100, 10.5}};
  list.polyline(line, {.width_px = 2.0, .color = rgb(0x000000), .dash = {10.0, 10.0}});
  const auto img = renderer().render(list, kNoText, {.width_px = 100, .height_px = 20});
  EXPECT_EQ(img.at(5, 10)[0], 0);     // first dash
  EXPECT_EQ(img.at(15, 10)[0], 255);  // gap
  EXPECT_EQ(img.at(25, 10)[0], 0);    // second dash
}

TEST(Plot, LegendGoesWhereItHidesLessOfTheLines) {
  // Frame [0, 200] x [0, 100] px holding x in [0, 1], y in [-1, 1]; a 60 x 30 px legend 5 px
  // inside: the top box is x 135-195, y 5-35 px, the bottom one x 135-195, y 65-95 px.
  const Axes axes({0, 0, 200, 100}, 0.0, 1.0, -1.0, 1.0);
  const Point size{60.0, 30.0};
  const Point top{195.0, 5.0};
  const Point bottom{195.0, 65.0};
  const auto place = [&](const std::vector<double>& x, const std::vector<double>& y, double jump) {
    const std::array<LegendAvoid, 1> series = {LegendAvoid{y, jump}};
    const Point p = legend_place(axes, size, 5.0, x, series);
    return p.x == top.x && p.y == top.y ? "top" : p.x == bottom.x && p.y == bottom.y ? "bottom" : "elsewhere";
  };
  const std::vector<double> x = {0.0, 0.5, 0.7, 1.0};
  // Nothing in either corner, or a line low on the right: the top-right corner.
  EXPECT_STREQ(place(x, {0.0, 0.0, 0.0, 0.0}, HUGE_VAL), "top");
  EXPECT_STREQ(place(x, {0.0, 0.0, -0.8, -0.8}, HUGE_VAL), "top");
  // A line high on the right: the bottom-right one.
  EXPECT_STREQ(place(x, {0.0, 0.0, 0.8, 0.8}, HUGE_VAL), "bottom");
  // A steep line through the top box, from (170, 50) to (180, 2.5) px with no sample inside it,
  // counts by its length...
  const std::vector<double> steep_x = {0.0, 0.85, 0.9};
  const std::vector<double> steep_y = {0.0, 0.0, 0.95};
  EXPECT_STREQ(place(steep_x, steep_y, HUGE_VAL), "bottom");
  // ...unless the plot breaks the line there (an angle wrapping at +-180 deg draws none).
  EXPECT_STREQ(place(steep_x, steep_y, 0.5), "top");
}

TEST(Plot, UnwrapMakesABankThrough180Continuous) {
  const std::vector<double> bank = {170.0, 179.0, -172.0, -160.0, 175.0};
  const auto u = unwrap_deg(bank);
  EXPECT_DOUBLE_EQ(u[2], 188.0);
  EXPECT_DOUBLE_EQ(u[3], 200.0);
  EXPECT_DOUBLE_EQ(u[4], 175.0);
}
