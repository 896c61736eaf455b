// The judged surfaces as bytes (AircraftSurfaces::write/read, kept in the model's copy by
// cli/model_cache.cpp): read back, they are the built ones bit for bit, so every verdict is;
// damaged bytes read as none, never as other surfaces.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "../../judge/src/geometry_bvh.hpp"
#include "tres/assets/model.hpp"
#include "tres/common/byte_io.hpp"
#include "tres/judge/clearance.hpp"

namespace {

using Eigen::Vector3d;
using tres::ByteReader;
using tres::ByteWriter;
using tres::judge::AircraftSurfaces;

std::string bytes_of(const AircraftSurfaces& s) {
  ByteWriter w;
  s.write(w);
  return w.out;
}

const AircraftSurfaces& built() {
  static const AircraftSurfaces s(tres::assets::load_aircraft());
  return s;
}

std::optional<AircraftSurfaces> read_all(const std::string& bytes) {
  ByteReader r{bytes};
  auto s = AircraftSurfaces::read(r);
  if (!r.in.empty()) return std::nullopt;
  return s;
}

TEST(SurfacesBytes, ReadBackTheyAreTheBuiltOnes) {
  const std::string bytes = bytes_of(built());
  EXPECT_GT(bytes.size(), 100'000U) << "the trees and the hull of ~2,000 triangles";
  const auto back = read_all(bytes);
  ASSERT_TRUE(back);
  EXPECT_TRUE(bytes_of(*back) == bytes);
  EXPECT_EQ(back->hull().facets().size(), built().hull().facets().size());
  // The queries, exactly: capsules through, beside and far from every part.
  for (double x = -14.0; x <= 14.0; x += 1.75) {
    for (double y : {-2.0, 0.3, 1.6, 4.0}) {
      const Vector3d p0(x, y, -18.0);
      const Vector3d p1(x + 0.5, y + 0.8, 18.0);
      const auto a = built().capsule(p0, p1, 0.75);
      const auto b = back->capsule(p0, p1, 0.75);
      EXPECT_EQ(std::memcmp(&a.distance_ft, &b.distance_ft, sizeof(double)), 0) << x << " " << y;
      EXPECT_EQ(a.part, b.part);
      EXPECT_EQ(a.on_aircraft_A, b.on_aircraft_A);
    }
  }
  EXPECT_EQ(back->hull().signed_distance(Vector3d(3.0, 9.0, 1.0)),
            built().hull().signed_distance(Vector3d(3.0, 9.0, 1.0)));
}

TEST(SurfacesBytes, DamagedBytesReadAsNone) {
  const std::string bytes = bytes_of(built());
  for (const std::size_t cut : {std::size_t{0}, std::size_t{8}, bytes.size() / 3, bytes.size() - 1}) {
    ByteReader r{std::string_view(bytes).substr(0, cut)};
    EXPECT_FALSE(AircraftSurfaces::read(r)) << "cut at " << cut;
  }
  // The part count and a part's name changed.
  std::string wrong = bytes;
  wrong[0] = 3;
  EXPECT_FALSE(read_all(wrong));
  wrong = bytes;
  wrong[16] = 'X';  // the first part's name, "fin", after the count and the name's length
  EXPECT_FALSE(read_all(wrong));
}

// The walks trust a tree's indices (a fixed stack, no bounds checks), so reading checks them:
// here on the fin's tree, whose bytes follow the part count (8), the name (8 + 3), the kind (4)
// and the triangles (their count, then 72 bytes each).
TEST(SurfacesBytes, ATreeWhoseIndicesDoNotFormItIsRefused) {
  using Node = tres::judge::geometry::TriangleBvh::Node;
  const std::string bytes = bytes_of(built());
  const std::size_t tris_at = 8 + 8 + 3 + 4;
  std::uint64_t n_tris = 0;
  std::memcpy(&n_tris, bytes.data() + tris_at, sizeof n_tris);
  const std::size_t nodes_count_at = tris_at + 8 + n_tris * sizeof(tres::judge::geometry::Triangle);
  std::uint64_t n_nodes = 0;
  std::memcpy(&n_nodes, bytes.data() + nodes_count_at, sizeof n_nodes);
  ASSERT_GT(n_nodes, 3U);
  ASSERT_LT(n_nodes, 2 * n_tris + 2) << "not where the fin's nodes are: the offsets above are wrong";
  const std::size_t nodes_at = nodes_count_at + 8;
  const auto node = [&](const std::string& b, std::size_t i) {
    Node n;
    std::memcpy(static_cast<void*>(&n), b.data() + nodes_at + i * sizeof(Node), sizeof(Node));
    return n;
  };
  const auto with_node = [&](std::size_t i, const Node& n) {
    std::string b = bytes;
    std::memcpy(b.data() + nodes_at + i * sizeof(Node), static_cast<const void*>(&n), sizeof(Node));
    return b;
  };
  Node root = node(bytes, 0);
  ASSERT_EQ(root.count, 0) << "the root of the fin's tree is a leaf?";
  ASSERT_TRUE(read_all(with_node(0, root))) << "rewriting a node as it is must read";
  // The root's right child one node off: a node reached twice, another never.
  root.first += 1;
  EXPECT_FALSE(read_all(with_node(0, root)));
  root.first = static_cast<std::int32_t>(n_nodes);  // past the end
  EXPECT_FALSE(read_all(with_node(0, root)));
  // The first leaf claiming more triangles than there are.
  std::size_t leaf = 0;
  while (leaf < n_nodes && node(bytes, leaf).count == 0) ++leaf;
  ASSERT_LT(leaf, n_nodes);
  Node l = node(bytes, leaf);
  l.count = static_cast<std::int32_t>(n_tris) + 1;
  EXPECT_FALSE(read_all(with_node(leaf, l)));
}

}  // namespace
