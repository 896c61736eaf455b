// The committed models (assets/models/*.gltf): named nodes and hierarchy, overall sizes against
// docs/aircraft.md and docs/model.md §9, triangle counts, flat normals, watertight closed parts, and the
// generator reproducing the committed files byte for byte; the wing and tailplane halves ending
// at the fuselage's skin (docs/aircraft.md: buried at most 0.25 ft) and mirroring each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <vector>

#include "tres/assets/model.hpp"
#include "tres/common/error.hpp"

namespace {

using tres::assets::MeshPart;
using tres::assets::Model;

// The files hold float32 positions rounded to 1e-6 ft by the generator: 2e-6 ft covers both.
constexpr double kPosTol = 2e-6;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double signed_volume(const MeshPart& p) {
  double v = 0.0;
  for (const auto& t : p.triangles) {
    v += p.positions_ft[t[0]].dot(p.positions_ft[t[1]].cross(p.positions_ft[t[2]])) / 6.0;
  }
  return v;
}

/// Every directed edge (by position) used once and its reverse once.
bool watertight(const MeshPart& p) {
  using Key = std::tuple<double, double, double, double, double, double>;
  std::map<Key, int> edges;
  for (const auto& t : p.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = p.positions_ft[t[k]];
      const Eigen::Vector3d& b = p.positions_ft[t[(k + 1) % 3]];
      ++edges[Key{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()}];
    }
  }
  for (const auto& [k, n] : edges) {
    const auto& [ax, ay, az, bx, by, bz] = k;
    const auto rev = edges.find(Key{bx, by, bz, ax, ay, az});
    if (n != 1 || rev == edges.end() || rev->second != 1) return false;
  }
  return true;
}

/// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double distance_to_surface(const MeshPart& part, const Eigen::Vector3d& p) {
  double best = 1e300;
  for (const auto& t : part.triangles) {
    const Eigen::Vector3d q =
        closest_on_triangle(p, part.positions_ft[t[0]], part.positions_ft[t[1]], part.positions_ft[t[2]]);
    best = std::min(best, (q - p).norm());
  }
  return best;
}

/// The generalised winding number of a closed, outward-wound mesh about p: 1 inside, 0 outside
/// (the sum of the triangles' solid angles over 4 pi, Van Oosterom and Strackee), independent
/// of the clearance judgement's ray-parity test.
double winding_number(const MeshPart& part, const Eigen::Vector3d& p) {
  double sum = 0.0;
  for (const auto& t : part.triangles) {
    const Eigen::Vector3d a = part.positions_ft[t[0]] - p;
    const Eigen::Vector3d b = part.positions_ft[t[1]] - p;
    const Eigen::Vector3d c = part.positions_ft[t[2]] - p;
    const double la = a.norm();
    const double lb = b.norm();
    const double lc = c.norm();
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2.0 * std::atan2(a.dot(b.cross(c)), den);
  }
  return sum / (4.0 * M_PI);
}

std::vector<Eigen::Vector3d> vertices(const MeshPart& p) {
  std::vector<Eigen::Vector3d> v;
  for (const auto& t : p.triangles) {
    for (int k = 0; k < 3; ++k) v.push_back(p.positions_ft[t[k]]);
  }
  return v;
}

/// Triangles as 9 numbers, each rotated to start at its lexicographically least corner (the
/// winding kept), sorted: two meshes of the same triangles give the same list.
using Tri9 = std::array<double, 9>;
std::vector<Tri9> canonical_triangles(const MeshPart& p, bool mirror_z) {
  std::vector<Tri9> out;
  for (const auto& t : p.triangles) {
    std::array<Eigen::Vector3d, 3> c = {p.positions_ft[t[0]], p.positions_ft[t[1]], p.positions_ft[t[2]]};
    if (mirror_z) {
      for (auto& v : c) v.z() = -v.z();
      std::swap(c[1], c[2]);  // a mirror image is wound the other way round
    }
    const auto less = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
      return std::tie(u.x(), u.y(), u.z()) < std::tie(v.x(), v.y(), v.z());
    };
    std::size_t first = 0;
    for (std::size_t k = 1; k < 3; ++k) {
      if (less(c[k], c[first])) first = k;
    }
    Tri9 row{};
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = c[(first + k) % 3];
      row[3 * k] = v.x();
      row[3 * k + 1] = v.y();
      row[3 * k + 2] = v.z();
    }
    out.push_back(row);
  }
  std::sort(out.begin(), out.end());
  return out;
}

