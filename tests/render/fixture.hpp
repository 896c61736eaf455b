#pragma once
// Test helpers shared by the render tests, the determinism probe and the benchmark: a box-built
// stand-in for the aircraft model (so goldens do not change when assets/ regenerates the real
// one) and temporary run directories.
#include <unistd.h>

#include <array>
#include <filesystem>
#include <string>

#include "tres/assets/model.hpp"
#include "tres/test_support/synthetic_run.hpp"

namespace tres::render::test_support {

/// An axis-aligned box as a part with per-face vertices and flat normals, counter-clockwise
/// seen from outside.
inline assets::MeshPart box_part(const std::string& name, Eigen::Vector3d lo, Eigen::Vector3d hi) {
  assets::MeshPart part;
  part.name = name;
  const auto corner = [&](int i) {
    return Eigen::Vector3d((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  };
  // Faces as corner indices (counter-clockwise from outside) with their outward normals.
  const std::array<std::array<int, 4>, 6> faces = {
      {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};
  const std::array<Eigen::Vector3d, 6> normals = {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0),
                                                  Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0),
                                                  Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 0, 1)};
  for (std::size_t f = 0; f < 6; ++f) {
    const auto base = static_cast<std::uint32_t>(part.positions_ft.size());
    for (const int c : faces[f]) {
      part.positions_ft.push_back(corner(c));
      part.normals.push_back(normals[f]);
    }
    part.triangles.push_back({base, base + 1, base + 2});
    part.triangles.push_back({base, base + 2, base + 3});
  }
  return part;
}

/// A crude A-1-sized aircraft out of boxes (docs/aircraft.md's overall dimensions and node names):
/// the wing and the tailplane in left and right halves from the fuselage's sides (|z| = 2.5)
/// outward.
inline assets::Model box_aircraft() {
  assets::Model m;
  m.name = "aircraft";
  m.parts.push_back(box_part("propeller", {12.4, -7.25, -6.75}, {12.6, 6.25, 6.75}));
  m.parts.push_back(box_part("fuselage", {-24.85, -3.5, -2.5}, {14.0, 0.5, 2.5}));
  m.parts.push_back(box_part("wing_left", {-6.0, -4.0, -25.0}, {5.0, -3.0, -2.5}));
  m.parts.push_back(box_part("wing_right", {-6.0, -4.0, 2.5}, {5.0, -3.0, 25.0}));
  m.parts.push_back(box_part("tailplane_left", {-24.5, -0.8, -8.5}, {-20.0, -0.2, -2.5}));
  m.parts.push_back(box_part("tailplane_right", {-24.5, -0.8, 2.5}, {-20.0, -0.2, 8.5}));
  m.parts.push_back(box_part("fin", {-24.85, 0.5, -0.3}, {-21.0, 6.5, 0.3}));
  return m;
}

inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("tres_test_render_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace tres::render::test_support
