// FreeType faces (RAII), the glyph cache and the shelf-packed atlas.
#include "tres/render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdlib>
#include <fstream>
#include <tuple>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/hash.hpp"

namespace tres::render {
namespace {

struct LibraryDeleter {
  void operator()(FT_Library lib) const noexcept { FT_Done_FreeType(lib); }
};
struct FaceDeleter {
  void operator()(FT_Face face) const noexcept { FT_Done_Face(face); }
};
using LibraryPtr = std::unique_ptr<std::remove_pointer_t<FT_Library>, LibraryDeleter>;
using FacePtr = std::unique_ptr<std::remove_pointer_t<FT_Face>, FaceDeleter>;

constexpr int kAtlasPadding = 1;  // one empty texel between glyphs: no bleeding if ever sampled

struct CachedGlyph {
  PlacedGlyph bitmap;  // x = bitmap_left, y = -bitmap_top (relative to the pen on the baseline)
  int advance = 0;     // hinted advance, px
  FT_UInt index = 0;
};

struct LoadedFace {
  FacePtr face;
  std::string file_name;
  std::string file_hash;
  std::string bytes;  // FreeType reads the font from this memory for the face's lifetime
};

}  // namespace

struct TextEngine::Impl {
  LibraryPtr library;
  LoadedFace faces[2];
  int current_size[2] = {0, 0};
  std::map<std::tuple<int, int, char32_t>, CachedGlyph> cache;  // (style, size, code point)
  // Shelf packer state.
  int shelf_x = 0, shelf_y = 0, shelf_height = 0;

  LoadedFace& face(FontStyle style) { return faces[style == FontStyle::kBold ? 1 : 0]; }

  void set_size(FontStyle style, int size_px) {
    const int i = style == FontStyle::kBold ? 1 : 0;
    if (current_size[i] == size_px) return;
    if (FT_Set_Pixel_Sizes(faces[i].face.get(), 0, static_cast<FT_UInt>(size_px)) != 0) {
      throw InternalError(fmt::format("FreeType: cannot set {} px on {}", size_px, faces[i].file_name));
    }
    current_size[i] = size_px;
  }

  const CachedGlyph& glyph(GlyphAtlas& atlas, FontStyle style, int size_px, char32_t code) {
    const auto key = std::make_tuple(style == FontStyle::kBold ? 1 : 0, size_px, code);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
    set_size(style, size_px);
    FT_Face ft = face(style).face.get();
    CachedGlyph g;
    g.index = FT_Get_Char_Index(ft, code);
    // LIGHT hinting snaps vertically only; rendered at 8 bits, exactly what the atlas stores.
    if (FT_Load_Glyph(ft, g.index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) {
      throw InternalError(fmt::format("FreeType: cannot render U+{:04X}", static_cast<unsigned>(code)));
    }
    const FT_GlyphSlot slot = ft->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
    g.bitmap.x = slot->bitmap_left;
    g.bitmap.y = -slot->bitmap_top;
    g.bitmap.width = static_cast<int>(bm.width);
    g.bitmap.height = static_cast<int>(bm.rows);
    if (g.bitmap.width > 0 && g.bitmap.height > 0) {
      if (shelf_x + g.bitmap.width + kAtlasPadding > atlas.width) {
        shelf_x = 0;
        shelf_y += shelf_height + kAtlasPadding;
        shelf_height = 0;
      }
      g.bitmap.atlas_x = shelf_x;
      g.bitmap.atlas_y = shelf_y;
      shelf_x += g.bitmap.width + kAtlasPadding;
      shelf_height = std::max(shelf_height, g.bitmap.height);
      const int needed = shelf_y + shelf_height;
      if (needed > atlas.height) {
        atlas.height = std::max(needed, atlas.height * 2 == 0 ? 256 : atlas.height * 2);
        atlas.coverage.resize(static_cast<std::size_t>(atlas.width) * static_cast<std::size_t>(atlas.height), 0);
      }
      for (int row = 0; row < g.bitmap.height; ++row) {
        const unsigned char* src = bm.buffer + static_cast<std::ptrdiff_t>(row) * bm.pitch;
        std::uint8_t* dst = atlas.coverage.data() +
                            static_cast<std::size_t>(g.bitmap.atlas_y + row) * static_cast<std::size_t>(atlas.width) +
                            static_cast<std::size_t>(g.bitmap.atlas_x);
        std::copy(src, src + g.bitmap.width, dst);
      }
      ++atlas.revision;
    }
    return cache.emplace(key, g).first->second;
  }
};

std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xE0) == 0xC0) {
      cp = c & 0x1F;
      extra = 1;
    } else if ((c & 0xF0) == 0xE0) {
      cp = c & 0x0F;
      extra = 2;
    } else if ((c & 0xF8) == 0xF0) {
      cp = c & 0x07;
      extra = 3;
    } else {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    if (i + static_cast<std::size_t>(extra) >= s.size()) {  // truncated sequence at the end
      out.push_back(U'\uFFFD');
      break;
    }
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((cc & 0xC0) != 0x80) {
        ok = false;
        break;
      }
      cp = (cp << 6) | (cc & 0x3F);
    }
    if (!ok) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

