// The 3-D frame: a scene description in, an image out. Lighting and projection happen here on
// the CPU in double precision (a few thousand triangles a frame, microseconds); the GL pass
// only rasterises clip-space triangles with a depth test and 4x MSAA (docs/rendering-stack.md).
#include "tres/render/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include <fmt/format.h>

#include "scene_overlay.hpp"
#include "tres/common/error.hpp"
#include "tres/render/draw_list.hpp"

namespace tres::render {
namespace {

std::string key(std::string_view model, std::string_view part) {
  std::string k(model);
  k += '/';
  k += part;
  return k;
}

// Linear RGB to 8-bit sRGB-ish (gamma 2.2): the models' baseColorFactor is linear. One
// conversion for the 3-D pass and the overlay (scene_overlay.cpp).
Color to_color(const Eigen::Vector3f& linear, double alpha = 1.0) { return overlay_color(linear, alpha); }

MeshVertex vertex(const Eigen::Vector4d& clip, Color c) {
  return {{static_cast<float>(clip.x()), static_cast<float>(clip.y()), static_cast<float>(clip.z()),
           static_cast<float>(clip.w())},
          {c.r, c.g, c.b, c.a}};
}

// A half-plane clip of a convex polygon (Sutherland-Hodgman, one edge): keeps f >= 0.
template <typename F>
std::vector<Eigen::Vector2d> clip_polygon(const std::vector<Eigen::Vector2d>& poly, F f) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const double fa = f(a), fb = f(b);
    if (fa >= 0.0) out.push_back(a);
    if ((fa >= 0.0) != (fb >= 0.0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
  }
  return out;
}

// The HUD's first line (the condition title) is bold.
FontStyle hud_font(std::size_t line) { return line == 0 ? FontStyle::kBold : FontStyle::kRegular; }

}  // namespace

assets::MeshPart unit_cone(int segments) {
  assets::MeshPart p;
  p.name = "cone";
  const auto add_triangle = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const auto base = static_cast<std::uint32_t>(p.positions_ft.size());
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    for (const auto& v : {a, b, c}) {
      p.positions_ft.push_back(v);
      p.normals.push_back(n);
    }
    p.triangles.push_back({base, base + 1, base + 2});
  };
  const Eigen::Vector3d apex(-1.0, 0.0, 0.0), centre(0.0, 0.0, 0.0);
  for (int k = 0; k < segments; ++k) {
    const double a0 = 2.0 * std::numbers::pi * k / segments, a1 = 2.0 * std::numbers::pi * (k + 1) / segments;
    const Eigen::Vector3d p0(0.0, std::cos(a0), std::sin(a0)), p1(0.0, std::cos(a1), std::sin(a1));
    add_triangle(apex, p1, p0);    // side, outward
    add_triangle(centre, p0, p1);  // base cap, facing +x
  }
  return p;
}

MeshLibrary::MeshLibrary() { parts_.emplace(key("flame", "cone"), unit_cone()); }

void MeshLibrary::add(const assets::Model& model) {
  for (const auto& part : model.parts) parts_.insert_or_assign(key(model.name, part.name), part);
}

const assets::MeshPart* MeshLibrary::find(std::string_view model, std::string_view part) const {
  const auto it = parts_.find(key(model, part));
  return it == parts_.end() ? nullptr : &it->second;
}

void add_model_parts(SceneSetup& setup, const assets::Model& model) {
  for (const auto& part : model.parts) {
    // The propeller disc is translucent in the file (alphaMode BLEND, assets/README.md); the
    // loader keeps only the RGB, so its alpha is restated here.
    const float alpha = (model.name == "aircraft" && part.name == "propeller") ? 0.3F : 1.0F;
    setup.parts.push_back({model.name, part.name, part.base_color, alpha});
  }
  if (model.parts.empty()) return;
  const Eigen::AlignedBox3d box = model.bounds_ft();
  if (model.name == "rocket") {
    setup.rocket_model_tail_ft = box.min().x();
    setup.rocket_model_nose_ft = box.max().x();
    const assets::Marker* tie = model.find_marker("tie_point");
    setup.rocket_model_tie_ft = tie != nullptr ? tie->position_ft.x() : box.min().x();
  } else if (model.name == "crewman") {
    setup.crewman_model_feet_ft = box.min().y();
    setup.crewman_model_head_ft = box.max().y();
  }
}

SceneRenderer::SceneRenderer(Renderer& renderer, TextEngine& text, const MeshLibrary& library)
    : renderer_(renderer), text_(text), library_(library) {}

image::Image SceneRenderer::render(const Scene& scene, const FrameOptions& options) {
  image::Image out;
  render_into(out, scene, options);
  return out;
}

