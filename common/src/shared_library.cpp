// shared_library.hpp: dlopen and dlsym with errors that say what to install.
#include "tres/common/shared_library.hpp"

#include <dlfcn.h>

#include "tres/common/error.hpp"

namespace tres {

void* open_shared_library(const std::string& name, std::string_view what, std::string_view remedy) {
  void* library = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = dlerror();
    throw InputError(
        name, "",
        "cannot open " + std::string(what) + " (" + (why != nullptr ? why : "?") + "); " + std::string(remedy));
  }
  return library;
}

void* shared_library_symbol(void* library, const std::string& name, const char* symbol, std::string_view not_found) {
  void* address = dlsym(library, symbol);
  if (address == nullptr) throw InputError(name, symbol, "not found: " + std::string(not_found));
  return address;
}

}  // namespace tres
