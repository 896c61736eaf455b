// The GL side of the 2-D renderer: one program, one vertex buffer, one atlas texture, and
// framebuffer objects sized to the image. Everything goes through the GlFunctions table.
#include "tres/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fmt/format.h>

#include "fxaa.hpp"
#include "tres/common/error.hpp"
#include "tres/common/hash.hpp"
#include "tres/common/huge_page_heap.hpp"

namespace tres::render {
namespace {

// `shape` and `mode` are per primitive, hence flat. Positions are in top-down pixels; the
// vertex shader flips y into GL's bottom-up NDC, the fragment shader flips gl_FragCoord back.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_shape;
layout(location = 2) in vec2 a_param;
layout(location = 3) in vec4 a_clip;
layout(location = 4) in vec4 a_color;
uniform vec2 u_size;
flat out vec4 v_shape;
flat out vec2 v_param;
flat out vec4 v_clip;
flat out vec4 v_color;
void main() {
  v_shape = a_shape;
  v_param = a_param;
  v_clip = a_clip;
  v_color = a_color;
  gl_Position = vec4(a_pos.x / u_size.x * 2.0 - 1.0, 1.0 - a_pos.y / u_size.y * 2.0, 0.0, 1.0);
}
)";

// mode 0: solid fill. mode 1: capsule from shape.xy to shape.zw of half width param.x, coverage
// from the distance of the pixel centre to the segment (1 px ramp). mode 2: glyph; the quad's
// top-left pixel is shape.zw and maps to atlas texel shape.xy, read unfiltered.
constexpr const char* kFragmentShader = R"(#version 330 core
flat in vec4 v_shape;
flat in vec2 v_param;
flat in vec4 v_clip;
flat in vec4 v_color;
uniform vec2 u_size;
uniform sampler2D u_atlas;
out vec4 o_color;
void main() {
  vec2 p = vec2(gl_FragCoord.x, u_size.y - gl_FragCoord.y);
  if (p.x < v_clip.x || p.y < v_clip.y || p.x > v_clip.z || p.y > v_clip.w) discard;
  float coverage = 1.0;
  if (v_param.y > 1.5) {
    ivec2 texel = ivec2(v_shape.xy) + ivec2(floor(p)) - ivec2(v_shape.zw);
    coverage = texelFetch(u_atlas, texel, 0).r;
  } else if (v_param.y > 0.5) {
    vec2 a = v_shape.xy;
    vec2 ab = v_shape.zw - a;
    float t = clamp(dot(p - a, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
    float d = length(p - (a + t * ab));
    coverage = clamp(v_param.x + 0.5 - d, 0.0, 1.0);
  }
  if (coverage <= 0.0) discard;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

// The 3-D pass: positions arrive in clip coordinates (projected on the CPU in double
// precision), colours already lit. Colour is interpolated so a sky gradient works; faces of
// one flat colour stay flat.
constexpr const char* kMeshVertexShader = R"(#version 330 core
layout(location = 0) in vec4 a_clip;
layout(location = 1) in vec4 a_color;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = a_clip;
}
)";

constexpr const char* kMeshFragmentShader = R"(#version 330 core
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
)";

GLuint compile(const GlFunctions& gl, GLenum kind, const char* source) {
  const GLuint shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    char log[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof(log), nullptr, log);
    gl.DeleteShader(shader);
    throw InternalError(std::string("renderer: shader does not compile: ") + log);
  }
  return shader;
}

