// The scene description from a history row (hand-checked transforms), the cameras'
// projection, and the frame sampling (fixed rate, interpolation, slerp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "anim_fixture.hpp"
#include "tres/common/error.hpp"
#include "tres/render/animation.hpp"

using namespace tres::render;
using namespace tres::render::test_support;

namespace {

constexpr double kTol = 1e-9;  // transforms are products of a few exact rotations: ~1e-15 measured
const double kHalf = std::sqrt(0.5);

void expect_near(const Eigen::Vector3d& got, const Eigen::Vector3d& want, const char* what) {
  EXPECT_LT((got - want).norm(), kTol) << what << ": got " << got.transpose() << ", want " << want.transpose();
}

// The hand-checked row: aircraft rolled 90 deg right (R_EA = Rx(90 deg)), crewman upright in
// the aircraft (R_EM = Rx(90 deg), so R_AM = I), rocket axis along the aircraft's up axis
// (R_ER = Rx(90 deg) Rz(90 deg), q = (0.5, 0.5, -0.5, 0.5), so R_AR = Rz(90 deg), r1 = a2).
History hand_checked_row(double thrust = 1000.0, double line = 1.0) {
  return make_history({{"T", {0.2}},         {"PA1", {100.0}}, {"PA2", {10000.0}}, {"THAR", {90.0}}, {"AMA1", {1.0}},
                       {"AMA2", {2.0}},      {"AMA3", {3.0}},  {"ARA1", {-1.7}},   {"ARA2", {2.6}},  {"ARA3", {0.0}},
                       {"THRUST", {thrust}}, {"GEES", {8.0}},  {"S", {1.25}},      {"LINE", {line}}, {"CREW", {1.0}},
                       {"QM0", {kHalf}},     {"QM1", {kHalf}}, {"QR0", {0.5}},     {"QR1", {0.5}},   {"QR2", {-0.5}},
                       {"QR3", {0.5}}});
}

}  // namespace

TEST(Scene, HandCheckedRowInAircraftAxes) {
  const History h = hand_checked_row();
  const SceneState s = StateTrack(h).at_row(0);
  BoxScene box("aircraft");
  box.setup.sizes.tl_ft = 4.0;  // shorter than the 4.55 ft chord: drawn straight
  const Scene scene = build_scene(s, box.setup);
  EXPECT_EQ(scene.world, Scene::World::kAircraft);
  expect_near(scene.up_W, {0.0, 0.0, -1.0}, "earth's up in A (right wing down)");

  const SceneObject* fuselage = scene.find("aircraft", "fuselage");
  ASSERT_NE(fuselage, nullptr);
  EXPECT_LT((fuselage->model_to_W.matrix() - Eigen::Matrix4d::Identity()).norm(), kTol);

  // The box crewman spans exactly HMF below to HMH above: no scaling, R_AM = I.
  const SceneObject* torso = scene.find("crewman", "torso");
  ASSERT_NE(torso, nullptr);
  expect_near(torso->model_to_W.translation(), {1.0, 2.0, 3.0}, "crewman CG (AMA)");
  EXPECT_LT((torso->model_to_W.linear() - Eigen::Matrix3d::Identity()).norm(), kTol);

  const SceneObject* body = scene.find("rocket", "body");
  ASSERT_NE(body, nullptr);
  Eigen::Matrix3d Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_LT((body->model_to_W.linear() - Rz90).norm(), kTol);
  expect_near(body->model_to_W.translation(), {-1.7, 2.6, 0.0}, "rocket CG (ARA)");
  expect_near(body->model_to_W * Eigen::Vector3d(-1.2, 0, 0), {-1.7, 1.4, 0.0}, "model tie point");

  const SceneLine* line = scene.find_line("towline");
  ASSERT_NE(line, nullptr);
  ASSERT_EQ(line->points_W.size(), 2U);
  expect_near(line->points_W.front(), {-1.7, 1.4, 0.0}, "tie point CG - XLR r1");
  expect_near(line->points_W.back(), {1.0, 3.5, 3.0}, "harness CG + XLM1 m1 + XLM2 m2");

  const SceneLine* rail = scene.find_line("rail");
  ASSERT_NE(rail, nullptr);
  const double g = 7.0 * std::numbers::pi / 180.0;
  expect_near(rail->points_W.front(), {0, 0, 0}, "rail foot (seated CG)");
  expect_near(rail->points_W.back(), {-3.0 * std::sin(g), 3.0 * std::cos(g), 0.0}, "rail top along u_A");

  // Burning: two flame cones from the tail, pointing back along -r1.
  int flames = 0;
  for (const auto& o : scene.objects) {
    if (o.model != "flame") continue;
    ++flames;
    expect_near(o.model_to_W * Eigen::Vector3d::Zero(), {-1.7, 1.4, 0.0}, "flame base at the tail");
    EXPECT_LT((o.model_to_W * Eigen::Vector3d(-1, 0, 0)).y(), 1.4) << "flame points aft along -r1";
  }
  EXPECT_EQ(flames, 2);
  EXPECT_EQ(scene.find("aircraft", "canopy"), nullptr);

  ASSERT_GE(scene.hud.size(), 3U);
  EXPECT_EQ(scene.hud[0], "Condition 1: box-model test scene");
  EXPECT_EQ(scene.hud[1], "t = 0.200 s    phase: rail");
  EXPECT_EQ(scene.hud[2], "GEES 8.0 g    THRUST 1000 lbf");
}

