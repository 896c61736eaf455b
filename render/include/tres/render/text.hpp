#pragma once
// Text: FreeType with DejaVu Sans, glyphs rasterised once into one 8-bit atlas and drawn as
// quads at integer pixel positions (the renderer reads the atlas with texelFetch, no
// filtering), which reproduces FreeType's coverage exactly and keeps PNGs byte-identical.
//
// Coordinates: pixels, origin top left, y down. A layout's origin is the start of the baseline.
// Sizes are in pixels (pt * dpi / 72 at the call site).
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace tres::render {

enum class FontStyle { kRegular, kBold };

/// The coverage atlas: one byte per texel, rows top-down, fixed width, grows in height.
struct GlyphAtlas {
  int width = 1024;
  int height = 0;
  std::vector<std::uint8_t> coverage;
  std::uint64_t revision = 0;  ///< bumps whenever a glyph is added (the renderer re-uploads)
};

/// One glyph's bitmap placed relative to the layout origin.
struct PlacedGlyph {
  int x = 0, y = 0;           ///< top-left of the bitmap relative to the baseline origin, px
  int width = 0, height = 0;  ///< bitmap size, px
  int atlas_x = 0, atlas_y = 0;
};

struct TextLayout {
  std::vector<PlacedGlyph> glyphs;
  int advance = 0;  ///< pen advance over the whole string, px (what "width" means for alignment)
  int ascent = 0;   ///< the face's ascender at this size, px (positive up)
  int descent = 0;  ///< the face's descender, px (positive down)
};

/// Where the fonts come from; defaults are Debian's fonts-dejavu-core paths, or
/// $TRES_FONT_DIR/DejaVuSans.ttf and DejaVuSans-Bold.ttf when that is set.
struct FontFiles {
  std::filesystem::path regular;
  std::filesystem::path bold;
};
[[nodiscard]] FontFiles default_font_files();

class TextEngine {
 public:
  /// Loads both faces. Throws tres::InputError naming a font file that is missing or unreadable.
  explicit TextEngine(const FontFiles& files = default_font_files());
  TextEngine(const TextEngine&) = delete;
  TextEngine& operator=(const TextEngine&) = delete;
  ~TextEngine();

  /// Lays out one line of UTF-8 text (kerning applied, every glyph on an integer pixel).
  /// Code points the font lacks are drawn as its .notdef box.
  [[nodiscard]] TextLayout layout(std::string_view utf8, int size_px, FontStyle style = FontStyle::kRegular);
  /// The advance of `utf8` in pixels (same numbers as layout().advance).
  [[nodiscard]] int measure(std::string_view utf8, int size_px, FontStyle style = FontStyle::kRegular);

  [[nodiscard]] const GlyphAtlas& atlas() const noexcept { return atlas_; }
  /// "freetype=2.12.1; DejaVuSans.ttf=<fnv1a64>; DejaVuSans-Bold.ttf=<fnv1a64>": what in the
  /// text path can change pixels, for the stack fingerprint.
  [[nodiscard]] std::string fingerprint() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  GlyphAtlas atlas_;
};

/// Decodes UTF-8 into code points; malformed bytes become U+FFFD.
[[nodiscard]] std::vector<char32_t> decode_utf8(std::string_view utf8);

}  // namespace tres::render