GLuint link(const GlFunctions& gl, const char* vertex_source, const char* fragment_source) {
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, fragment_source);
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, vs);
  gl.AttachShader(program, fs);
  gl.LinkProgram(program);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == 0) {
    char log[2048] = {};
    gl.GetProgramInfoLog(program, sizeof(log), nullptr, log);
    gl.DeleteProgram(program);
    throw InternalError(std::string("renderer: program does not link: ") + log);
  }
  return program;
}

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<GlContext> context;
  GLuint program = 0, vao = 0, vbo = 0, atlas_texture = 0;
  GLuint mesh_program = 0, mesh_vao = 0, mesh_vbo = 0;
  GLint u_size = -1, u_atlas = -1;
  std::uint64_t atlas_revision = ~std::uint64_t{0};
  int atlas_height = -1;
  // Framebuffers for the current size: `resolved` is what is read back; `msaa` only when samples > 1.
  int fb_width = 0, fb_height = 0, fb_samples = 0;
  // A depth buffer only once a 3-D pass needs one: the 2-D path never enables the depth test,
  // and llvmpipe zeroes every renderbuffer it allocates (a 1700 x 2200 depth buffer is 15 MB of
  // fresh pages, a fifth of a cold sheet's page faults).
  bool fb_depth = false;
  GLuint resolved_fbo = 0, resolved_rb = 0, resolved_depth = 0, msaa_fbo = 0, msaa_rb = 0, msaa_depth = 0;
  // Kept from frame to frame: the FXAA pass's buffers, its mask of glyph pixels, a row.
  FxaaScratch fxaa;
  std::vector<std::uint8_t> glyph_mask, row_scratch;

  /// One byte per pixel, non-zero inside a glyph quad of `glyphs` (two triangles per glyph,
  /// positions in top-down pixels), which the FXAA pass leaves alone.
  static void mark_glyphs(std::vector<std::uint8_t>& glyph_mask, const std::vector<Vertex>& glyphs, int w, int h) {
    glyph_mask.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    for (std::size_t q = 0; q + 6 <= glyphs.size(); q += 6) {
      float x0 = glyphs[q].x, x1 = x0, y0 = glyphs[q].y, y1 = y0;
      for (std::size_t k = q + 1; k < q + 6; ++k) {
        x0 = std::min(x0, glyphs[k].x);
        x1 = std::max(x1, glyphs[k].x);
        y0 = std::min(y0, glyphs[k].y);
        y1 = std::max(y1, glyphs[k].y);
      }
      const int ix0 = std::max(0, static_cast<int>(std::floor(x0))), ix1 = std::min(w, static_cast<int>(std::ceil(x1)));
      const int iy0 = std::max(0, static_cast<int>(std::floor(y0))), iy1 = std::min(h, static_cast<int>(std::ceil(y1)));
      for (int y = iy0; y < iy1; ++y) {
        if (ix1 > ix0)
          std::memset(glyph_mask.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + ix0, 1,
                      static_cast<std::size_t>(ix1 - ix0));
      }
    }
  }

  [[nodiscard]] const GlFunctions& gl() const { return context->gl(); }

  void release_framebuffers() {
    const GlFunctions& g = gl();
    if (resolved_fbo != 0) g.DeleteFramebuffers(1, &resolved_fbo);
    if (resolved_rb != 0) g.DeleteRenderbuffers(1, &resolved_rb);
    if (msaa_fbo != 0) g.DeleteFramebuffers(1, &msaa_fbo);
    if (msaa_rb != 0) g.DeleteRenderbuffers(1, &msaa_rb);
    if (resolved_depth != 0) g.DeleteRenderbuffers(1, &resolved_depth);
    if (msaa_depth != 0) g.DeleteRenderbuffers(1, &msaa_depth);
    resolved_fbo = resolved_rb = msaa_fbo = msaa_rb = resolved_depth = msaa_depth = 0;
    fb_width = fb_height = fb_samples = 0;
    fb_depth = false;
  }

  void make_target(GLuint& fbo, GLuint& rb, GLuint& depth, int w, int h, int samples, bool with_depth) {
    const GlFunctions& g = gl();
    g.GenFramebuffers(1, &fbo);
    const auto storage = [&](GLuint& buffer, GLenum format) {
      g.GenRenderbuffers(1, &buffer);
      g.BindRenderbuffer(GL_RENDERBUFFER, buffer);
      if (samples > 1) {
        g.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
      } else {
        g.RenderbufferStorage(GL_RENDERBUFFER, format, w, h);
      }
    };
    storage(rb, GL_RGBA8);
    if (with_depth) storage(depth, GL_DEPTH_COMPONENT24);
    g.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    if (with_depth) g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (g.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw InternalError(fmt::format("renderer: {}x{} framebuffer ({} samples) is incomplete", w, h, samples));
    }
  }

  /// Targets of this size and sample count, with a depth buffer when `depth` (kept once made:
  /// a depth buffer that is never tested changes no pixel of the 2-D path).
  void ensure_framebuffers(int w, int h, int samples, bool depth) {
    if (w == fb_width && h == fb_height && samples == fb_samples && (fb_depth || !depth)) return;
    release_framebuffers();
    const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    // The renderbuffers and the first draw's allocations on huge pages (tres/common/huge_page_heap.hpp).
    if (samples <= 1) prepare_heap_for(4 * pixels * (depth ? 2 : 1));
    make_target(resolved_fbo, resolved_rb, resolved_depth, w, h, 1, depth);
    if (samples > 1) make_target(msaa_fbo, msaa_rb, msaa_depth, w, h, samples, depth);
    fb_width = w;
    fb_height = h;
    fb_samples = samples;
    fb_depth = depth;
  }

  void upload_atlas(const GlyphAtlas& atlas) {
    if (atlas.revision == atlas_revision && atlas.height == atlas_height) return;
    const GlFunctions& g = gl();
    g.ActiveTexture(GL_TEXTURE0);
    g.BindTexture(GL_TEXTURE_2D, atlas_texture);
    g.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const std::uint8_t blank = 0;
    const bool empty = atlas.height <= 0;
    g.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, empty ? 1 : atlas.width, empty ? 1 : atlas.height, 0, GL_RED,
                 GL_UNSIGNED_BYTE, empty ? &blank : atlas.coverage.data());
    atlas_revision = atlas.revision;
    atlas_height = atlas.height;
  }

  void draw(const std::vector<Vertex>& vertices) {
    if (vertices.empty()) return;
    const GlFunctions& g = gl();
    g.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(),
                 GL_STREAM_DRAW);
    g.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  }
};