TEST(Scene, WarningsOfADamagedRunCloseTheHud) {
  // `tres animate --accept-damaged` passes the run check's warnings: every frame shows them.
  const History h = hand_checked_row();
  BoxScene box("aircraft");
  box.setup.warnings = {"history.csv: 311 rows, summary.json says 725: truncated or edited"};
  const Scene scene = build_scene(StateTrack(h).at_row(0), box.setup);
  ASSERT_GE(scene.hud.size(), 1U);
  // A warning is one clause (no "; " to break at): one HUD line, however long.
  EXPECT_EQ(scene.hud.back(), "WARNING: history.csv: 311 rows, summary.json says 725: truncated or edited");
  box.setup.warnings.clear();
  EXPECT_EQ(build_scene(StateTrack(h).at_row(0), box.setup).hud.size(), scene.hud.size() - 1);
}

TEST(Scene, ChaseWorldIsEarthAxesAtTheCrewman) {
  const History h = hand_checked_row();
  BoxScene box("chase");
  const Scene scene = build_scene(StateTrack(h).at_row(0), box.setup);
  EXPECT_EQ(scene.world, Scene::World::kEarth);
  EXPECT_TRUE(scene.horizon);
  expect_near(scene.find("crewman", "torso")->model_to_W.translation(), {0, 0, 0}, "crewman at W's origin");
  const SceneObject* fuselage = scene.find("aircraft", "fuselage");
  // p_EA - p_EM = -R_EA AMA = -Rx(90 deg) (1, 2, 3) = -(1, -3, 2).
  expect_near(fuselage->model_to_W.translation(), {-1.0, 3.0, -2.0}, "aircraft point relative to the crewman");
  expect_near(fuselage->model_to_W.linear() * Eigen::Vector3d::UnitZ(), {0, -1, 0}, "right wing points down (E)");
}

TEST(Scene, NoFlameWithoutThrustNoLineAfterRelease) {
  BoxScene box;
  const History cold = hand_checked_row(0.0, 1.0);
  const Scene a = build_scene(StateTrack(cold).at_row(0), box.setup);
  EXPECT_EQ(a.find("flame", "cone"), nullptr);
  const History released = hand_checked_row(0.0, 2.0);
  const Scene b = build_scene(StateTrack(released).at_row(0), box.setup);
  EXPECT_EQ(b.find_line("towline"), nullptr);
  EXPECT_NE(b.hud[1].find("phase: coast"), std::string::npos);
}

TEST(Scene, SlackLineSagsDownwardWithItsLength) {
  const History h = hand_checked_row();
  BoxScene box;  // TL = 10 ft > the 4.55 ft chord
  const Scene scene = build_scene(StateTrack(h).at_row(0), box.setup);
  const SceneLine* line = scene.find_line("towline");
  ASSERT_NE(line, nullptr);
  ASSERT_GT(line->points_W.size(), 2U);
  expect_near(line->points_W.front(), {-1.7, 1.4, 0.0}, "slack line starts at the tie point");
  expect_near(line->points_W.back(), {1.0, 3.5, 3.0}, "slack line ends at the harness");
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < line->points_W.size(); ++i)
    length += (line->points_W[i + 1] - line->points_W[i]).norm();
  EXPECT_NEAR(length, 10.0, 1e-6) << "the drawn line is TL long";
  const Eigen::Vector3d mid = line->points_W[line->points_W.size() / 2];
  const Eigen::Vector3d chord_mid = 0.5 * (line->points_W.front() + line->points_W.back());
  EXPECT_LT((mid - chord_mid).dot(scene.up_W), -1.0) << "sags toward the ground";
}

