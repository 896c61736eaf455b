// The animation's default antialiasing (Antialias::kFxaa) on the golden frame's scene: the
// same bytes from two renders and from a second context, and close to the 4x MSAA frame.
#include <gtest/gtest.h>

#include <cstdlib>

#include "anim_fixture.hpp"
#include "tres/image/image.hpp"
#include "tres/render/animation.hpp"
#include "tres/render/sheets.hpp"

using namespace tres::render;
using namespace tres::render::test_support;
namespace image = tres::image;

namespace {

image::Image frame(FigureMaker& maker, Antialias aa) {
  BoxScene box("aircraft");
  SceneRenderer r(maker.renderer(), maker.text(), box.library);
  return r.render(build_scene(mid_escape_state(), box.setup), {640, 360, 4, aa});
}

}  // namespace

TEST(FxaaFrame, IsTheAnimationDefault) { EXPECT_EQ(AnimationOptions{}.antialias, Antialias::kFxaa); }

TEST(FxaaFrame, DeterministicAcrossRendersAndContexts) {
  FigureMaker one;
  const image::Image a = frame(one, Antialias::kFxaa);
  const image::Image b = frame(one, Antialias::kFxaa);
  EXPECT_TRUE(image::pixels_equal(a, b));
  FigureMaker two;
  EXPECT_EQ(image::pixel_hash(frame(two, Antialias::kFxaa)), image::pixel_hash(a));
}

TEST(FxaaFrame, CloseToTheMsaaFrame) {
  FigureMaker maker;
  const image::Image fxaa = frame(maker, Antialias::kFxaa);
  const image::Image msaa = frame(maker, Antialias::kMsaa);
  ASSERT_EQ(fxaa.rgba.size(), msaa.rgba.size());
  // Only edge pixels may differ: measured 0.86 % of the pixels by more than 8 levels in a
  // channel (2026-12-16); the bound leaves room, a broken pass (a shifted or blurred frame)
  // differs on far more.
  std::size_t differ = 0;
  for (std::size_t i = 0; i + 3 < fxaa.rgba.size(); i += 4) {
    bool d = false;
    for (int c = 0; c < 3; ++c) d = d || std::abs(fxaa.rgba[i + c] - msaa.rgba[i + c]) > 8;
    differ += d ? 1 : 0;
  }
  const double share = static_cast<double>(differ) / static_cast<double>(fxaa.rgba.size() / 4);
  std::cout << "pixels differing by more than 8 levels: " << 100.0 * share << " %\n";
  EXPECT_LT(share, 0.05);
}