FontFiles default_font_files() {
  std::filesystem::path dir = "/usr/share/fonts/truetype/dejavu";
  if (const char* env = std::getenv("TRES_FONT_DIR"); env != nullptr && *env != '\0') dir = env;
  return {dir / "DejaVuSans.ttf", dir / "DejaVuSans-Bold.ttf"};
}

TextEngine::TextEngine(const FontFiles& files) : impl_(std::make_unique<Impl>()) {
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib) != 0) throw InternalError("FreeType: cannot initialise the library");
  impl_->library.reset(lib);
  const std::filesystem::path paths[2] = {files.regular, files.bold};
  for (int i = 0; i < 2; ++i) {
    LoadedFace& lf = impl_->faces[i];
    std::ifstream in(paths[i], std::ios::binary | std::ios::ate);
    if (!in) {
      throw InputError(paths[i].string(), "", "cannot open the font (install fonts-dejavu-core or set TRES_FONT_DIR)");
    }
    lf.bytes.resize(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)));
    in.seekg(0);
    in.read(lf.bytes.data(), static_cast<std::streamsize>(lf.bytes.size()));
    if (!in) throw InputError(paths[i].string(), "", "cannot read the font");
    FT_Face face = nullptr;
    if (FT_New_Memory_Face(lib, reinterpret_cast<const FT_Byte*>(lf.bytes.data()),
                           static_cast<FT_Long>(lf.bytes.size()), 0, &face) != 0) {
      throw InputError(paths[i].string(), "", "not a font FreeType can read");
    }
    lf.face.reset(face);
    lf.file_name = paths[i].filename().string();
    lf.file_hash = hash_hex(lf.bytes);
  }
}

TextEngine::~TextEngine() {
  // Faces before the library that owns them.
  if (impl_) {
    for (auto& f : impl_->faces) f.face.reset();
  }
}

TextLayout TextEngine::layout(std::string_view utf8, int size_px, FontStyle style) {
  TextLayout out;
  impl_->set_size(style, size_px);
  FT_Face ft = impl_->face(style).face.get();
  out.ascent = static_cast<int>((ft->size->metrics.ascender + 32) >> 6);
  out.descent = static_cast<int>((-ft->size->metrics.descender + 32) >> 6);
  const bool kerning = FT_HAS_KERNING(ft);
  int pen = 0;
  FT_UInt previous = 0;
  for (const char32_t cp : decode_utf8(utf8)) {
    const CachedGlyph& g = impl_->glyph(atlas_, style, size_px, cp);
    if (kerning && previous != 0 && g.index != 0) {
      impl_->set_size(style, size_px);
      FT_Vector k{};
      FT_Get_Kerning(ft, previous, g.index, FT_KERNING_DEFAULT, &k);  // grid-fitted, whole pixels
      pen += static_cast<int>(k.x >> 6);
    }
    if (g.bitmap.width > 0) {
      PlacedGlyph p = g.bitmap;
      p.x += pen;
      out.glyphs.push_back(p);
    }
    pen += g.advance;
    previous = g.index;
  }
  out.advance = pen;
  return out;
}

int TextEngine::measure(std::string_view utf8, int size_px, FontStyle style) {
  return layout(utf8, size_px, style).advance;
}

std::string TextEngine::fingerprint() const {
  FT_Int major = 0, minor = 0, patch = 0;
  FT_Library_Version(impl_->library.get(), &major, &minor, &patch);
  return fmt::format("freetype={}.{}.{}; {}={}; {}={}", major, minor, patch, impl_->faces[0].file_name,
                     impl_->faces[0].file_hash, impl_->faces[1].file_name, impl_->faces[1].file_hash);
}

}  // namespace tres::render
