// libfreetype opened on first use, for the tres executable only. tres::render lays text out with
// FreeType; linked normally, libfreetype and the Brotli libraries behind it cost every tres
// process about 1.4 ms before main, a sixth of `tres --version` (docs/performance.md, "Whole
// commands"), though only the commands that draw use it. The nine entry points tres::render
// calls are defined here under their own names (FreeType's API is C) and forward to the library
// opened with dlopen the first time one is called, so the executable has no DT_NEEDED on it
// (linked with --as-needed, see CMakeLists.txt). The test programs link FreeType as usual.
//
// If tres::render starts calling another FreeType function, the link still works (that symbol
// comes from libfreetype, which is then needed at start again) and the start-up test
// (tests/cli/test_startup.cpp) fails: add the function here.

#include <ft2build.h>
#include FT_FREETYPE_H

#include <string>

#include "tres/common/shared_library.hpp"

#ifndef TRES_FREETYPE_SONAME
#define TRES_FREETYPE_SONAME "libfreetype.so.6"
#endif

namespace {

/// The entry points, typed from FreeType's own declarations (decltype is unevaluated).
struct FreetypeApi {
  decltype(&FT_Init_FreeType) init = nullptr;
  decltype(&FT_Done_FreeType) done = nullptr;
  decltype(&FT_Library_Version) library_version = nullptr;
  decltype(&FT_New_Memory_Face) new_memory_face = nullptr;
  decltype(&FT_Done_Face) done_face = nullptr;
  decltype(&FT_Set_Pixel_Sizes) set_pixel_sizes = nullptr;
  decltype(&FT_Get_Char_Index) get_char_index = nullptr;
  decltype(&FT_Load_Glyph) load_glyph = nullptr;
  decltype(&FT_Get_Kerning) get_kerning = nullptr;
};

FreetypeApi load_freetype() {
  const std::string name = TRES_FREETYPE_SONAME;
  void* lib = tres::open_shared_library(name, "the font library needed to draw text",
                                        "install FreeType (Debian: libfreetype6)");
  FreetypeApi api;
  const auto resolve = [&](auto& slot, const char* symbol) {
    tres::resolve_symbol(slot, lib, name, symbol, "not the FreeType 2 tres was built with");
  };
  resolve(api.init, "FT_Init_FreeType");
  resolve(api.done, "FT_Done_FreeType");
  resolve(api.library_version, "FT_Library_Version");
  resolve(api.new_memory_face, "FT_New_Memory_Face");
  resolve(api.done_face, "FT_Done_Face");
  resolve(api.set_pixel_sizes, "FT_Set_Pixel_Sizes");
  resolve(api.get_char_index, "FT_Get_Char_Index");
  resolve(api.load_glyph, "FT_Load_Glyph");
  resolve(api.get_kerning, "FT_Get_Kerning");
  return api;
}

/// Opened once, by the first call (a static initialised on first use: thread-safe, retried
/// after a failure), never closed.
const FreetypeApi& freetype() {
  static const FreetypeApi api = load_freetype();
  return api;
}

}  // namespace

// The definitions of FreeType's functions, as ft2build declared them (extern "C").
FT_Error FT_Init_FreeType(FT_Library* library) { return freetype().init(library); }
FT_Error FT_Done_FreeType(FT_Library library) { return freetype().done(library); }
void FT_Library_Version(FT_Library library, FT_Int* major, FT_Int* minor, FT_Int* patch) {
  freetype().library_version(library, major, minor, patch);
}
FT_Error FT_New_Memory_Face(FT_Library library, const FT_Byte* file_base, FT_Long file_size, FT_Long face_index,
                            FT_Face* face) {
  return freetype().new_memory_face(library, file_base, file_size, face_index, face);
}
FT_Error FT_Done_Face(FT_Face face) { return freetype().done_face(face); }
FT_Error FT_Set_Pixel_Sizes(FT_Face face, FT_UInt width, FT_UInt height) {
  return freetype().set_pixel_sizes(face, width, height);
}
FT_UInt FT_Get_Char_Index(FT_Face face, FT_ULong charcode) { return freetype().get_char_index(face, charcode); }
FT_Error FT_Load_Glyph(FT_Face face, FT_UInt glyph_index, FT_Int32 load_flags) {
  return freetype().load_glyph(face, glyph_index, load_flags);
}
FT_Error FT_Get_Kerning(FT_Face face, FT_UInt left_glyph, FT_UInt right_glyph, FT_UInt kern_mode, FT_Vector* kerning) {
  return freetype().get_kerning(face, left_glyph, right_glyph, kern_mode, kerning);
}
