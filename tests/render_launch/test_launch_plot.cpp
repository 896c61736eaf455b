// The launch-instant figure (render/launch_plot.hpp): the shading around successful instants
// (wrapping round the period), the marks' colours, the zero line's row, the image's size, a
// margin range shared or not, inputs without margins or instants, and determinism. Pixels are
// read at points launch_layout computes; the colours are launch_plot.cpp's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>

#include "tres/common/error.hpp"
#include "tres/image/image.hpp"
#include "tres/render/launch_plot.hpp"

using namespace tres::render;
namespace image = tres::image;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kShade = 0xCFE9CC, kWhite = 0xFFFFFF, kGreen = 0x3C9A3A, kRed = 0xC8372D, kZero = 0x101010;

FigureMaker& maker() {
  // Made at once, not on a worker: a FigureMaker that outlives main must have Mesa set up before
  // its destructor is registered (sheets.hpp).
  static FigureMaker m(std::make_unique<Renderer>(), std::make_unique<TextEngine>());
  return m;
}

// Run "8": margin 6 cos(2 pi k / 24) - 1 ft, a success where it is > 0: k = 0..5 and 19..23
// (so the successes wrap round T0 = 0). Run "8b": 3 + 2 sin(2 pi k / 24), every instant a
// success. Spans -7..5 and 0..5 ft: similar enough for one shared range.
LaunchFigureData two_panels() {
  LaunchFigureData d;
  d.title = "Launch instant, test conditions (8, 8b)";
  d.note = "Synthetic margins for the test, not a run of the simulation.";
  d.period_s = 1.0;
  LaunchSeries a{"8", "8: THARV 77\u00b0", {}}, b{"8b", "8b: THARV 63\u00b0", {}};
  for (int k = 0; k < 24; ++k) {
    const double t = k / 24.0, phase = 2.0 * std::numbers::pi * t;
    const double ma = 6.0 * std::cos(phase) - 1.0;
    a.instants.push_back({t, ma > 0.0, ma});
    b.instants.push_back({t, true, 3.0 + 2.0 * std::sin(phase)});
  }
  d.series = {a, b};
  return d;
}

const Figure& drawn() {
  static const Figure f = launch_figure(maker(), two_panels());
  return f;
}

std::uint32_t pixel(const image::Image& img, double x, double y) {
  const auto* p = img.at(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)));
  return (static_cast<std::uint32_t>(p[0]) << 16) | (static_cast<std::uint32_t>(p[1]) << 8) | p[2];
}

std::string fmt_hex(std::uint32_t rgb) {
  char out[8];
  std::snprintf(out, sizeof out, "%06X", rgb);
  return out;
}

// Each channel within `tol` of the expected colour.
::testing::AssertionResult near_colour(const image::Image& img, double x, double y, std::uint32_t want, int tol = 2) {
  const std::uint32_t got = pixel(img, x, y);
  for (const int shift : {16, 8, 0}) {
    if (std::abs(static_cast<int>((got >> shift) & 0xFF) - static_cast<int>((want >> shift) & 0xFF)) > tol) {
      return ::testing::AssertionFailure()
             << "pixel (" << x << ", " << y << ") is #" << fmt_hex(got) << ", expected #" << fmt_hex(want);
    }
  }
  return ::testing::AssertionSuccess();
}

double distance_to_ticks(const std::vector<double>& ticks, double v_px, auto to_px) {
  double d = std::numeric_limits<double>::infinity();
  for (const double t : ticks) d = std::min(d, std::abs(to_px(t) - v_px));
  return d;
}

}  // namespace

TEST(LaunchIntervals, SuccessesShadeHalfTheSpacingEitherSideAndWrapRoundThePeriod) {
  const LaunchFigureData d = two_panels();
  const auto a = launch_success_intervals(d.series[0], 1.0);
  ASSERT_EQ(a.size(), 2U);
  EXPECT_DOUBLE_EQ(a[0].lo_s, 0.0);
  EXPECT_NEAR(a[0].hi_s, 5.5 / 24.0, 1e-12);
  EXPECT_NEAR(a[1].lo_s, 18.5 / 24.0, 1e-12);
  EXPECT_DOUBLE_EQ(a[1].hi_s, 1.0);  // k = 23 to 23.5/24, then k = 0's half that wraps
  const auto b = launch_success_intervals(d.series[1], 1.0);
  ASSERT_EQ(b.size(), 1U);
  EXPECT_DOUBLE_EQ(b[0].lo_s, 0.0);
  EXPECT_DOUBLE_EQ(b[0].hi_s, 1.0);
  // One success of four at 0.5 s of a 2 s period: [0.25, 0.75].
  const LaunchSeries one{"x", "x", {{0.0, false, -1.0}, {0.5, true, 1.0}, {1.0, false, -1.0}, {1.5, false, -1.0}}};
  const auto c = launch_success_intervals(one, 2.0);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_DOUBLE_EQ(c[0].lo_s, 0.25);
  EXPECT_DOUBLE_EQ(c[0].hi_s, 0.75);
  EXPECT_TRUE(launch_success_intervals(LaunchSeries{}, 1.0).empty());
  // A success without a margin is not judged: no shading.
  const LaunchSeries nan_margin{"y", "y", {{0.0, true, kNaN}}};
  EXPECT_TRUE(launch_success_intervals(nan_margin, 1.0).empty());
  EXPECT_FALSE(launch_counts_as_success(nan_margin.instants[0]));
}

