// Pixel level: exact and perceptual counts, clusters and SSIM on synthetic pairs with one known
// difference each; SSIM checked against a direct (unoptimised) evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "synthetic.hpp"
#include "tres/compare/image_diff.hpp"

namespace tres::compare {
namespace {

using test::FigureSpec;
using test::make_figure;

constexpr PixelDiffOptions kExact{.level = PixelLevel::kExact};
constexpr PixelDiffOptions kPerceptual{.level = PixelLevel::kPerceptual};

/// Reference SSIM: every window evaluated from scratch in doubles on the same 8-bit luma.
double brute_min_ssim(const image::Image& a, const image::Image& b, int win) {
  auto luma = [](const std::uint8_t* p) {
    return static_cast<double>((77 * p[0] + 150 * p[1] + 29 * p[2] + 128) >> 8);
  };
  const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  double best = 1.0;
  for (int y = 0; y + win <= a.height; ++y) {
    for (int x = 0; x + win <= a.width; ++x) {
      double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
      for (int j = 0; j < win; ++j)
        for (int i = 0; i < win; ++i) {
          const double u = luma(a.at(x + i, y + j)), v = luma(b.at(x + i, y + j));
          sx += u;
          sy += v;
          sxx += u * u;
          syy += v * v;
          sxy += u * v;
        }
      const double n = win * win, mx = sx / n, my = sy / n;
      const double vx = sxx / n - mx * mx, vy = syy / n - my * my, cxy = sxy / n - mx * my;
      best = std::min(best, ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2)));
    }
  }
  return best;
}

TEST(YiqDistance, PixelmatchScale) {
  const std::uint8_t white[4] = {255, 255, 255, 255}, black[4] = {0, 0, 0, 255}, clear[4] = {0, 0, 0, 0};
  EXPECT_EQ(yiq_distance(white, white), 0.0);
  // 0.5053 * 255^2 / 35215 under the root: pixelmatch's delta of black against white.
  EXPECT_NEAR(yiq_distance(white, black), std::sqrt(0.5053 * 255.0 * 255.0 / 35215.0), 1e-6);
  // Transparent is composited over white first.
  EXPECT_EQ(yiq_distance(white, clear), 0.0);
}

TEST(PixelDiff, IdenticalFiguresHaveNoDifference) {
  const auto a = make_figure(), b = make_figure();
  for (const auto& o : {kExact, kPerceptual}) {
    const PixelDiff d = diff_pixels(a, b, o);
    EXPECT_FALSE(d.size_mismatch);
    EXPECT_EQ(d.differing, 0);
    EXPECT_EQ(d.largest_cluster, 0);
    EXPECT_EQ(d.min_ssim, 1.0);
    EXPECT_TRUE(d.bbox.empty());
  }
}

TEST(PixelDiff, OnePixel) {
  const auto a = make_figure();
  auto b = a;
  std::uint8_t* p = b.at(123, 77);
  p[0] = p[1] = p[2] = 0;
  for (const auto& o : {kExact, kPerceptual}) {
    std::vector<std::uint8_t> mask;
    const PixelDiff d = diff_pixels(a, b, o, &mask);
    EXPECT_EQ(d.differing, 1);
    EXPECT_EQ(d.largest_cluster, 1);
    EXPECT_EQ(d.bbox.x0, 123);
    EXPECT_EQ(d.bbox.x1, 123);
    EXPECT_EQ(d.bbox.y0, 77);
    EXPECT_EQ(d.bbox.y1, 77);
    EXPECT_NE(mask[77 * 400 + 123], 0);
    // One black pixel in a white window: SSIM = C2 / (var + C2), far below 1, and the
    // worst window contains the pixel.
    EXPECT_LT(d.min_ssim, 0.2);
    EXPECT_LE(d.ssim_x, 123);
    EXPECT_GT(d.ssim_x + 8, 123);
    EXPECT_LE(d.ssim_y, 77);
    EXPECT_GT(d.ssim_y + 8, 77);
  }
}

TEST(PixelDiff, ShiftedCurveCountsMostOfItsPixelsWithoutAntialiasingExclusion) {
  const auto a = make_figure(), b = make_figure({.curve_shift_px = 2.0});
  const PixelDiff e = diff_pixels(a, b, kExact), p = diff_pixels(a, b, kPerceptual);
  // The curve is about 360 px long and 2-3 px wide; a 2 px shift changes both of its edges.
  EXPECT_GT(e.differing, 700);
  EXPECT_GT(p.differing, 600);
  EXPECT_GT(p.largest_cluster, 100);  // one long 8-connected band
  EXPECT_LT(p.min_ssim, 0.5);
}