Renderer::Renderer(std::unique_ptr<GlContext> context) : impl_(std::make_unique<Impl>()) {
  if (!context) throw InternalError("renderer: no GL context");
  impl_->context = std::move(context);
  const GlFunctions& g = impl_->gl();
  impl_->program = link(g, kVertexShader, kFragmentShader);
  impl_->u_size = g.GetUniformLocation(impl_->program, "u_size");
  impl_->u_atlas = g.GetUniformLocation(impl_->program, "u_atlas");

  g.GenVertexArrays(1, &impl_->vao);
  g.BindVertexArray(impl_->vao);
  g.GenBuffers(1, &impl_->vbo);
  g.BindBuffer(GL_ARRAY_BUFFER, impl_->vbo);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  const auto at = [](std::size_t offset) { return reinterpret_cast<const void*>(offset); };
  g.EnableVertexAttribArray(0);
  g.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, at(offsetof(Vertex, x)));
  g.EnableVertexAttribArray(1);
  g.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, at(offsetof(Vertex, shape)));
  g.EnableVertexAttribArray(2);
  g.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, at(offsetof(Vertex, half_width)));
  g.EnableVertexAttribArray(3);
  g.VertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, at(offsetof(Vertex, clip)));
  g.EnableVertexAttribArray(4);
  g.VertexAttribPointer(4, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, at(offsetof(Vertex, color)));

  g.GenVertexArrays(1, &impl_->mesh_vao);
  g.BindVertexArray(impl_->mesh_vao);
  g.GenBuffers(1, &impl_->mesh_vbo);
  g.BindBuffer(GL_ARRAY_BUFFER, impl_->mesh_vbo);
  const auto mesh_stride = static_cast<GLsizei>(sizeof(MeshVertex));
  g.EnableVertexAttribArray(0);
  g.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, mesh_stride, at(offsetof(MeshVertex, clip)));
  g.EnableVertexAttribArray(1);
  g.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, mesh_stride, at(offsetof(MeshVertex, color)));

  g.GenTextures(1, &impl_->atlas_texture);
  g.BindTexture(GL_TEXTURE_2D, impl_->atlas_texture);
  g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