TEST(Scene, PhaseNames) {
  EXPECT_EQ(phase_name(0, 0), "payout");
  EXPECT_EQ(phase_name(1, 0), "rail");
  EXPECT_EQ(phase_name(1, 1), "rail");
  EXPECT_EQ(phase_name(1, 2), "free");
  EXPECT_EQ(phase_name(2, 2), "coast");
}

TEST(Scene, UnknownCameraIsAnInputError) {
  BoxScene box("orbit");
  EXPECT_THROW((void)build_scene(SceneState{}, box.setup), tres::InputError);
}

TEST(Camera, PerspectiveProjectsKnownPointsToKnownPixels) {
  SceneCamera cam;
  cam.eye_W = {0, 0, 10};
  cam.target_W = {0, 0, 0};
  cam.up_W = {0, 1, 0};
  cam.fov_y_deg = 90.0;  // tan(45 deg) = 1: at 10 ft, +-10 ft fills the height
  const Eigen::Vector3d c = cam.to_pixel({0, 0, 0}, 200, 100);
  EXPECT_NEAR(c.x(), 100.0, 1e-9);
  EXPECT_NEAR(c.y(), 50.0, 1e-9);
  EXPECT_NEAR(c.z(), 10.0, 1e-9) << "clip w is the depth in front of the eye";
  const Eigen::Vector3d r = cam.to_pixel({5, 0, 0}, 200, 100);  // x_ndc = 0.5 / aspect 2 = 0.25
  EXPECT_NEAR(r.x(), 125.0, 1e-9);
  const Eigen::Vector3d u = cam.to_pixel({0, 5, 0}, 200, 100);  // y_ndc = 0.5, up on screen
  EXPECT_NEAR(u.y(), 25.0, 1e-9);
}

TEST(Camera, SideViewIsTheSheetsSideView) {
  BoxScene box("side");
  const Scene scene = build_scene(SceneState{}, box.setup);
  const SceneCamera& cam = scene.camera;
  EXPECT_EQ(cam.kind, SceneCamera::Kind::kOrthographic);
  const Eigen::Vector3d centre = cam.to_pixel(cam.target_W, 1280, 720);
  EXPECT_NEAR(centre.x(), 640.0, 1e-9);
  EXPECT_NEAR(centre.y(), 360.0, 1e-9);
  // Forward (x) to the right, up (y) up, 720 px for 2 * half_height ft.
  const double px_per_ft = 720.0 / (2.0 * cam.half_height_ft);
  const Eigen::Vector3d fwd = cam.to_pixel(cam.target_W + Eigen::Vector3d(10, 0, 0), 1280, 720);
  const Eigen::Vector3d up = cam.to_pixel(cam.target_W + Eigen::Vector3d(0, 10, 0), 1280, 720);
  EXPECT_NEAR(fwd.x() - 640.0, 10.0 * px_per_ft, 1e-9);
  EXPECT_NEAR(up.y() - 360.0, -10.0 * px_per_ft, 1e-9);
}

TEST(Sampling, FrameTimesAreFixedRate) {
  const auto t = frame_times(0.0, 1.0, 60, 4.0);
  ASSERT_EQ(t.size(), 241U);  // 1 s simulated = 4 s of video = 240 intervals
  EXPECT_DOUBLE_EQ(t[1] - t[0], 1.0 / 240.0);
  EXPECT_NEAR(t.back(), 1.0, 1e-12);
  EXPECT_EQ(frame_times(0.5, 0.5, 60, 4.0).size(), 1U);
  EXPECT_EQ(frame_times(0.0, 3.5, 60, 4.0).size(), 841U);
}

namespace {
// An analytic motion sampled at output interval dt: crewman moving linearly, turning at a
// constant rate about a fixed axis (so slerp between rows is exact), LINE switching at 0.1 s.
History analytic_history(double dt) {
  std::map<std::string, std::vector<double>> c;
  const auto n = static_cast<int>(std::lround(0.2 / dt));
  for (int i = 0; i <= n; ++i) {
    const double t = i * dt;
    c["T"].push_back(t);
    c["AMA1"].push_back(-3.0 * t);
    c["AMA2"].push_back(40.0 * t);
    c["THRUST"].push_back(1000.0 * t);
    c["LINE"].push_back(t < 0.1 - 1e-12 ? 0.0 : 1.0);
    const double half = 0.5 * 5.0 * t;  // 5 rad/s about E axis 3
    c["QM0"].push_back(std::cos(half));
    c["QM3"].push_back(std::sin(half));
  }
  return make_history(c);
}
}  // namespace