constexpr std::array<const char*, 4> kHalves = {"wing_left", "wing_right", "tailplane_left", "tailplane_right"};

TEST(AssetsAircraft, NamedPartsUnderTheRoot) {
  const Model m = tres::assets::load_aircraft();
  EXPECT_EQ(m.name, "aircraft");
  for (const char* name :
       {"fuselage", "canopy", "wing_left", "wing_right", "tailplane_left", "tailplane_right", "fin", "propeller"}) {
    const MeshPart* p = m.find(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_EQ(p->parent, "aircraft") << name;
    EXPECT_FALSE(p->triangles.empty()) << name;
  }
  const MeshPart* blades = m.find("propeller_blades");
  ASSERT_NE(blades, nullptr);
  EXPECT_EQ(blades->parent, "propeller");  // the hierarchy is kept, not flattened
  ASSERT_NE(m.find_marker("aircraft"), nullptr);
  // The old whole surfaces are gone (every judged part is a half now).
  EXPECT_EQ(m.find("wing"), nullptr);
  EXPECT_EQ(m.find("tailplane"), nullptr);
}

TEST(AssetsAircraft, BoundingBoxMatchesPublishedDimensions) {
  const Model m = tres::assets::load_aircraft();
  const Eigen::AlignedBox3d box = m.bounds_ft();
  // docs/aircraft.md: 38.85 ft long (spinner tip x = +14.0 to tail end -24.85), 50 ft span; tolerance
  // the file's float32 rounding.
  EXPECT_NEAR(box.max().x(), 14.0, kPosTol);
  EXPECT_NEAR(box.min().x(), -24.85, kPosTol);
  EXPECT_NEAR(box.sizes().x(), 38.85, 2 * kPosTol);
  EXPECT_NEAR(box.min().z(), -25.0, kPosTol);
  EXPECT_NEAR(box.max().z(), 25.0, kPosTol);
  // Height: the propeller disc (centre y = -0.5, radius 6.75) spans y -7.25 to +6.25; the fin top
  // is at +6.5. The polygonal disc's bottom vertex sits exactly at -7.25.
  EXPECT_NEAR(box.max().y(), 6.5, kPosTol);
  EXPECT_NEAR(box.min().y(), -7.25, kPosTol);
  // The fin's top and chord.
  const MeshPart* fin = m.find("fin");
  Eigen::AlignedBox3d fin_box;
  for (const auto& v : fin->positions_ft) fin_box.extend(v);
  EXPECT_NEAR(fin_box.max().y(), 6.5, kPosTol);
  EXPECT_NEAR(fin_box.max().x(), -19.0, kPosTol);
  EXPECT_NEAR(fin_box.min().x(), -24.85, kPosTol);
  // Each half spans from its root at the fuselage's side (|z| under 2.5, the fuselage's widest
  // half-width) to its tip: the wing's at |z| = 25, the tailplane's at 8.5; left at z < 0.
  for (const auto& [name, tip, sign] :
       {std::tuple{"wing_left", 25.0, -1.0}, std::tuple{"wing_right", 25.0, 1.0},
        std::tuple{"tailplane_left", 8.5, -1.0}, std::tuple{"tailplane_right", 8.5, 1.0}}) {
    const MeshPart* p = m.find(name);
    ASSERT_NE(p, nullptr) << name;
    double inner = 1e300;
    double outer = 0.0;
    for (const auto& v : p->positions_ft) {
      EXPECT_GT(sign * v.z(), 0.0) << name << ": " << v.transpose();
      inner = std::min(inner, std::abs(v.z()));
      outer = std::max(outer, std::abs(v.z()));
    }
    EXPECT_NEAR(outer, tip, kPosTol) << name;
    EXPECT_LT(inner, 2.5) << name;
  }
}

TEST(AssetsAircraft, TriangleCounts) {
  const Model m = tres::assets::load_aircraft();
  // Exact counts of the committed generator (regression: a change to the generator updates
  // these on purpose). Low poly: a few thousand in total.
  const std::map<std::string, std::size_t> expected = {
      {"fuselage", 1360},      {"wing_left", 296},        {"wing_right", 296},
      {"tailplane_left", 136}, {"tailplane_right", 136},  {"fin", 192},
      {"propeller", 32},       {"propeller_blades", 128}, {"canopy", 180}};
  std::size_t total = 0;
  for (const auto& [name, n] : expected) {
    ASSERT_NE(m.find(name), nullptr) << name;
    EXPECT_EQ(m.find(name)->triangles.size(), n) << name;
    total += n;
  }
  EXPECT_EQ(m.triangle_count(), total);
  EXPECT_GT(m.triangle_count(), 1000U);
  EXPECT_LT(m.triangle_count(), 5000U);
}

TEST(AssetsAircraft, ClosedPartsAreWatertightAndWoundOutward) {
  const Model m = tres::assets::load_aircraft();
  for (const char* name : {"fuselage", "wing_left", "wing_right", "tailplane_left", "tailplane_right", "fin"}) {
    const MeshPart* p = m.find(name);
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(watertight(*p)) << name;
    EXPECT_GT(signed_volume(*p), 0.0) << name;
  }
  // Volumes by hand, 10 % bounds. A NACA 4-digit section of thickness ratio t and chord c has
  // the area 0.685 t c²; each half runs from its root near |z| = 1.5 (wing; the root is
  // slanted along the fuselage's belly, from about 0.8 at the lower surface to 2.0 at the
  // upper) or 0.5 (tailplane) to its tip, the chord and t linear in |z| (docs/aircraft.md; the
  // generator's 15 % to 9 % and 10 % to 8 %). Integrated by the midpoint rule here.
  const auto half_volume = [](double z0, double z1, double c0, double c1, double t0, double t1, double root) {
    constexpr int kN = 1000;
    double v = 0.0;
    for (int i = 0; i < kN; ++i) {
      const double z = root + (z1 - root) * (i + 0.5) / kN;
      const double f = (z - z0) / (z1 - z0);
      const double c = c0 + (c1 - c0) * f;
      const double t = t0 + (t1 - t0) * f;
      v += 0.685 * t * c * c * (z1 - root) / kN;
    }
    return v;
  };
  const double wing = half_volume(0.0, 25.0, 11.0, 5.0, 0.15, 0.09, 1.5);
  const double tail = half_volume(0.0, 8.5, 4.5, 2.5, 0.10, 0.08, 0.5);
  for (const char* name : {"wing_left", "wing_right"}) {
    EXPECT_NEAR(signed_volume(*m.find(name)), wing, 0.1 * wing) << name;
  }
  for (const char* name : {"tailplane_left", "tailplane_right"}) {
    EXPECT_NEAR(signed_volume(*m.find(name)), tail, 0.1 * tail) << name;
  }
  RecordProperty("wing_half_volume_ft3", std::to_string(signed_volume(*m.find("wing_right"))));
  RecordProperty("tailplane_half_volume_ft3", std::to_string(signed_volume(*m.find("tailplane_right"))));
}

TEST(AssetsAircraft, HalvesEndAtTheFuselagesSkin) {
  // docs/aircraft.md: each half's root is buried in the fuselage by at most 0.25 ft, with no surface
  // deep inside it (the clearance judgement measures to every surface of a part). Every vertex
  // and every triangle's centroid of a half that lies inside the fuselage (winding number > 1/2)
  // is at most 0.25 ft from the fuselage's surface. And the root is buried, not short of the
  // skin: every vertex inboard of the first outboard section (|z| 3 for the wing, 4.25 for the
  // tailplane) is inside the fuselage, so no gap shows at the junction.
  const Model m = tres::assets::load_aircraft();
  const MeshPart* fuselage = m.find("fuselage");
  ASSERT_NE(fuselage, nullptr);
  // The fuselage's own winding number test: 1 at a point of its solid, 0 in the cockpit well.
  EXPECT_NEAR(winding_number(*fuselage, Eigen::Vector3d(8.0, -0.5, 0.0)), 1.0, 1e-9);
  EXPECT_NEAR(winding_number(*fuselage, Eigen::Vector3d(-1.0, -1.0, 0.0)), 0.0, 1e-9);
  for (const char* name : kHalves) {
    const MeshPart* p = m.find(name);
    ASSERT_NE(p, nullptr) << name;
    const double first_section = std::string(name).starts_with("wing") ? 3.0 : 4.25;
    std::vector<Eigen::Vector3d> points = vertices(*p);
    const std::size_t n_vertices = points.size();
    for (const auto& t : p->triangles) {
      points.push_back((p->positions_ft[t[0]] + p->positions_ft[t[1]] + p->positions_ft[t[2]]) / 3.0);
    }
    double deepest = 0.0;
    double shallowest_root = 1e300;
    std::size_t inside = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d& v = points[i];
      const bool in = winding_number(*fuselage, v) > 0.5;
      if (in) {
        ++inside;
        const double depth = distance_to_surface(*fuselage, v);
        deepest = std::max(deepest, depth);
        EXPECT_LE(depth, 0.25) << name << ": " << v.transpose();
      }
      if (i < n_vertices && std::abs(v.z()) < first_section - 0.01) {
        EXPECT_TRUE(in) << name << ": root vertex outside the fuselage (a gap): " << v.transpose();
        if (in) shallowest_root = std::min(shallowest_root, distance_to_surface(*fuselage, v));
      }
    }
    EXPECT_GT(inside, 0U) << name;
    RecordProperty(std::string(name) + "_deepest_ft", std::to_string(deepest));
    RecordProperty(std::string(name) + "_shallowest_root_ft", std::to_string(shallowest_root));
  }
}