namespace {

/// The 3-D view's rectangle and projection, shared by the steps of SceneRenderer::render_into.
struct ViewXform {
  Rect view;            // the 3-D view's rectangle, px (the whole image unless the scene leaves room for insets)
  double w = 0, h = 0;  // its size, px
  double aspect = 1;
  Eigen::Isometry3d V;  // world to camera
  Eigen::Matrix4d P;    // camera to clip
  bool perspective = true;
  double scale = 1;  // line widths and marker sizes are given at 720 px image height
};

ViewXform view_xform(const Scene& scene, int W, int H) {
  ViewXform x;
  // The projection and the ribbons work in the view's pixels, and the clip coordinates are
  // mapped into it at the end (fit_into_view).
  x.view = scene.view_px.width() > 0.0 ? scene.view_px : Rect{0.0, 0.0, static_cast<double>(W), static_cast<double>(H)};
  x.w = x.view.width();
  x.h = x.view.height();
  x.aspect = x.w / x.h;
  x.V = scene.camera.view();
  x.P = scene.camera.projection(x.aspect);
  x.perspective = scene.camera.kind == SceneCamera::Kind::kPerspective;
  x.scale = H / 720.0;
  return x;
}

// 1. Background: sky above and ground below the horizontal through the eye. A view ray
// through NDC (x, y) is d_C = (x tan(fov/2) aspect, y tan(fov/2), -1); its height
// component up_C . d_C is linear in (x, y), so the horizon is a straight line on screen.
void push_sky_and_ground(std::vector<MeshVertex>& background, const Scene& scene, const ViewXform& x) {
  if (!(scene.horizon && x.perspective)) return;
  const SceneCamera& cam = scene.camera;
  const double aspect = x.aspect;
  const Eigen::Vector3d up_C = x.V.linear() * scene.up_W.normalized();
  const double t = std::tan(0.5 * cam.fov_y_deg * std::numbers::pi / 180.0);
  const auto ray = [&](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x() * t * aspect, q.y() * t, -1.0); };
  const auto height = [&](const Eigen::Vector2d& q) { return up_C.dot(ray(q)); };
  const std::vector<Eigen::Vector2d> screen = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const auto fan = [&](const std::vector<Eigen::Vector2d>& poly, bool sky) {
    if (poly.size() < 3) return;
    const auto colour = [&](const Eigen::Vector2d& q) {
      // Elevation of the ray (sin), blending horizon haze to zenith blue or to near ground.
      const double e = std::clamp(height(q) / ray(q).norm(), -1.0, 1.0);
      const Eigen::Vector3f haze(0.78F, 0.84F, 0.90F);
      const Eigen::Vector3f far_ground(0.50F, 0.52F, 0.45F), near_ground(0.22F, 0.30F, 0.16F);
      const Eigen::Vector3f zenith(0.24F, 0.42F, 0.75F);
      const auto k = static_cast<float>(std::sqrt(std::abs(e)));
      return to_color(sky ? Eigen::Vector3f(haze + k * (zenith - haze))
                          : Eigen::Vector3f(far_ground + k * (near_ground - far_ground)));
    };
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
      for (const auto& q : {poly[0], poly[i], poly[i + 1]}) {
        background.push_back(vertex({q.x(), q.y(), 0.0, 1.0}, colour(q)));
      }
    }
  };
  fan(clip_polygon(screen, height), true);
  fan(clip_polygon(screen, [&](const Eigen::Vector2d& q) { return -height(q); }), false);
}

// 2. Objects: camera-space positions, a flat face colour (two-sided: the normal is turned
// toward the eye, which also serves the zero-thickness propeller disc), clip coordinates.
void push_objects(std::vector<MeshVertex>& opaque, std::vector<MeshVertex>& translucent, const Scene& scene,
                  const MeshLibrary& library, const ViewXform& x) {
  // A key light fixed to the camera (above, left, in front) so that every view reads well,
  // whatever the aircraft's attitude; the horizon carries the earth's orientation.
  const Eigen::Vector3d light_C = Eigen::Vector3d(-0.35, 0.75, 0.55).normalized();
  constexpr double kAmbient = 0.38, kDiffuse = 0.62;
  for (const SceneObject& o : scene.objects) {
    const assets::MeshPart* mesh = library.find(o.model, o.part);
    if (mesh == nullptr)
      throw InternalError(fmt::format("scene renderer: no mesh {}/{} in the library", o.model, o.part));
    const Eigen::Affine3d MV = x.V * o.model_to_W;
    std::vector<MeshVertex>& out = o.alpha < 1.0F ? translucent : opaque;
    for (const auto& tri : mesh->triangles) {
      const Eigen::Vector3d a = MV * mesh->positions_ft[tri[0]];
      const Eigen::Vector3d b = MV * mesh->positions_ft[tri[1]];
      const Eigen::Vector3d c = MV * mesh->positions_ft[tri[2]];
      Eigen::Vector3d n = (b - a).cross(c - a);
      const double len = n.norm();
      if (!(len > 0.0)) continue;
      n /= len;
      const Eigen::Vector3d to_eye = x.perspective ? Eigen::Vector3d(-(a + b + c) / 3.0) : Eigen::Vector3d::UnitZ();
      if (n.dot(to_eye) < 0.0) n = -n;
      const double shade = o.emissive ? 1.0 : kAmbient + kDiffuse * std::max(0.0, n.dot(light_C));
      const Color col = to_color(Eigen::Vector3f(o.color * static_cast<float>(shade)), static_cast<double>(o.alpha));
      for (const auto& p : {a, b, c}) out.push_back(vertex(x.P * p.homogeneous(), col));
    }
  }
}

