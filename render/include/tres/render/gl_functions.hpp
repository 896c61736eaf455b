#pragma once
// Our own table of OpenGL entry points. Every GL call in tres goes through a GlFunctions filled
// from the active backend's GetProcAddress: nothing is linked against libGL/libOSMesa symbols,
// so which library answers never depends on link order (docs/rendering-stack.md, "Link-order trap").
// Only the 3.3 core entry points the renderer uses are listed; add one line to add one.
#include <GL/glcorearb.h>

#include <string_view>

namespace tres::render {

// GL 1.1 entry points: glcorearb.h skips their typedefs when <GL/gl.h> came first (osmesa.h
// includes it), so they are spelled out here.
using PfnGlGenTextures = void(APIENTRYP)(GLsizei n, GLuint* textures);
using PfnGlDeleteTextures = void(APIENTRYP)(GLsizei n, const GLuint* textures);
using PfnGlBindTexture = void(APIENTRYP)(GLenum target, GLuint texture);
using PfnGlDrawArrays = void(APIENTRYP)(GLenum mode, GLint first, GLsizei count);

// X(pointer type, name without the "gl" prefix)
#define TRES_GL_FUNCTIONS(X)                                                 \
  X(PFNGLGETSTRINGPROC, GetString)                                           \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                       \
  X(PFNGLGETERRORPROC, GetError)                                             \
  X(PFNGLVIEWPORTPROC, Viewport)                                             \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                         \
  X(PFNGLCLEARPROC, Clear)                                                   \
  X(PFNGLENABLEPROC, Enable)                                                 \
  X(PFNGLDISABLEPROC, Disable)                                               \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                           \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                           \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                         \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                           \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                       \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                         \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                         \
  X(PFNGLFINISHPROC, Finish)                                                 \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                               \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                         \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                               \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)               \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                 \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                             \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                       \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                             \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                       \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                               \
  X(PfnGlGenTextures, GenTextures)                                           \
  X(PfnGlDeleteTextures, DeleteTextures)                                     \
  X(PfnGlBindTexture, BindTexture)                                           \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                   \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                         \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                   \
  X(PFNGLCREATESHADERPROC, CreateShader)                                     \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                     \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                   \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                       \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                             \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                     \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                   \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                     \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                       \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                     \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                           \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                   \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                         \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                           \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                           \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                               \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                         \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                               \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                         \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                   \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                         \
  X(PFNGLBUFFERDATAPROC, BufferData)                                         \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                       \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)               \
  X(PfnGlDrawArrays, DrawArrays)

/// Resolves one entry point by its full name ("glClear"); returns null when absent.
using GlProcLoader = void* (*)(const char* name);

struct GlFunctions {
#define TRES_GL_DECLARE(type, name) type name = nullptr;
  TRES_GL_FUNCTIONS(TRES_GL_DECLARE)
#undef TRES_GL_DECLARE

  /// Fills every entry from `loader`; throws tres::InternalError naming the first one missing.
  void load(GlProcLoader loader);
};

/// glGetString(name) as text ("" when the driver returns null).
[[nodiscard]] std::string_view gl_string(const GlFunctions& gl, GLenum name);

}  // namespace tres::render