TEST(AssetsAircraft, LeftAndRightHalvesMirrorEachOther) {
  // The left half is the right one mirrored in z (x and y the same, z negated, the winding
  // reversed), to 1e-9 ft.
  const Model m = tres::assets::load_aircraft();
  for (const auto& [left, right] :
       {std::pair{"wing_left", "wing_right"}, std::pair{"tailplane_left", "tailplane_right"}}) {
    ASSERT_NE(m.find(left), nullptr);
    ASSERT_NE(m.find(right), nullptr);
    const std::vector<Tri9> l = canonical_triangles(*m.find(left), true);
    const std::vector<Tri9> r = canonical_triangles(*m.find(right), false);
    ASSERT_EQ(l.size(), r.size()) << left;
    double worst = 0.0;
    for (std::size_t i = 0; i < l.size(); ++i) {
      for (std::size_t k = 0; k < 9; ++k) worst = std::max(worst, std::abs(l[i][k] - r[i][k]));
    }
    EXPECT_LE(worst, 1e-9) << left << " vs " << right;
  }
}

TEST(AssetsAircraft, NormalsAreFlatAndOutward) {
  for (const Model& m : {tres::assets::load_aircraft(), tres::assets::load_rocket(), tres::assets::load_crewman()}) {
    for (const MeshPart& p : m.parts) {
      ASSERT_EQ(p.normals.size(), p.positions_ft.size());
      for (const auto& t : p.triangles) {
        const Eigen::Vector3d n_geo = (p.positions_ft[t[1]] - p.positions_ft[t[0]])
                                          .cross(p.positions_ft[t[2]] - p.positions_ft[t[0]])
                                          .normalized();
        for (int k = 0; k < 3; ++k) {
          // Per-face normals equal to the face's own, up to the files' float32 (1e-5 covers
          // rounding on the smallest triangles).
          EXPECT_GT(p.normals[t[k]].dot(n_geo), 1.0 - 1e-5) << m.name << "/" << p.name;
        }
      }
    }
  }
}