TEST(Sampling, InterpolationIsIndependentOfTheOutputInterval) {
  const History fine = analytic_history(0.005), coarse = analytic_history(0.02);
  const StateTrack a(fine), b(coarse);
  for (const double t : frame_times(0.0, 0.2, 60, 4.0)) {
    const SceneState sa = a.at(t), sb = b.at(t);
    EXPECT_NEAR((sa.p_AM_A - sb.p_AM_A).norm(), 0.0, 1e-9) << t;
    EXPECT_NEAR(sa.p_AM_A.y(), 40.0 * t, 1e-9) << t;
    EXPECT_NEAR(sa.thrust_lbf, 1000.0 * t, 1e-9) << t;
    // Constant-rate rotation: slerp between rows reproduces it exactly.
    EXPECT_NEAR(sa.q_EM.angularDistance(sb.q_EM), 0.0, 1e-9) << t;
    EXPECT_NEAR(sa.q_EM.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(5.0 * t, Eigen::Vector3d::UnitZ()))), 0.0,
                1e-9)
        << t;
  }
  // Discrete state holds the earlier row's value until the row where it changes.
  EXPECT_EQ(a.at(0.0999).line, 0);
  EXPECT_EQ(a.at(0.1).line, 1);
  EXPECT_EQ(a.at(-1.0).t_s, 0.0) << "clamped to the history";
  EXPECT_NEAR(a.at(9.0).t_s, 0.2, 1e-12);
}

TEST(Sampling, MissingColumnIsAnInputErrorNamingIt) {
  History h = make_history({{"T", {0.0}}});
  const auto it = std::find(h.names.begin(), h.names.end(), "QM2");
  h.columns.erase(h.columns.begin() + (it - h.names.begin()));
  h.names.erase(it);
  try {
    const StateTrack t(h);
    FAIL() << "no error";
  } catch (const tres::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("QM2"), std::string::npos) << e.what();
  }
}

TEST(Scene, HudCarriesTheVerdictInLinesOfAtMostSixtyCharacters) {
  Outcome o;
  o.text =
      "Extracted at 0.26 s; egress 0.33 s; miss 8.2 ft (wing_left at 0.36 s); tail +31 ft; snatch 24.7 g, "
      "pull 9.1 g; DRI 17.1";
  EXPECT_EQ(hud_verdict(o), o.text);  // success unknown: the line alone
  o.success = true;
  const std::string verdict = hud_verdict(o);
  EXPECT_EQ(verdict, "SUCCESS: " + o.text);
  o.success = false;
  EXPECT_EQ(hud_verdict(o).substr(0, 9), "FAILURE: ");
  EXPECT_EQ(hud_verdict(Outcome{}), "");

  const auto lines = hud_verdict_lines(verdict, 60);
  ASSERT_EQ(lines.size(), 3U);
  EXPECT_EQ(lines[0], "SUCCESS: Extracted at 0.26 s; egress 0.33 s;");
  EXPECT_EQ(lines[1], "    miss 8.2 ft (wing_left at 0.36 s); tail +31 ft;");
  EXPECT_EQ(lines[2], "    snatch 24.7 g, pull 9.1 g; DRI 17.1");
  // Every clause is kept, in order: the lines joined give the verdict back.
  std::string joined;
  for (const auto& l : lines) joined += (joined.empty() ? "" : " ") + l.substr(l.starts_with("    ") ? 4 : 0);
  EXPECT_EQ(joined, verdict);
  // A clause longer than the limit gets its own line; UTF-8 counts characters, not bytes.
  const auto long_clause = hud_verdict_lines("a; " + std::string(70, 'x') + "; b", 60);
  ASSERT_EQ(long_clause.size(), 3U);
  EXPECT_EQ(long_clause[1], "    " + std::string(70, 'x') + ";");
  EXPECT_EQ(hud_verdict_lines("\u2212\u2212\u2212; \u2212\u2212\u2212", 8).size(), 1U);  // 8 characters, 20 bytes

  BoxScene box;
  box.setup.verdict = verdict;
  const Scene scene = build_scene(mid_escape_state(), box.setup);
  ASSERT_EQ(scene.hud.size(), 4U + 3U);
  EXPECT_EQ(scene.hud[3], "camera: aircraft");
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(scene.hud[4 + i], lines[i]);
  box.setup.verdict.clear();
  EXPECT_EQ(build_scene(mid_escape_state(), box.setup).hud.size(), 4U);  // no verdict, no line
}
