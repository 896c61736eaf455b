// What a frame tells (render/story.hpp, schedule.hpp): the review pace's frame instants, the
// trail and the timeline's cursor where they belong in a frame, the highlight at a strike and
// not in a clean run, the follow camera's size of the crewman at the nearest approach, and
// the review insets on the sheet's axes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "anim_fixture.hpp"
#include "tres/image/image.hpp"
#include "tres/render/animation.hpp"
#include "tres/render/plot.hpp"
#include "tres/render/schedule.hpp"
#include "tres/render/sheets.hpp"
#include "tres/render/story.hpp"
#include "tres/test_support/synthetic_run.hpp"

namespace fs = std::filesystem;
using namespace tres::render;
using namespace tres::render::test_support;
namespace image = tres::image;

namespace {

FigureMaker& maker() {
  // Made at once, not on a worker: a FigureMaker that outlives main must have Mesa set up before
  // its destructor is registered (sheets.hpp).
  static FigureMaker m(std::make_unique<Renderer>(), std::make_unique<TextEngine>());
  return m;
}

fs::path synthetic_v2(const std::string& name) {
  const fs::path dir = fs::path(TRES_BINARY_DIR) / "tests_tmp" / ("story_" + name);
  fs::remove_all(dir);
  SyntheticRun run;
  run.format_version = 2;
  write_synthetic_run(dir, run);
  return dir;
}

struct Pixel {
  int r, g, b;
};

// The best match to `want` within +-r px of (x, y): the distance in RGB.
double nearest_colour(const image::Image& img, double x, double y, Pixel want, int r = 2) {
  double best = 1e9;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int xi = static_cast<int>(std::floor(x)) + dx, yi = static_cast<int>(std::floor(y)) + dy;
      if (xi < 0 || yi < 0 || xi >= img.width || yi >= img.height) continue;
      const auto* p = img.at(xi, yi);
      best = std::min(best, std::hypot(p[0] - want.r, p[1] - want.g, p[2] - want.b));
    }
  }
  return best;
}

struct Framed {
  RunData run;
  StateTrack track;
  BoxScene box;
  Story story;
  Framed(const fs::path& dir, const std::string& camera, Layout layout, int w, int h)
      : run(read_run(dir)),
        track(run.history),
        box(camera),
        story(make_story(run, track, BodySizes::from(run.scenario), &box.aircraft, track.t_first(), track.t_last(),
                         layout, w, h)) {}
  Scene scene(double t_s, const FrameTime& f) const {
    const SceneState s = track.at(t_s);
    Scene sc = build_scene(s, box.setup);
    tell_story(sc, s, story, f, box.setup.camera);
    return sc;
  }
};

}  // namespace

TEST(Schedule, ReviewPaceFrameTimes) {
  // Launch 0, box exit 0.5 (4x to 1.0 s), key 0.3 (16x from 0.2 to 0.4, held 1 s), end 2 s.
  const int fps = 30;
  const auto f = review_schedule(0.0, 2.0, fps, {0.5, 0.3});
  // Video: 0.2*4 + 0.1*16 + 1 (hold) + 0.1*16 + 0.6*4 + 1.0*1 = 8.4 s: 253 frames.
  ASSERT_EQ(f.size(), 253U);
  EXPECT_NEAR(f[12].t_s, 12.0 / (fps * 4.0), 1e-12);  // 4x before the key window
  EXPECT_DOUBLE_EQ(f[12].slowmo, 4.0);
  // Video 0.8 s is t = 0.2; then 16x: frame 30 (video 1.0 s) at 0.2 + 0.2 / 16.
  EXPECT_NEAR(f[30].t_s, 0.2 + 0.2 / 16.0, 1e-12);
  EXPECT_DOUBLE_EQ(f[30].slowmo, 16.0);
  // The hold: video 2.4 to 3.4 s at t = 0.3 exactly.
  int held = 0;
  for (const auto& x : f) {
    if (x.held) {
      ++held;
      EXPECT_DOUBLE_EQ(x.t_s, 0.3);
    }
  }
  EXPECT_EQ(held, 30);
  // After the box exit + 0.5 s (video 7.4 s), 1x: frame 240 (video 8.0 s) at 1.0 + 0.6.
  EXPECT_NEAR(f[240].t_s, 1.6, 1e-12);
  EXPECT_DOUBLE_EQ(f[240].slowmo, 1.0);
  EXPECT_DOUBLE_EQ(f.back().t_s, 2.0);
  for (std::size_t k = 1; k < f.size(); ++k) {
    EXPECT_GE(f[k].t_s, f[k - 1].t_s);
    EXPECT_NEAR(f[k].video_s, static_cast<double>(k) / fps, 1e-12);
  }
  EXPECT_DOUBLE_EQ(video_time_of(f, 0.3), 2.4);
}