Renderer::~Renderer() {
  if (!impl_ || !impl_->context) return;
  try {
    impl_->context->make_current();
  } catch (...) {
    return;  // the context goes with its objects anyway
  }
  const GlFunctions& g = impl_->gl();
  impl_->release_framebuffers();
  g.DeleteTextures(1, &impl_->atlas_texture);
  g.DeleteBuffers(1, &impl_->vbo);
  g.DeleteVertexArrays(1, &impl_->vao);
  g.DeleteProgram(impl_->program);
  g.DeleteBuffers(1, &impl_->mesh_vbo);
  g.DeleteVertexArrays(1, &impl_->mesh_vao);
  if (impl_->mesh_program != 0) g.DeleteProgram(impl_->mesh_program);
}

image::Image Renderer::render(const DrawList& list, const GlyphAtlas& atlas, const RenderOptions& options) {
  return render({}, {}, list, atlas, options);
}

image::Image Renderer::render(std::span<const MeshVertex> background, std::span<const MeshVertex> triangles,
                              const DrawList& overlay, const GlyphAtlas& atlas, const RenderOptions& options) {
  image::Image out;
  render_into(out, background, triangles, overlay, atlas, options);
  return out;
}

void Renderer::render_into(image::Image& out, std::span<const MeshVertex> background,
                           std::span<const MeshVertex> triangles, const DrawList& overlay, const GlyphAtlas& atlas,
                           const RenderOptions& options) {
  const int w = options.width_px;
  const int h = options.height_px;
  if (w <= 0 || h <= 0) throw InternalError(fmt::format("renderer: bad image size {}x{}", w, h));
  impl_->context->make_current();
  const bool fxaa = options.antialias == Antialias::kFxaa;
  const int samples = !fxaa && options.samples > 1 ? std::min(options.samples, max_samples()) : 1;
  Impl& m = *impl_;
  const GlFunctions& g = m.gl();
  const bool three_d = !background.empty() || !triangles.empty();
  m.ensure_framebuffers(w, h, samples, three_d);
  m.upload_atlas(atlas);

  g.BindFramebuffer(GL_FRAMEBUFFER, samples > 1 ? m.msaa_fbo : m.resolved_fbo);
  g.Viewport(0, 0, w, h);
  g.ClearColor(options.background.r / 255.0F, options.background.g / 255.0F, options.background.b / 255.0F,
               options.background.a / 255.0F);
  g.Clear(three_d ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT);
  g.Enable(GL_BLEND);
  g.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (three_d) {
    // Compiled on first use: the sheets never draw in 3-D, and a cold sheet should not pay for it.
    if (m.mesh_program == 0) m.mesh_program = link(g, kMeshVertexShader, kMeshFragmentShader);
    g.UseProgram(m.mesh_program);
    g.BindVertexArray(m.mesh_vao);
    g.BindBuffer(GL_ARRAY_BUFFER, m.mesh_vbo);
    const auto draw_mesh = [&](std::span<const MeshVertex> vertices) {
      if (vertices.empty()) return;
      g.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size_bytes()), vertices.data(), GL_STREAM_DRAW);
      g.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
    };
    // Opaque vertices are drawn without blending: the same pixels (source alpha 1 gives the
    // source exactly), but llvmpipe then neither reads the target back nor keeps the work of
    // tiles that a full-screen opaque background covers. Translucent triangles come last
    // (scene_renderer.hpp), so the opaque ones are a prefix.
    const auto opaque_prefix = [](std::span<const MeshVertex> v) {
      std::size_t n = 0;
      while (n < v.size() && v[n].color[3] == 255) ++n;
      return n - n % 3;
    };
    const std::size_t opaque_background = opaque_prefix(background);
    const std::size_t opaque_triangles = opaque_prefix(triangles);
    g.Disable(GL_BLEND);
    draw_mesh(background.first(opaque_background));
    g.Enable(GL_BLEND);
    draw_mesh(background.subspan(opaque_background));
    g.Enable(GL_DEPTH_TEST);
    g.DepthFunc(GL_LESS);
    g.DepthMask(GL_TRUE);
    g.Disable(GL_BLEND);
    draw_mesh(triangles.first(opaque_triangles));
    g.Enable(GL_BLEND);
    draw_mesh(triangles.subspan(opaque_triangles));
    g.Disable(GL_DEPTH_TEST);
  }
  g.UseProgram(m.program);
  g.Uniform2f(m.u_size, static_cast<float>(w), static_cast<float>(h));
  g.Uniform1i(m.u_atlas, 0);
  g.ActiveTexture(GL_TEXTURE0);
  g.BindTexture(GL_TEXTURE_2D, m.atlas_texture);
  g.BindVertexArray(m.vao);
  g.BindBuffer(GL_ARRAY_BUFFER, m.vbo);
  m.draw(overlay.geometry());
  if (samples > 1) {
    // Resolve, then draw text single-sampled so glyph coverage stays FreeType's exactly.
    g.BindFramebuffer(GL_READ_FRAMEBUFFER, m.msaa_fbo);
    g.BindFramebuffer(GL_DRAW_FRAMEBUFFER, m.resolved_fbo);
    g.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    g.BindFramebuffer(GL_FRAMEBUFFER, m.resolved_fbo);
  }
  m.draw(overlay.glyphs());

  g.BindFramebuffer(GL_READ_FRAMEBUFFER, m.resolved_fbo);
  g.ReadBuffer(GL_COLOR_ATTACHMENT0);
  g.PixelStorei(GL_PACK_ALIGNMENT, 1);
  // Straight into the image (no second page-sized buffer), then GL's bottom-up rows are
  // turned top-down in place through one row of scratch.
  const std::size_t row = 4 * static_cast<std::size_t>(w);
  out.width = w;
  out.height = h;
  image::resize_for_overwrite(out.rgba, row * static_cast<std::size_t>(h));
  g.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  if (const GLenum err = g.GetError(); err != GL_NO_ERROR) {
    throw InternalError(fmt::format("renderer: GL error 0x{:04x} while drawing", err));
  }
  m.row_scratch.resize(row);
  for (int y = 0; y < h / 2; ++y) {
    std::uint8_t* top = out.rgba.data() + row * static_cast<std::size_t>(y);
    std::uint8_t* bottom = out.rgba.data() + row * static_cast<std::size_t>(h - 1 - y);
    std::memcpy(m.row_scratch.data(), top, row);
    std::memcpy(top, bottom, row);
    std::memcpy(bottom, m.row_scratch.data(), row);
  }
  if (fxaa) {
    // After the text, on the CPU (fxaa.cpp says why); the glyphs' pixels are left as drawn.
    if (options.deferred_fxaa != nullptr) {
      Impl::mark_glyphs(options.deferred_fxaa->keep_, overlay.glyphs(), w, h);
      return;
    }
    Impl::mark_glyphs(m.glyph_mask, overlay.glyphs(), w, h);
    fxaa_in_place(out, m.glyph_mask, m.fxaa);
  }
}

DeferredFxaa::DeferredFxaa() : scratch_(std::make_unique<FxaaScratch>()) {}
DeferredFxaa::~DeferredFxaa() = default;
void DeferredFxaa::run(image::Image& frame) { fxaa_in_place(frame, keep_, *scratch_); }

void Renderer::release_context() { impl_->context->release(); }

std::string Renderer::gl_renderer() const {
  impl_->context->make_current();
  return std::string(gl_string(impl_->gl(), GL_RENDERER));
}
std::string Renderer::gl_version() const {
  impl_->context->make_current();
  return std::string(gl_string(impl_->gl(), GL_VERSION));
}
int Renderer::max_samples() const {
  impl_->context->make_current();
  GLint n = 1;
  impl_->gl().GetIntegerv(GL_MAX_SAMPLES, &n);
  return n;
}

std::string stack_fingerprint(const Renderer& renderer, const TextEngine& text) {
  return fmt::format("GL_RENDERER={}; GL_VERSION={}; {}; libpng={}", renderer.gl_renderer(), renderer.gl_version(),
                     text.fingerprint(), image::png_library_version());
}

std::string fingerprint_key(const std::string& fingerprint) { return hash_hex(fingerprint).substr(0, 12); }

}  // namespace tres::render
