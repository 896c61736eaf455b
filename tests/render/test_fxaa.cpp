// The animation's cheap antialiasing (Antialias::kFxaa, render/src/fxaa.cpp) and the frame
// writer thread (render/src/frame_writer.hpp): edges get intermediate colours, flat regions
// and glyphs keep theirs exactly, two renders are byte-identical; jobs run in order, at most
// `depth` outstanding, and an exception reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "../../render/src/frame_writer.hpp"
#include "../../render/src/fxaa.hpp"
#include "tres/render/renderer.hpp"
#include "tres/render/text.hpp"

using namespace tres::render;
namespace image = tres::image;

namespace {

Renderer& shared_renderer() {
  static Renderer renderer;
  return renderer;
}

// A dark triangle with a slanted edge on a white background, in clip coordinates: its
// hypotenuse crosses pixel rows at a shallow angle, the worst case for aliasing.
std::vector<MeshVertex> slanted_triangle() {
  const auto v = [](float x, float y) { return MeshVertex{{x, y, 0.0F, 1.0F}, {30, 40, 50, 255}}; };
  return {v(-0.8F, -0.8F), v(0.8F, -0.8F), v(-0.8F, 0.1F)};
}

/// Pixels whose red channel is strictly between the triangle's (30) and the background's (255).
int intermediate(const image::Image& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) n += (img.at(x, y)[0] > 30 && img.at(x, y)[0] < 255) ? 1 : 0;
  }
  return n;
}

RenderOptions options(Antialias aa) {
  RenderOptions o;
  o.width_px = 160;
  o.height_px = 90;
  o.samples = 1;
  o.antialias = aa;
  return o;
}

}  // namespace

TEST(Fxaa, SmoothsTheEdgeAndLeavesFlatRegions) {
  const std::vector<MeshVertex> tri = slanted_triangle();
  const GlyphAtlas atlas;
  const DrawList none;
  const image::Image aliased = shared_renderer().render({}, tri, none, atlas, options(Antialias::kMsaa));
  const image::Image smooth = shared_renderer().render({}, tri, none, atlas, options(Antialias::kFxaa));
  EXPECT_EQ(intermediate(aliased), 0) << "one sample per pixel: two colours only";
  // The hypotenuse spans 128 px across and about 40 rows: FXAA blends a pixel or two per column.
  EXPECT_GT(intermediate(smooth), 100);
  EXPECT_LT(intermediate(smooth), 600);
  // Far from the edges every pixel is as drawn: the background corner, the triangle's inside.
  EXPECT_EQ(smooth.at(150, 5)[0], 255);
  EXPECT_EQ(smooth.at(40, 70)[0], 30);
  EXPECT_EQ(smooth.at(40, 70)[2], 50);
}

TEST(Fxaa, TwoRendersAreByteIdentical) {
  const std::vector<MeshVertex> tri = slanted_triangle();
  const GlyphAtlas atlas;
  const DrawList none;
  const image::Image a = shared_renderer().render({}, tri, none, atlas, options(Antialias::kFxaa));
  image::Image b;
  shared_renderer().render_into(b, {}, tri, none, atlas, options(Antialias::kFxaa));
  shared_renderer().render_into(b, {}, tri, none, atlas, options(Antialias::kFxaa));  // reused buffer
  EXPECT_TRUE(image::pixels_equal(a, b));
}

TEST(Fxaa, GlyphPixelsStayAsFreeTypeDrewThem) {
  TextEngine text;
  DrawList list;
  list.fill_rect({0, 0, 160, 90}, rgb(0x101418));
  list.text(text, {8, 40}, "Wq 0.36 s", {.size_px = 18, .color = rgb(0xFFFFFF)});
  const std::vector<MeshVertex> tri = slanted_triangle();
  const image::Image plain = shared_renderer().render({}, tri, list, text.atlas(), options(Antialias::kMsaa));
  const image::Image smooth = shared_renderer().render({}, tri, list, text.atlas(), options(Antialias::kFxaa));
  // The text's pixels (lighter than the dark panel) are the same in both.
  int text_pixels = 0, changed = 0;
  for (int y = 20; y < 50; ++y) {
    for (int x = 0; x < 120; ++x) {
      if (plain.at(x, y)[0] <= 0x10) continue;
      ++text_pixels;
      changed += plain.at(x, y)[0] != smooth.at(x, y)[0] ? 1 : 0;
    }
  }
  EXPECT_GT(text_pixels, 100);
  EXPECT_EQ(changed, 0);
}

TEST(Fxaa, DirectOnAnImageKeepsMaskedPixels) {
  image::Image img(8, 8, 0xFFFFFFFFU);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < y; ++x) {
      std::uint8_t* p = img.at(x, y);
      p[0] = p[1] = p[2] = 0;
    }
  }
  image::Image masked = img, free = img;
  FxaaScratch scratch;
  const std::vector<std::uint8_t> keep(64, 1);
  fxaa_in_place(masked, keep, scratch);
  fxaa_in_place(free, {}, scratch);
  EXPECT_TRUE(image::pixels_equal(masked, img));
  EXPECT_FALSE(image::pixels_equal(free, img));
}

TEST(FrameWriter, RunsJobsInOrderWithAtMostDepthOutstanding) {
  std::vector<int> order;
  std::atomic<int> running{0}, most{0};
  {
    FrameWriter writer(2);
    for (int k = 0; k < 50; ++k) {
      writer.submit([&, k] {
        const int now = ++running;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {}
        order.push_back(k);
        --running;
      });
    }
    writer.wait();
  }
  ASSERT_EQ(order.size(), 50U);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(order[static_cast<std::size_t>(k)], k);
  EXPECT_EQ(most.load(), 1) << "one writer thread";
}

TEST(FrameWriter, AnExceptionReachesTheCaller) {
  FrameWriter writer(2);
  writer.submit([] { throw std::runtime_error("pipe gone"); });
  EXPECT_THROW(writer.wait(), std::runtime_error);
}