TEST(Schedule, ConstantPaceIsTheOldFrameTimes) {
  const auto f = constant_schedule(0.1, 0.9, 60, 2.5);
  const auto t = frame_times(0.1, 0.9, 60, 2.5);
  ASSERT_EQ(f.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_DOUBLE_EQ(f[k].t_s, t[k]);
}

TEST(Story, TrailAndTimelineCursorInTheFrame) {
  Framed fr(synthetic_v2("trail"), "side", Layout::kSingle, 960, 540);
  const double t = 0.8;
  const FrameTime ft{t, 4.0, false, t * 4.0};
  const Scene scene = fr.scene(t, ft);
  SceneRenderer r(maker().renderer(), maker().text(), fr.box.library);
  const image::Image img = r.render(scene, {960, 540, 4});
  image::write_png(fs::path(TRES_BINARY_DIR) / "story-trail.png", img);
  // The crewman's trail (sheet blue, fading) where the path 0.1 s ago projects; nothing of it
  // where it has not been yet.
  const std::size_t i = static_cast<std::size_t>(std::lround((t - 0.1) / Story::kTrailStep_s));
  const Eigen::Vector3d q = scene.camera.to_pixel(scene.T_WA * fr.story.crew_A[i], 960, 540);
  const Pixel blue{31, 79, 180};
  EXPECT_LT(nearest_colour(img, q.x(), q.y(), blue, 2), 60.0) << "at " << q.x() << ", " << q.y();
  const Eigen::Vector3d later = scene.camera.to_pixel(scene.T_WA * fr.story.crew_A.back(), 960, 540);
  if (later.x() > 0 && later.x() < 960 && later.y() > 0 && later.y() < 460) {
    EXPECT_GT(nearest_colour(img, later.x(), later.y(), blue, 1), 60.0);
  }
  // The cursor (yellow) at the instant's x on the bar; not 40 px beside it.
  const Rect bar = timeline_bar({0, 0, 960, 540});
  const double x = timeline_x(bar, fr.story.timeline_t0, fr.story.timeline_t1, t);
  const Pixel yellow{255, 210, 60};
  const double y = 0.5 * (bar.y0 + bar.y1);
  EXPECT_LT(nearest_colour(img, x, y, yellow, 1), 30.0);
  EXPECT_GT(nearest_colour(img, x + 40, y, yellow, 1), 80.0);
  EXPECT_GT(nearest_colour(img, x - 40, y, yellow, 1), 80.0);
}

TEST(Story, StrikeHighlightOnlyAtTheStrike) {
  Framed clean(synthetic_v2("clean"), "aircraft", Layout::kSingle, 960, 540);
  Framed struck(synthetic_v2("struck"), "aircraft", Layout::kSingle, 960, 540);
  Outcome& o = struck.run.summary.outcome;
  o.success = false;
  o.clearance_ft = -1.0;
  o.clearance_t_s = 0.5;
  o.clearance_part = "wing_left";
  struck.story = make_story(struck.run, struck.track, BodySizes::from(struck.run.scenario), &struck.box.aircraft,
                            struck.track.t_first(), struck.track.t_last(), Layout::kSingle, 960, 540);
  ASSERT_TRUE(struck.story.key);
  EXPECT_TRUE(struck.story.key->strike);
  EXPECT_EQ(struck.story.key->label, "STRIKE wing_left \u22121.0 ft at 0.50 s");
  ASSERT_TRUE(struck.story.key_point_A);
  // The closest point lies on the box wing (x -6..5, y -4..-3, z -25..-2.5).
  EXPECT_GE(struck.story.key_point_A->z(), -25.0 - 1e-9);
  EXPECT_LE(struck.story.key_point_A->z(), -2.5 + 1e-9);
  const auto tinted = [](const Scene& s) {
    const SceneObject* w = s.find("aircraft", "wing_left");
    const SceneObject* r = s.find("aircraft", "wing_right");
    return w != nullptr && r != nullptr && !(w->color == r->color);
  };
  const auto rings = [](const Scene& s) {
    return std::count_if(s.markers.begin(), s.markers.end(), [](const SceneMarker& m) { return m.on_top; });
  };
  const Scene at_strike = struck.scene(0.5, {0.5, 16.0, true, 3.0});
  EXPECT_TRUE(tinted(at_strike));
  EXPECT_EQ(rings(at_strike), 1);
  const Scene before = struck.scene(0.3, {0.3, 4.0, false, 1.2});
  EXPECT_FALSE(tinted(before));
  EXPECT_EQ(rings(before), 0);
  // The clean run's nearest approach (miss 8.2 ft at 0.36 s) is tinted amber, not red.
  const Scene clean_key = clean.scene(0.36, {0.36, 16.0, true, 2.0});
  ASSERT_TRUE(clean.story.key);
  EXPECT_FALSE(clean.story.key->strike);
  const SceneObject* w = clean_key.find("aircraft", "wing_left");
  ASSERT_NE(w, nullptr);
  EXPECT_GT(w->color.y(), 0.3F);  // amber has green; the strike's red has almost none
  const SceneObject* ws = at_strike.find("aircraft", "wing_left");
  EXPECT_LT(ws->color.y(), 0.2F);
  // In pixels: the strike frame has strongly red pixels (the tinted wing, the ring, the label);
  // the same instant of the clean run has far fewer.
  SceneRenderer r(maker().renderer(), maker().text(), struck.box.library);
  const auto reds = [](const image::Image& img) {
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        const auto* p = img.at(x, y);
        n += (p[0] > 170 && p[1] < 90 && p[2] < 90) ? 1 : 0;
      }
    }
    return n;
  };
  const std::size_t with = reds(r.render(at_strike, {960, 540, 1}));
  const std::size_t without = reds(r.render(clean.scene(0.5, {0.5, 4.0, false, 3.0}), {960, 540, 1}));
  EXPECT_GT(with, without + 2000U);
}

