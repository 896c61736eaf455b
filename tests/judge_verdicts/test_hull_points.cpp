// AircraftSurfaces gives Qhull each vertex of the judged parts once (the model repeats them
// per face normal and per part). The hull must be the one every repeated point gave, to the
// bit: the same facets in the same order, the same normals, offsets and triangles, so that the
// envelope figure (and every summary.json) keeps its bytes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tres/assets/model.hpp"
#include "tres/judge/clearance.hpp"
#include "tres/judge/hull.hpp"

namespace {

TEST(JudgeHullPoints, EachPointOnceGivesTheHullOfEveryRepeatedPoint) {
  const tres::assets::Model model = tres::assets::load_aircraft();
  std::vector<Eigen::Vector3d> every;
  for (const auto name : tres::judge::kJudgedParts) {
    const auto* part = model.find(std::string(name));
    ASSERT_NE(part, nullptr) << name;
    every.insert(every.end(), part->positions_ft.begin(), part->positions_ft.end());
  }
  const tres::judge::ConvexHull all(every);
  const tres::judge::AircraftSurfaces s(model);
  const auto& a = all.facets();
  const auto& b = s.hull().facets();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Exact comparisons: the same bits, not merely close.
    EXPECT_TRUE(a[i].normal == b[i].normal && a[i].offset == b[i].offset && a[i].a == b[i].a && a[i].b == b[i].b &&
                a[i].c == b[i].c)
        << "facet " << i;
  }
}

}  // namespace
