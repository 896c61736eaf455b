#include "tres/render/gl_functions.hpp"

#include <string>

#include "tres/common/error.hpp"

namespace tres::render {

void GlFunctions::load(GlProcLoader loader) {
  // reinterpret_cast from void* to a function pointer is conditionally supported and is what
  // every GetProcAddress-style API requires (POSIX guarantees it).
#define TRES_GL_LOAD(type, name)                     \
  name = reinterpret_cast<type>(loader("gl" #name)); \
  if (name == nullptr) throw InternalError("OpenGL entry point gl" #name " not found in the backend");
  TRES_GL_FUNCTIONS(TRES_GL_LOAD)
#undef TRES_GL_LOAD
}

std::string_view gl_string(const GlFunctions& gl, GLenum name) {
  const auto* s = reinterpret_cast<const char*>(gl.GetString(name));
  return s == nullptr ? std::string_view() : std::string_view(s);
}

}  // namespace tres::render