TEST(Story, ReviewInsetsOnTheSheetsAxes) {
  Framed fr(synthetic_v2("review"), "aircraft", Layout::kReview, 960, 540);
  const double t = 0.6;
  const Scene scene = fr.scene(t, {t, 4.0, false, 2.4});
  ASSERT_EQ(scene.insets.size(), 2U);
  SceneRenderer r(maker().renderer(), maker().text(), fr.box.library);
  const image::Image img = r.render(scene, {960, 540, 4});
  image::write_png(fs::path(TRES_BINARY_DIR) / "story-review.png", img);
  const ReviewRects rects = review_rects(960, 540);
  EXPECT_LT(scene.view_px.x1, rects.side.x0);
  // The crewman's current point on each inset: the sheet's blue at the Axes' pixel of his
  // (AMA1, AMA2) and (AMA1, AMA3), as on the sheet's side and top views.
  const Eigen::Vector3d p_A = fr.track.at(t).p_AM_A;
  for (const SceneInset& in : scene.insets) {
    const Axes axes(in.frame_px, in.x_lo, in.x_hi, in.y_lo, in.y_hi, in.y_down);
    const Eigen::Vector2d q = project(in.y_down ? View::kTop : View::kSide, p_A);
    const Point px = axes.to_px(q.x(), q.y());
    EXPECT_TRUE(in.frame_px.contains(px));
    EXPECT_LT(nearest_colour(img, px.x, px.y, {31, 79, 180}, 1), 40.0) << in.title;
    // Equal aspect: ft per px the same on both axes.
    EXPECT_NEAR((in.x_hi - in.x_lo) / in.frame_px.width(), (in.y_hi - in.y_lo) / in.frame_px.height(), 1e-9);
  }
}

TEST(Story, FollowCameraShowsTheCrewmanAtLeast48PxTall) {
  // Condition 1 as tres run writes it; at the nearest approach, 960x540, his head-to-feet
  // extent on screen is at least 48 px.
  const fs::path dir = fs::path(TRES_BINARY_DIR) / "tests_tmp" / "story_cond1";
  fs::remove_all(dir);
  const std::string cmd = std::string(TRES_EXE) + " run " + TRES_SOURCE_DIR +
                          "/report/conditions/condition-01.yaml -o " + dir.string() + " -q";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const RunData run = read_run(dir);
  const StateTrack track(run.history);
  const BodySizes sizes = BodySizes::from(run.scenario);
  const tres::assets::Model aircraft = box_aircraft();
  const Story story =
      make_story(run, track, sizes, &aircraft, track.t_first(), track.t_last(), Layout::kSingle, 960, 540);
  ASSERT_TRUE(story.key);
  EXPECT_FALSE(story.key->strike);
  BoxScene box("follow");
  box.setup.sizes = sizes;
  const SceneState s = track.at(story.key->t_s);
  Scene scene = build_scene(s, box.setup);
  tell_story(scene, s, story, {s.t_s, 16.0, true, 3.0}, "follow");
  const Eigen::Vector3d up_A = s.R_AM().col(1);
  const Eigen::Vector3d head =
      scene.camera.to_pixel(scene.T_WA * tres::model::head_point(s.p_AM_A, up_A, sizes), 960, 540);
  const Eigen::Vector3d feet =
      scene.camera.to_pixel(scene.T_WA * tres::model::feet_point(s.p_AM_A, up_A, sizes), 960, 540);
  const double extent = std::hypot(head.x() - feet.x(), head.y() - feet.y());
  std::printf("crewman on screen at the nearest approach (%.3f s): %.1f px\n", story.key->t_s, extent);
  EXPECT_GE(extent, 48.0);
  // And on screen, above the timeline.
  for (const auto& p : {head, feet}) {
    EXPECT_GT(p.z(), 0.0);
    EXPECT_GT(p.x(), 0.0);
    EXPECT_LT(p.x(), 960.0);
    EXPECT_GT(p.y(), 0.0);
    EXPECT_LT(p.y(), 540.0);
  }
}