TEST(AssetsAircraft, CockpitOpeningHasNoTopSurface) {
  // docs/aircraft.md: no fuselage surface above the rim (y = +0.5) over x in (-4, 2), |z| < 1.25.
  const Model m = tres::assets::load_aircraft();
  const MeshPart* f = m.find("fuselage");
  for (const auto& t : f->triangles) {
    const Eigen::Vector3d c = (f->positions_ft[t[0]] + f->positions_ft[t[1]] + f->positions_ft[t[2]]) / 3.0;
    const bool over_opening = c.x() < 2.0 && c.x() > -4.0 && std::abs(c.z()) < 1.25;
    if (over_opening) {
      EXPECT_LE(c.y(), 0.5 + kPosTol) << c.transpose();
    }
  }
}

TEST(AssetsRocket, SizesAndTiePoint) {
  const Model m = tres::assets::load_rocket();
  for (const char* name : {"body", "nose", "nozzle"}) {
    ASSERT_NE(m.find(name), nullptr) << name;
    EXPECT_EQ(m.find(name)->parent, "rocket");
    EXPECT_TRUE(watertight(*m.find(name))) << name;
  }
  const Eigen::AlignedBox3d box = m.bounds_ft();
  EXPECT_NEAR(box.min().x(), -1.18, kPosTol);  // RL = 2.36 ft centred on the CG
  EXPECT_NEAR(box.max().x(), 1.18, kPosTol);
  EXPECT_NEAR(box.max().y(), 0.2, kPosTol);  // radius 0.2 ft (docs/model.md §10)
  const tres::assets::Marker* tie = m.find_marker("tie_point");
  ASSERT_NE(tie, nullptr);
  // assimp holds node transforms in float32: kPosTol.
  EXPECT_NEAR((tie->position_ft - Eigen::Vector3d(-1.2, 0, 0)).norm(), 0.0, kPosTol);  // XLR aft
  // The nose node is translated: its positions are baked into rocket axes.
  EXPECT_NEAR(m.find("nose")->node_to_model.translation().x(), 0.68, kPosTol);
  EXPECT_EQ(m.triangle_count(), 216U);
}