// 3. Lines: each segment a ribbon `width` px wide facing the screen, at its endpoints'
// depths, extended by half a width at both ends so that consecutive segments join.
void push_lines(std::vector<MeshVertex>& triangles, const Scene& scene, const ViewXform& x) {
  const SceneCamera& cam = scene.camera;
  const double w = x.w, h = x.h;
  for (const SceneLine& line : scene.lines) {
    const Color uniform = to_color(line.color);
    const auto point_color = [&](std::size_t i) { return line.colors.size() > i ? to_color(line.colors[i]) : uniform; };
    const double half = 0.5 * line.width_px * x.scale;
    for (std::size_t i = 0; i + 1 < line.points_W.size(); ++i) {
      Eigen::Vector3d p0 = x.V * line.points_W[i], p1 = x.V * line.points_W[i + 1];
      if (x.perspective) {  // keep the part in front of the near plane (camera looks down -z)
        const double zn = -cam.near_ft * 1.001;
        if (p0.z() > zn && p1.z() > zn) continue;
        if (p0.z() > zn) p0 = p1 + (zn - p1.z()) / (p0.z() - p1.z()) * (p0 - p1);
        if (p1.z() > zn) p1 = p0 + (zn - p0.z()) / (p1.z() - p0.z()) * (p1 - p0);
      }
      const Eigen::Vector4d c0 = x.P * p0.homogeneous(), c1 = x.P * p1.homogeneous();
      const Eigen::Vector2d s0(c0.x() / c0.w() * 0.5 * w, c0.y() / c0.w() * 0.5 * h);  // px from the centre
      const Eigen::Vector2d s1(c1.x() / c1.w() * 0.5 * w, c1.y() / c1.w() * 0.5 * h);
      Eigen::Vector2d d = s1 - s0;
      if (d.norm() < 1e-9) d = Eigen::Vector2d(1.0, 0.0);
      d.normalize();
      const Eigen::Vector2d n(-d.y(), d.x());
      const auto corner = [&](const Eigen::Vector4d& c, const Eigen::Vector2d& s, const Eigen::Vector2d& off,
                              Color col) {
        const Eigen::Vector2d q = s + off;
        return vertex({q.x() / (0.5 * w) * c.w(), q.y() / (0.5 * h) * c.w(), c.z(), c.w()}, col);
      };
      const Color col0 = point_color(i), col1 = point_color(i + 1);
      const MeshVertex v00 = corner(c0, s0, -half * d + half * n, col0),
                       v01 = corner(c0, s0, -half * d - half * n, col0);
      const MeshVertex v10 = corner(c1, s1, half * d + half * n, col1), v11 = corner(c1, s1, half * d - half * n, col1);
      for (const MeshVertex& v : {v00, v01, v11, v00, v11, v10}) triangles.push_back(v);
    }
  }
}

// 3b. Depth-tested markers: squares facing the screen, `size` px wide.
void push_markers(std::vector<MeshVertex>& triangles, const Scene& scene, const ViewXform& x) {
  const double w = x.w, h = x.h;
  for (const SceneMarker& m : scene.markers) {
    if (m.on_top) continue;
    const Eigen::Vector3d p = x.V * m.p_W;
    if (x.perspective && p.z() > -scene.camera.near_ft) continue;
    const Eigen::Vector4d c = x.P * p.homogeneous();
    const double half = 0.5 * m.size_px * x.scale;
    const Color col = to_color(m.color);
    const auto corner = [&](double dx, double dy) {
      return vertex({c.x() + dx / (0.5 * w) * c.w(), c.y() + dy / (0.5 * h) * c.w(), c.z(), c.w()}, col);
    };
    const MeshVertex a = corner(-half, -half), b = corner(half, -half), cc = corner(half, half),
                     d = corner(-half, half);
    for (const MeshVertex& v : {a, b, cc, a, cc, d}) triangles.push_back(v);
  }
}

