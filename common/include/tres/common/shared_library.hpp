#pragma once
// Shared libraries opened on first use with dlopen: OSMesa (render/src/gl_context_osmesa.cpp),
// assimp and FreeType (cli/assimp_on_demand.cpp, cli/freetype_on_demand.cpp). Each of those keeps
// its entry points in a struct made once by a function-local static; this is what they share:
// opening the library and resolving a symbol, with errors that name the library and say what to
// install (tres::InputError: an installation problem, like a missing font, not a bug in tres).
// Libraries are never closed: Mesa and LLVM keep process-wide state that does not survive dlclose.
#include <string>
#include <string_view>

namespace tres {

/// dlopen(name, RTLD_NOW | RTLD_LOCAL). Throws tres::InputError(name) "cannot open `what`
/// (dlerror's reason); `remedy`" when it cannot.
[[nodiscard]] void* open_shared_library(const std::string& name, std::string_view what, std::string_view remedy);

/// dlsym(library, symbol). Throws tres::InputError(name, symbol) "not found: `not_found`".
[[nodiscard]] void* shared_library_symbol(void* library, const std::string& name, const char* symbol,
                                          std::string_view not_found);

/// shared_library_symbol into a typed function pointer (POSIX guarantees that a void* from dlsym
/// converts to one).
template <class Function>
void resolve_symbol(Function& slot, void* library, const std::string& name, const char* symbol,
                    std::string_view not_found) {
  slot = reinterpret_cast<Function>(shared_library_symbol(library, name, symbol, not_found));
}

}  // namespace tres
