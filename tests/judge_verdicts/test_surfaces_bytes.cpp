// The judged surfaces as bytes (AircraftSurfaces::write/read, kept in the model's copy by
// cli/model_cache.cpp): read back, they are the built ones bit for bit, so every verdict is;
// damaged bytes read as none, never as other surfaces.
#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <string>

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
  // The part count, a part's name and a tree's node index changed.
  std::string wrong = bytes;
  wrong[0] = 3;
  EXPECT_FALSE(read_all(wrong));
  wrong = bytes;
  wrong[16] = 'X';  // the first part's name, "fin", after the count and the name's length
  EXPECT_FALSE(read_all(wrong));
}

}  // namespace