// Into the view's rectangle: clip x' = sx x + ox w (and y alike, NDC y up, pixels y down).
void fit_into_view(std::initializer_list<std::vector<MeshVertex>*> lists, const ViewXform& x, int W, int H) {
  const Rect& view = x.view;
  if (!(view.x0 != 0.0 || view.y0 != 0.0 || view.x1 != W || view.y1 != H)) return;
  const double sx = x.w / W, ox = (view.x0 + view.x1) / W - 1.0;
  const double sy = x.h / H, oy = 1.0 - (view.y0 + view.y1) / H;
  for (std::vector<MeshVertex>* list : lists) {
    for (MeshVertex& v : *list) {
      v.clip[0] = static_cast<float>(sx * static_cast<double>(v.clip[0]) + ox * static_cast<double>(v.clip[3]));
      v.clip[1] = static_cast<float>(sy * static_cast<double>(v.clip[1]) + oy * static_cast<double>(v.clip[3]));
    }
  }
}

// 4b. The HUD: white text on a dark translucent panel, top left of the view.
void draw_hud(DrawList& hud, TextEngine& text, const Scene& scene, const Rect& view, double scale) {
  if (scene.hud.empty()) return;
  const int size = std::max(10, static_cast<int>(std::lround(16.0 * scale)));
  const double line_h = 1.45 * size, pad = 0.6 * size;
  double width = 0.0;
  for (std::size_t i = 0; i < scene.hud.size(); ++i) {
    width = std::max(width, static_cast<double>(text.measure(scene.hud[i], size, hud_font(i))));
  }
  const Rect panel{view.x0 + pad, view.y0 + pad, view.x0 + pad + width + 2.0 * pad,
                   view.y0 + pad + line_h * static_cast<double>(scene.hud.size()) + pad};
  hud.fill_rect(panel, rgb(0x101418, 170));
  for (std::size_t i = 0; i < scene.hud.size(); ++i) {
    const TextStyle style{size, rgb(0xFFFFFF), hud_font(i), HAlign::kLeft, VAlign::kTop};
    hud.text(text, {panel.x0 + pad, panel.y0 + pad + line_h * static_cast<double>(i)}, scene.hud[i], style);
  }
}

// 5. Labels at their pixel anchors, after the HUD.
void draw_labels(DrawList& hud, TextEngine& text, const Scene& scene) {
  for (const SceneLabel& label : scene.labels) {
    const HAlign h_align = label.align == SceneLabel::Align::kLeft     ? HAlign::kLeft
                           : label.align == SceneLabel::Align::kCenter ? HAlign::kCenter
                                                                       : HAlign::kRight;
    const TextStyle style{label.size_px, to_color(label.color), label.bold ? FontStyle::kBold : FontStyle::kRegular,
                          h_align, VAlign::kTop};
    hud.text(text, {label.x_px, label.y_px}, label.text, style);
  }
}

}  // namespace

void SceneRenderer::render_into(image::Image& frame, const Scene& scene, const FrameOptions& options) {
  const int W = options.width_px, H = options.height_px;
  const ViewXform x = view_xform(scene, W, H);
  background_.clear();
  triangles_.clear();
  translucent_.clear();

  push_sky_and_ground(background_, scene, x);                  // 1.
  push_objects(triangles_, translucent_, scene, library_, x);  // 2.
  push_lines(triangles_, scene, x);                            // 3.
  push_markers(triangles_, scene, x);                          // 3b.
  // Translucent parts last, over everything opaque.
  triangles_.insert(triangles_.end(), translucent_.begin(), translucent_.end());
  fit_into_view({&background_, &triangles_}, x, W, H);

  // 4. The overlay: on-top markers, the timeline, the insets, then the HUD; 5. the labels.
  DrawList hud;
  draw_top_markers(hud, text_, scene, x.view, x.scale);
  draw_timeline(hud, text_, scene.timeline, x.view, x.scale);
  draw_insets(hud, text_, scene, W, H);
  draw_hud(hud, text_, scene, x.view, x.scale);
  draw_labels(hud, text_, scene);

  RenderOptions ro;
  ro.width_px = W;
  ro.height_px = H;
  ro.samples = options.samples;
  ro.antialias = options.antialias;
  ro.deferred_fxaa = options.deferred_fxaa;
  ro.background = to_color(scene.background);
  renderer_.render_into(frame, background_, triangles_, hud, text_.atlas(), ro);
}

}  // namespace tres::render