TEST(LaunchLayout, SizeAndPanelsAndARangeHoldingZeroAndEveryMargin) {
  const LaunchFigureData d = two_panels();
  const LaunchLayout l = launch_layout(d, 200.0);
  EXPECT_EQ(l.width_px, 1700);
  ASSERT_EQ(l.panels.size(), 2U);
  EXPECT_TRUE(l.shared_y);
  for (std::size_t p = 0; p < 2; ++p) {
    const Rect& f = l.panels[p].frame;
    EXPECT_GT(f.height(), 400.0);
    EXPECT_LT(f.height(), 600.0);
    EXPECT_DOUBLE_EQ(f.x0, l.panels[0].frame.x0);  // one x axis
    EXPECT_DOUBLE_EQ(f.x1, l.panels[0].frame.x1);
    EXPECT_LE(l.panels[p].y_ticks.lo, -7.0);
    EXPECT_GE(l.panels[p].y_ticks.hi, 5.0);
    EXPECT_DOUBLE_EQ(l.x_px(0.0), f.x0);
    EXPECT_DOUBLE_EQ(l.x_px(1.0), f.x1);
    EXPECT_DOUBLE_EQ(l.y_px(p, l.panels[p].y_ticks.lo), f.y1);
  }
  EXPECT_GT(l.panels[1].frame.y0, l.panels[0].frame.y1 + 40.0);  // room for the second panel's title
  EXPECT_LT(l.panels[1].frame.y1, l.height_px - 100.0);          // and below it the axis' labels
  EXPECT_DOUBLE_EQ(l.panels[0].y_ticks.lo, l.panels[1].y_ticks.lo);
  // Spreads of 12 ft and 1 ft: each panel its own range, still holding 0.
  LaunchFigureData narrow = d;
  for (auto& i : narrow.series[1].instants) i.margin_ft = 0.5 + 0.5 * std::sin(i.start_s * 6.0);
  const LaunchLayout ln = launch_layout(narrow, 200.0);
  EXPECT_FALSE(ln.shared_y);
  EXPECT_LE(ln.panels[1].y_ticks.lo, 0.0);
  EXPECT_GE(ln.panels[1].y_ticks.hi, 1.0);
  EXPECT_LT(ln.panels[1].y_ticks.hi - ln.panels[1].y_ticks.lo, 5.0);
  LaunchFigureData bad = d;
  bad.period_s = 0.0;
  EXPECT_THROW((void)launch_layout(bad, 200.0), tres::InputError);
}

TEST(LaunchFigure, ImageSizeAndMetadata) {
  const LaunchLayout l = launch_layout(two_panels(), 200.0);
  const Figure& f = drawn();
  EXPECT_EQ(f.image.width, 1700);
  EXPECT_EQ(f.image.height, l.height_px);
  EXPECT_EQ(f.metadata.at("succeed"), "8: 11/24; 8b: 24/24");
  EXPECT_EQ(f.metadata.at("y_range"), "shared");
  EXPECT_EQ(f.metadata.at("Title"), "Launch instant, test conditions (8, 8b)");
  EXPECT_TRUE(f.warnings.empty());
  // For a person to look at: build/tests/render_launch/launch_figure.png.
  image::write_png("launch_figure.png", f.image, f.metadata, {.dpi = 200.0});
}

TEST(LaunchFigure, ShadedWhereInstantsSucceedAndWhiteWhereTheyFail) {
  const LaunchFigureData d = two_panels();
  const LaunchLayout l = launch_layout(d, 200.0);
  const image::Image& img = drawn().image;
  for (std::size_t p = 0; p < 2; ++p) {
    const Rect& f = l.panels[p].frame;
    // A row between the frame's bottom and the lowest mark, clear of the grid's rows.
    double lowest = -std::numeric_limits<double>::infinity();
    for (const auto& i : d.series[p].instants) lowest = std::max(lowest, l.y_px(p, i.margin_ft));
    const double row = 0.5 * (f.y1 + lowest + 1.3 * l.marker_radius_px);
    ASSERT_GT(f.y1 - row, 8.0);
    ASSERT_GT(row - lowest, 1.3 * l.marker_radius_px + 6.0);
    ASSERT_GT(distance_to_ticks(l.panels[p].y_ticks.values, row, [&](double v) { return l.y_px(p, v); }), 4.0);
    for (const auto& i : d.series[p].instants) {
      // Off the grid's columns (T0 = 0.5 s is on one, T0 = 0 on the frame's edge) by 6 px, well
      // inside the instant's own interval (half the spacing is 30 px).
      double x = l.x_px(i.start_s);
      if (distance_to_ticks(l.x_ticks.values, x, [&](double v) { return l.x_px(v); }) < 4.0) x += 6.0;
      EXPECT_TRUE(near_colour(img, x, row, i.success ? kShade : kWhite)) << "panel " << p << ", T0 = " << i.start_s;
    }
  }
  // The shading's edges in panel 0: half the spacing after k = 5, before k = 19, and the
  // stretch after k = 23 that comes from k = 0 wrapping round.
  const Rect& f = l.panels[0].frame;
  const double row = f.y1 - 10.0;
  EXPECT_TRUE(near_colour(img, l.x_px(5.5 / 24.0) - 3.0, row, kShade));
  EXPECT_TRUE(near_colour(img, l.x_px(5.5 / 24.0) + 3.0, row, kWhite));
  EXPECT_TRUE(near_colour(img, l.x_px(18.5 / 24.0) - 3.0, row, kWhite));
  EXPECT_TRUE(near_colour(img, l.x_px(18.5 / 24.0) + 3.0, row, kShade));
  EXPECT_TRUE(near_colour(img, l.x_px(23.8 / 24.0), row, kShade));
}

