#include "tres/render/silhouette.hpp"

#include <cmath>
#include <map>
#include <string_view>
#include <tuple>

#include "tres/common/verify.hpp"
#include "tres/model/body.hpp"

namespace tres::render {
namespace {

Eigen::Vector3d toward_viewer(View view) {
  switch (view) {
    case View::kSide:
      return {0.0, 0.0, 1.0};  // from the right wing side
    case View::kRear:
      return {-1.0, 0.0, 0.0};  // from behind
    case View::kTop:
      return {0.0, 1.0, 0.0};  // from above
  }
  return {0.0, 0.0, 1.0};
}

using Key = std::tuple<long long, long long, long long>;
Key quantise(const Eigen::Vector3d& p) {
  constexpr double kQuantum = 1e-4;  // ft: vertices closer than this are the same point
  return {std::llround(p.x() / kQuantum), std::llround(p.y() / kQuantum), std::llround(p.z() / kQuantum)};
}

}  // namespace

Eigen::Vector2d project(View view, const Eigen::Vector3d& p_A) noexcept {
  switch (view) {
    case View::kSide:
      return {p_A.x(), p_A.y()};
    case View::kRear:
      return {p_A.z(), p_A.y()};
    case View::kTop:
      return {p_A.x(), p_A.z()};
  }
  return {p_A.x(), p_A.y()};
}

std::vector<SilhouettePart> silhouette(const assets::Model& model, View view) {
  const Eigen::Vector3d eye = toward_viewer(view);
  std::vector<SilhouettePart> parts;
  for (const auto& part : model.parts) {
    SilhouettePart out;
    out.name = part.name;
    // Edge -> (facing sign of each triangle that uses it). Flat-shaded models repeat vertices
    // per face, so edges are matched by position.
    std::map<std::pair<Key, Key>, std::vector<int>> edges;
    std::map<Key, Eigen::Vector3d> where;
    for (const auto& tri : part.triangles) {
      const Eigen::Vector3d& a = part.positions_ft[tri[0]];
      const Eigen::Vector3d& b = part.positions_ft[tri[1]];
      const Eigen::Vector3d& c = part.positions_ft[tri[2]];
      out.triangles.push_back({project(view, a), project(view, b), project(view, c)});
      Eigen::Vector3d n = (b - a).cross(c - a);
      if (part.normals.size() == part.positions_ft.size()) {
        const Eigen::Vector3d stored = part.normals[tri[0]] + part.normals[tri[1]] + part.normals[tri[2]];
        if (stored.dot(n) < 0.0) n = -n;  // trust the stored normals' side over the winding
      }
      const double facing = n.normalized().dot(eye);
      const int sign = facing > 1e-9 ? 1 : (facing < -1e-9 ? -1 : 0);
      for (int e = 0; e < 3; ++e) {
        const Eigen::Vector3d& p = part.positions_ft[tri[e]];
        const Eigen::Vector3d& q = part.positions_ft[tri[(e + 1) % 3]];
        Key kp = quantise(p);
        Key kq = quantise(q);
        where[kp] = p;
        where[kq] = q;
        if (kq < kp) std::swap(kp, kq);
        edges[{kp, kq}].push_back(sign);
      }
    }
    for (const auto& [key, signs] : edges) {
      bool outline = signs.size() == 1;  // an open edge (the cockpit rim)
      if (!outline) {
        bool front = false, back = false, edge_on = false;
        for (const int s : signs) {
          front |= s > 0;
          back |= s < 0;
          edge_on |= s == 0;
        }
        outline = (front && back) || (edge_on && (front || back));
      }
      if (outline) out.outline.push_back({project(view, where[key.first]), project(view, where[key.second])});
    }
    parts.push_back(std::move(out));
  }
  return parts;
}

Eigen::AlignedBox3d model_bounds_ft(const assets::Model& model) {
  Eigen::AlignedBox3d box;
  for (const auto& part : model.parts) {
    for (const auto& p : part.positions_ft) box.extend(p);
  }
  return box;
}

Eigen::AlignedBox3d fallback_aircraft_box() { return model::fallback_aircraft_box_A(); }

const std::vector<SilhouettePart>& SilhouetteCache::get(const assets::Model& model, View view) {
  const auto bytes = [](const auto& v) {
    return std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0]));
  };
  std::string key;
  for (const auto& part : model.parts) {
    // Everything silhouette() reads (the normals say which way a triangle faces), the name
    // length-prefixed so that no two lists of names run together into one key.
    key += std::to_string(part.name.size()) + ':' + part.name + xxh3_hex(bytes(part.positions_ft)) +
           xxh3_hex(bytes(part.normals)) + xxh3_hex(bytes(part.triangles));
  }
  auto it = views_.find({key, view});
  if (it == views_.end()) it = views_.emplace(std::pair{key, view}, silhouette(model, view)).first;
  return it->second;
}

}  // namespace tres::render
