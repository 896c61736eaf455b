// Text: metrics, kerning, Greek/degree/minus glyphs present, glyph pixels on the grid.
#include <gtest/gtest.h>

#include "tres/render/renderer.hpp"
#include "tres/render/text.hpp"

using namespace tres::render;

namespace {
TextEngine& engine() {
  static TextEngine e;
  return e;
}
}  // namespace

TEST(Text, DecodesUtf8) {
  EXPECT_EQ(decode_utf8("a°θ−"), (std::vector<char32_t>{U'a', U'\u00B0', U'\u03B8', U'\u2212'}));
  EXPECT_EQ(decode_utf8("\xC3"), (std::vector<char32_t>{U'\uFFFD'}));  // truncated sequence
}

TEST(Text, MetricsAtTwentyPixels) {
  const TextLayout l = engine().layout("H", 20);
  ASSERT_EQ(l.glyphs.size(), 1U);
  // DejaVu Sans: ascender 0.928 em, descender 0.236 em; "H" cap height 0.729 em, advance 0.752 em.
  EXPECT_NEAR(l.ascent, 19, 1);
  EXPECT_NEAR(l.descent, 5, 1);
  EXPECT_NEAR(l.glyphs[0].height, 15, 1);
  EXPECT_NEAR(l.advance, 15, 1);
  EXPECT_EQ(l.glyphs[0].y, -l.glyphs[0].height);  // sits on the baseline
  // Advances add up, with kerning pulling "AV" together.
  EXPECT_EQ(engine().measure("HH", 20), 2 * engine().measure("H", 20));
  EXPECT_LT(engine().measure("AV", 40), engine().measure("A", 40) + engine().measure("V", 40));
}

TEST(Text, GreekDegreeAndMinusAreRealGlyphs) {
  // A missing glyph would come back as .notdef (index 0), the same box for every code point.
  const TextLayout theta = engine().layout("θ", 30);
  const TextLayout psi = engine().layout("ψ", 30);
  const TextLayout degree = engine().layout("°", 30);
  const TextLayout minus = engine().layout("−", 30);
  ASSERT_EQ(theta.glyphs.size(), 1U);
  ASSERT_EQ(psi.glyphs.size(), 1U);
  ASSERT_EQ(degree.glyphs.size(), 1U);
  ASSERT_EQ(minus.glyphs.size(), 1U);
  EXPECT_NE(theta.glyphs[0].atlas_x + 10000 * theta.glyphs[0].atlas_y,
            psi.glyphs[0].atlas_x + 10000 * psi.glyphs[0].atlas_y);
  EXPECT_LT(degree.glyphs[0].height, degree.glyphs[0].width + 3);  // a small ring above the baseline
  EXPECT_LT(degree.glyphs[0].y, -10);
  EXPECT_LE(minus.glyphs[0].height, 3);  // a bar, not a box
  EXPECT_GT(minus.glyphs[0].width, 10);
}

TEST(Text, RenderedCoverageEqualsTheAtlas) {
  static Renderer renderer;
  DrawList list;
  const Rect box = list.text(engine(), {10.4, 40.6}, "θ", {.size_px = 30, .color = rgb(0x000000)});
  EXPECT_EQ(box.x0, 10.0);  // snapped to whole pixels
  const auto img = renderer.render(list, engine().atlas(), {.width_px = 64, .height_px = 64});
  const TextLayout l = engine().layout("θ", 30);
  const PlacedGlyph& g = l.glyphs[0];
  const GlyphAtlas& atlas = engine().atlas();
  int dark = 0;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const int cov = atlas.coverage[static_cast<std::size_t>((g.atlas_y + y) * atlas.width + g.atlas_x + x)];
      const int px = img.at(10 + g.x + x, 41 + g.y + y)[0];
      // Black on white blended by coverage: 255 - coverage, within rounding.
      EXPECT_NEAR(px, 255 - cov, 1) << x << "," << y;
      dark += cov > 128 ? 1 : 0;
    }
  }
  EXPECT_GT(dark, 20);
  EXPECT_EQ(img.at(5, 5)[0], 255);
}

TEST(Text, FingerprintNamesFreetypeAndFonts) {
  const std::string f = engine().fingerprint();
  EXPECT_NE(f.find("freetype=2."), std::string::npos) << f;
  EXPECT_NE(f.find("DejaVuSans.ttf="), std::string::npos) << f;
  EXPECT_NE(f.find("DejaVuSans-Bold.ttf="), std::string::npos) << f;
}