TEST(LaunchFigure, MarksGreenForSuccessRedForFailure) {
  const LaunchFigureData d = two_panels();
  const LaunchLayout l = launch_layout(d, 200.0);
  const image::Image& img = drawn().image;
  int green = 0, red = 0;
  for (std::size_t p = 0; p < 2; ++p) {
    for (const auto& i : d.series[p].instants) {
      const Point at = l.point_px(p, i.start_s, i.margin_ft);  // T0 = 0 too: marks are drawn over the frame
      EXPECT_TRUE(near_colour(img, at.x, at.y, i.success ? kGreen : kRed)) << "panel " << p << ", T0 = " << i.start_s;
      (i.success ? green : red) += 1;
    }
  }
  EXPECT_EQ(green, 35);
  EXPECT_EQ(red, 13);
}

TEST(LaunchFigure, ZeroLineOnTheRowOfZero) {
  const LaunchLayout l = launch_layout(two_panels(), 200.0);
  const image::Image& img = drawn().image;
  // Panel 1: every margin above 1 ft, so along zero only the line and the shading; panel 0
  // between k = 1 and 2 (margins 4.8 and 4.2 ft).
  for (const auto& [p, t] : {std::pair<std::size_t, double>{1, 0.52}, {0, 1.5 / 24.0}}) {
    const double x = l.x_px(t), y0 = l.y_px(p, 0.0);
    EXPECT_TRUE(near_colour(img, x, y0, kZero, 4)) << "panel " << p;
    EXPECT_TRUE(near_colour(img, x, y0 - 6.0, kShade)) << "panel " << p;
    EXPECT_TRUE(near_colour(img, x, y0 + 6.0, kShade)) << "panel " << p;
  }
}

TEST(LaunchFigure, NaNMarginsEmptySeriesAndNoSeriesDrawWithoutThrowing) {
  LaunchFigureData d = two_panels();
  d.series[0].instants[3].margin_ft = kNaN;
  d.series[0].instants[9].margin_ft = std::numeric_limits<double>::infinity();
  d.series[1].instants[4].start_s = kNaN;
  d.series.push_back({"9", "9: empty", {}});
  d.series.push_back({"10", "10: no margins", {{0.0, true, kNaN}, {0.5, false, kNaN}}});
  Figure f;
  ASSERT_NO_THROW(f = launch_figure(maker(), d));
  const LaunchLayout l = launch_layout(d, 200.0);
  ASSERT_EQ(l.panels.size(), 4U);
  EXPECT_EQ(f.image.height, l.height_px);
  EXPECT_EQ(f.metadata.at("succeed"), "8: 10/24; 8b: 23/23; 9: 0/0; 10: 0/2");
  EXPECT_EQ(f.warnings.size(), 3U);
  // The instant without a margin: a red ring on the frame's bottom edge (red between its white
  // centre and its rim).
  const double x = l.x_px(3.0 / 24.0), y = l.panels[0].frame.y1 - 0.7 * l.marker_radius_px;
  EXPECT_TRUE(near_colour(f.image, x, y, kRed));
  EXPECT_TRUE(near_colour(f.image, x, l.panels[0].frame.y1 - 0.1 * l.marker_radius_px - 1.5, kWhite, 40));
  // No series at all: a header and a line saying so.
  LaunchFigureData none;
  none.title = "nothing";
  Figure g;
  ASSERT_NO_THROW(g = launch_figure(maker(), none));
  EXPECT_EQ(g.image.width, 1700);
  EXPECT_GT(g.image.height, 100);
}

TEST(LaunchFigure, TwoDrawsAreByteIdentical) {
  const Figure a = launch_figure(maker(), two_panels());
  const Figure b = launch_figure(maker(), two_panels());
  EXPECT_TRUE(image::pixels_equal(a.image, b.image));
  EXPECT_EQ(image::encode_png(a.image, a.metadata), image::encode_png(b.image, b.metadata));
  EXPECT_TRUE(image::pixels_equal(a.image, drawn().image));
}