TEST(PixelDiff, ChangedLabel) {
  const auto a = make_figure(), b = make_figure({.label = "T 0.61 S"});
  const PixelDiff p = diff_pixels(a, b, kPerceptual);
  EXPECT_GT(p.differing, 40);
  EXPECT_GT(p.largest_cluster, 25);  // beyond the default sheet limit
  EXPECT_GE(p.bbox.y0, 12);          // inside the label's rows
  EXPECT_LE(p.bbox.y1, 12 + 14);
}

TEST(PixelDiff, SlightColourShiftIsExactChangeButBelowPerceptualThreshold) {
  const auto a = make_figure(), b = make_figure({.curve_rgb = {33, 121, 183}});
  const PixelDiff e = diff_pixels(a, b, kExact), p = diff_pixels(a, b, kPerceptual);
  EXPECT_GT(e.differing, 300);
  EXPECT_EQ(p.differing, 0);
  EXPECT_GT(p.max_yiq, 0.0);
  EXPECT_LT(p.max_yiq, 0.1);
}

TEST(PixelDiff, StrongColourShiftIsPerceptualChange) {
  const auto a = make_figure(), b = make_figure({.curve_rgb = {214, 39, 40}});  // blue -> red
  const PixelDiff p = diff_pixels(a, b, kPerceptual);
  EXPECT_GT(p.differing, 300);
  EXPECT_GT(p.largest_cluster, 100);
}

TEST(PixelDiff, DifferentSizeIsAMismatchNotACrash) {
  const auto a = make_figure(), b = make_figure({.width = 420});
  std::vector<std::uint8_t> mask{1, 2, 3};
  const PixelDiff d = diff_pixels(a, b, kExact, &mask);
  EXPECT_TRUE(d.size_mismatch);
  EXPECT_TRUE(mask.empty());
}

TEST(MinSsim, MatchesDirectEvaluation) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  image::Image a(37, 29), b(37, 29);
  for (std::size_t k = 0; k < a.rgba.size(); ++k) {
    if (k % 4 == 3) continue;
    a.rgba[k] = static_cast<std::uint8_t>(byte(rng));
    b.rgba[k] = (k % 7 == 0) ? static_cast<std::uint8_t>(byte(rng)) : a.rgba[k];
  }
  for (const int win : {2, 8, 11}) {
    const SsimResult s = min_ssim(a, b, win);
    EXPECT_NEAR(s.min_ssim, brute_min_ssim(a, b, win), 1e-9) << "window " << win;
  }
  // Differences in one region only: the banded skipping must still find the same minimum.
  const auto fa = make_figure(), fb = make_figure({.label = "T 0.61 S"});
  EXPECT_NEAR(min_ssim(fa, fb, 8).min_ssim, brute_min_ssim(fa, fb, 8), 1e-9);
}

TEST(DiffImage, MarksDifferingPixelsRed) {
  const auto a = make_figure();
  auto b = a;
  b.at(10, 10)[1] = 0;
  std::vector<std::uint8_t> mask;
  const PixelDiff d = diff_pixels(a, b, kExact, &mask);
  const image::Image img = diff_image(a, mask, d.cluster_bbox);
  EXPECT_EQ(img.at(10, 10)[0], 255);
  EXPECT_EQ(img.at(10, 10)[1], 0);
  EXPECT_EQ(img.at(200, 290)[0], img.at(200, 290)[1]);  // grey elsewhere
}

TEST(DiffImage, IndexedPictureDecodesToTheSamePixels) {
  auto a = make_figure();
  // Translucent and coloured pixels too: every branch of the fading.
  for (int x = 0; x < 40; ++x) {
    std::uint8_t* px = a.at(x, 5);
    px[0] = static_cast<std::uint8_t>(6 * x);
    px[1] = 30;
    px[2] = static_cast<std::uint8_t>(250 - 6 * x);
    px[3] = static_cast<std::uint8_t>(7 * x);
  }
  auto b = a;
  b.at(10, 10)[1] = 0;
  b.at(1, 1)[2] = 9;  // a highlight box that runs off the page's corner
  for (const bool band : {false, true}) {
    if (band) {
      for (int x = 100; x < 160; ++x) b.at(x, 200)[0] ^= 0x40;
    }
    std::vector<std::uint8_t> mask;
    const PixelDiff d = diff_pixels(a, b, kExact, &mask);
    const image::Image rgba = diff_image(a, mask, d.cluster_bbox);
    const image::IndexedImage indexed = diff_image_indexed(a, mask, d.cluster_bbox);
    const image::DecodedPng back =
        image::decode_png(image::encode_png(indexed, {}, {.filter = image::PngFilter::kNone}));
    EXPECT_TRUE(image::pixels_equal(back.image, rgba)) << (band ? "band" : "two pixels");
  }
}

}  // namespace
}  // namespace tres::compare