TEST(AssetsCrewman, JointedFigureSizes) {
  const Model m = tres::assets::load_crewman();
  const std::map<std::string, std::string> parent_of = {{"torso", "crewman"},
                                                        {"head", "torso"},
                                                        {"visor", "head"},
                                                        {"upper_arm_left", "torso"},
                                                        {"upper_arm_right", "torso"},
                                                        {"forearm_left", "upper_arm_left"},
                                                        {"forearm_right", "upper_arm_right"},
                                                        {"hand_left", "forearm_left"},
                                                        {"hand_right", "forearm_right"},
                                                        {"thigh_left", "torso"},
                                                        {"thigh_right", "torso"},
                                                        {"shin_left", "thigh_left"},
                                                        {"shin_right", "thigh_right"},
                                                        {"foot_left", "shin_left"},
                                                        {"foot_right", "shin_right"}};
  for (const auto& [name, parent] : parent_of) {
    ASSERT_NE(m.find(name), nullptr) << name;
    EXPECT_EQ(m.find(name)->parent, parent) << name;
    EXPECT_TRUE(watertight(*m.find(name))) << name;
  }
  const Eigen::AlignedBox3d box = m.bounds_ft();
  EXPECT_NEAR(box.max().y(), 2.5, kPosTol);   // HMH above the CG
  EXPECT_NEAR(box.min().y(), -3.5, kPosTol);  // HMF below
  // Chest toward +x (toes and visor forward), right toward +z.
  EXPECT_GT(m.find("foot_right")->node_to_model.translation().z(), 0.0);
  Eigen::AlignedBox3d visor;
  for (const auto& v : m.find("visor")->positions_ft) visor.extend(v);
  EXPECT_GT(visor.min().x(), 0.0);
  const tres::assets::Marker* harness = m.find_marker("harness");
  ASSERT_NE(harness, nullptr);
  EXPECT_NEAR((harness->position_ft - Eigen::Vector3d(0, 1.5, 0)).norm(), 0.0, kPosTol);  // XLM2
}

TEST(AssetsLoader, MissingAndBrokenFilesNameTheFile) {
  const std::filesystem::path missing = std::filesystem::temp_directory_path() / "tres_no_such_model.gltf";
  try {
    (void)tres::assets::load_model(missing);
    FAIL() << "expected InputError";
  } catch (const tres::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  const std::filesystem::path broken = std::filesystem::temp_directory_path() / "tres_broken_model.gltf";
  std::ofstream(broken) << "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ {";
  try {
    (void)tres::assets::load_model(broken);
    FAIL() << "expected InputError";
  } catch (const tres::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(broken.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(broken);
}

TEST(AssetsGenerator, RegeneratesTheCommittedFilesByteForByte) {
  const std::filesystem::path src = TRES_SOURCE_DIR;
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "tres_test_assets_regen";
  std::filesystem::remove_all(out);
  const std::string cmd =
      "python3 '" + (src / "assets" / "generate_models.py").string() + "' --out '" + out.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"aircraft.gltf", "rocket.gltf", "crewman.gltf"}) {
    const std::string fresh = slurp(out / f);
    const std::string committed = slurp(src / "assets" / "models" / f);
    EXPECT_FALSE(fresh.empty()) << f;
    EXPECT_TRUE(fresh == committed) << f << " differs from the committed file: regenerate and commit it";
  }
  std::filesystem::remove_all(out);
}

}  // namespace
