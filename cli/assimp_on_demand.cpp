// libassimp opened on first use, for the tres executable only. tres::assets reads the 3-D
// models with assimp; linked normally, libassimp (10 MB, 42,000 relocations, 58 static
// initialisers, with libdraco and libminizip behind it) cost every tres process about 10 ms
// before main, which is all of `tres --version`'s budget (docs/performance.md, "Whole
// commands"). The five assimp entry points tres::assets calls are defined here under their
// own (Itanium-mangled) names and forward to the library opened with dlopen the first time
// one is called, so the executable has no DT_NEEDED on it (linked with --as-needed, see
// CMakeLists.txt). The test programs link assimp as usual.
//
// If tres::assets starts calling another assimp function, the link still works (that symbol
// comes from libassimp, which is then needed at start again) and the start-up test
// (tests/cli/test_startup.cpp) fails: add the function here.

#include <cstdlib>
#include <string>

#include "tres/common/shared_library.hpp"

#ifndef TRES_ASSIMP_SONAME
#define TRES_ASSIMP_SONAME "libassimp.so.5"
#endif

namespace {

// The entry points as the Itanium C++ ABI calls them: a member function takes `this` first.
struct AssimpApi {
  void (*importer_construct)(void* self) = nullptr;                                  // Importer::Importer()
  void (*importer_destroy)(void* self) = nullptr;                                    // Importer::~Importer()
  const void* (*read_file)(void* self, const char* file, unsigned flags) = nullptr;  // Importer::ReadFile
  const char* (*error_string)(const void* self) = nullptr;                           // Importer::GetErrorString
  int (*material_color)(const void* material, const char* key, unsigned type, unsigned index, void* out) = nullptr;
};

AssimpApi load_assimp() {
  const std::string name = TRES_ASSIMP_SONAME;
  void* lib = tres::open_shared_library(name, "the 3-D model library", "install assimp (Debian: libassimp5)");
  AssimpApi api;
  const auto resolve = [&](auto& slot, const char* symbol) {
    tres::resolve_symbol(slot, lib, name, symbol, "not the assimp 5 tres was built with");
  };
  resolve(api.importer_construct, "_ZN6Assimp8ImporterC1Ev");
  resolve(api.importer_destroy, "_ZN6Assimp8ImporterD1Ev");
  resolve(api.read_file, "_ZN6Assimp8Importer8ReadFileEPKcj");
  resolve(api.error_string, "_ZNK6Assimp8Importer14GetErrorStringEv");
  resolve(api.material_color, "aiGetMaterialColor");
  return api;
}

/// Opened once, by the first call (a static initialised on first use: thread-safe, retried
/// after a failure), never closed.
const AssimpApi& assimp() {
  static const AssimpApi api = load_assimp();
  return api;
}

}  // namespace

// The definitions under the library's symbol names. No assimp header is included: the
// declarations would clash with these, and only the calling convention matters here.
extern "C" {
void tres_assimp_importer_construct(void* self) __asm__("_ZN6Assimp8ImporterC1Ev");
void tres_assimp_importer_destroy(void* self) __asm__("_ZN6Assimp8ImporterD1Ev");
const void* tres_assimp_read_file(void* self, const char* file,
                                  unsigned flags) __asm__("_ZN6Assimp8Importer8ReadFileEPKcj");
const char* tres_assimp_error_string(const void* self) __asm__("_ZNK6Assimp8Importer14GetErrorStringEv");
int tres_assimp_material_color(const void* material, const char* key, unsigned type, unsigned index,
                               void* out) __asm__("aiGetMaterialColor");

void tres_assimp_importer_construct(void* self) { assimp().importer_construct(self); }
void tres_assimp_importer_destroy(void* self) { assimp().importer_destroy(self); }
const void* tres_assimp_read_file(void* self, const char* file, unsigned flags) {
  return assimp().read_file(self, file, flags);
}
const char* tres_assimp_error_string(const void* self) { return assimp().error_string(self); }
int tres_assimp_material_color(const void* material, const char* key, unsigned type, unsigned index, void* out) {
  return assimp().material_color(material, key, type, index, out);
}
}
