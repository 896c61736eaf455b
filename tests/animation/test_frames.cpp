// Rendered frames: a known point on a known pixel, the golden frame (exact on the matching
// stack fingerprint), determinism, and tres animate end to end on tiny clips (PNG frames,
// MP4 through ffmpeg, --no-frames, progress, missing ffmpeg, bad input).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include "anim_fixture.hpp"
#include "tres/common/atomic_file.hpp"
#include "tres/common/error.hpp"
#include "tres/image/image.hpp"
#include "tres/render/animation.hpp"
#include "tres/render/sheets.hpp"
#include "tres/test_support/synthetic_run.hpp"

namespace fs = std::filesystem;
using namespace tres::render;
using namespace tres::render::test_support;
namespace image = tres::image;
namespace assets = tres::assets;

namespace {

FigureMaker& maker() {
  // Made at once, not on a worker: a FigureMaker that outlives main must have Mesa set up before
  // its destructor is registered (sheets.hpp).
  static FigureMaker m(std::make_unique<Renderer>(), std::make_unique<TextEngine>());
  return m;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

image::Image golden_frame() {
  BoxScene box("aircraft");
  const Scene scene = build_scene(mid_escape_state(), box.setup);
  SceneRenderer r(maker().renderer(), maker().text(), box.library);
  return r.render(scene, {640, 360, 4});
}

bool have(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

/// "N,W,H" from ffprobe: frames decoded, width, height.
std::string probe(const fs::path& mp4) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 '" +
      mp4.string() + "'";
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof(buf), p) != nullptr) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

int count_frames(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().starts_with("frame-") ? 1 : 0;
  return n;
}

bool any_partial(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".partial") != std::string::npos) return true;
  }
  return false;
}

fs::path synthetic_run(const std::string& name) {
  const fs::path dir = temp_dir("anim_run_" + name);
  SyntheticRun run;
  run.duration_s = 0.2;
  write_synthetic_run(dir, run);
  return dir;
}

AnimationOptions tiny_clip() {
  AnimationOptions o;
  o.fps = 60;
  o.pace = "constant";
  o.slowmo = 1.0;
  o.camera = "aircraft";
  o.width = 320;
  o.height = 180;
  o.t_start_s = 0.1;
  o.t_end_s = 0.15;  // 0.05 s at 60 frames per simulated second: 4 frames
  return o;
}

}  // namespace

TEST(Frame, KnownPointLandsOnKnownPixel) {
  // One emissive cube 0.2 ft wide at a point the camera maps to pixel (100.5, 50.5) region.
  MeshLibrary lib;
  assets::Model cube;
  cube.name = "probe";
  cube.parts.push_back(box_part("cube", {-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}));
  lib.add(cube);
  Scene scene;
  scene.camera.eye_W = {0, 0, 10};
  scene.camera.target_W = {0, 0, 0};
  scene.camera.fov_y_deg = 90.0;
  scene.background = {0.0F, 0.0F, 0.0F};
  const Eigen::Vector3d p_W(2.5, -2.5, 0.0);
  Eigen::Affine3d at = Eigen::Affine3d::Identity();
  at.translation() = p_W;
  scene.objects.push_back({"probe", "cube", at, {1.0F, 0.0F, 0.0F}, 1.0F, true});
  const Eigen::Vector3d px = scene.camera.to_pixel(p_W, 200, 100);
  EXPECT_NEAR(px.x(), 112.5, 1e-9);  // (2.5 / 10) / aspect 2 = 0.125 -> 100 + 12.5
  EXPECT_NEAR(px.y(), 62.5, 1e-9);   // -0.25 in NDC -> 50 + 12.5
  SceneRenderer r(maker().renderer(), maker().text(), lib);
  const image::Image img = r.render(scene, {200, 100, 1});
  const auto* hit = img.at(112, 62);
  EXPECT_EQ(hit[0], 255);
  EXPECT_EQ(hit[1], 0);
  const auto* miss = img.at(100, 50);
  EXPECT_EQ(miss[0], 0) << "the image centre stays background";
}

TEST(Frame, GoldenFrame) {
  const image::Image img = golden_frame();
  const std::string fingerprint = maker().fingerprint();
  const fs::path store = fs::path(TRES_SOURCE_DIR) / "tests" / "golden";
  const fs::path dir = store / fingerprint_key(fingerprint);
  const std::string name = "animation-frame.png";
  const char* update = std::getenv("TRES_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    fs::create_directories(dir);
    tres::write_file_atomic(dir / "fingerprint.txt", fingerprint + "\n");
    image::write_png(dir / name, img, {{"stack_fingerprint", fingerprint}});
    std::cout << "updated " << (dir / name).string() << "\n";
    return;
  }
  std::string stored = fs::exists(dir / "fingerprint.txt") ? read_text(dir / "fingerprint.txt") : "";
  if (!stored.empty() && stored.back() == '\n') stored.pop_back();
  if (stored != fingerprint || !fs::exists(dir / name)) {
    std::string known;
    for (const auto& e : fs::directory_iterator(store)) {
      if (fs::exists(e.path() / "fingerprint.txt")) known += "\n  " + read_text(e.path() / "fingerprint.txt");
    }
    GTEST_SKIP() << "no golden " << name << " for this stack:\n  " << fingerprint << "\nstored stacks:" << known
                 << "(make one with TRES_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden)";
  }
  const image::Image want = image::read_png(dir / name).image;
  if (!image::pixels_equal(img, want)) {
    int differ = 0;
    for (std::size_t i = 0; i + 3 < img.rgba.size() && img.rgba.size() == want.rgba.size(); i += 4) {
      differ +=
          (img.rgba[i] != want.rgba[i] || img.rgba[i + 1] != want.rgba[i + 1] || img.rgba[i + 2] != want.rgba[i + 2])
              ? 1
              : 0;
    }
    const fs::path actual = fs::path(TRES_BINARY_DIR) / ("golden-actual-" + name);
    image::write_png(actual, img, {{"stack_fingerprint", fingerprint}});
    FAIL() << differ << " pixels differ from " << (dir / name).string() << "; this run's frame: " << actual.string();
  }
}

TEST(Frame, DeterministicAcrossRendersAndContexts) {
  const image::Image a = golden_frame();
  const image::Image b = golden_frame();
  EXPECT_TRUE(image::pixels_equal(a, b));
  // A second, independent context (as a second process would make) gives the same pixels.
  FigureMaker other;
  BoxScene box("aircraft");
  SceneRenderer r(other.renderer(), other.text(), box.library);
  const image::Image c = r.render(build_scene(mid_escape_state(), box.setup), {640, 360, 4});
  EXPECT_EQ(image::pixel_hash(a), image::pixel_hash(c));
  // And the first context still works after the second one came and went.
  const image::Image d = golden_frame();
  EXPECT_TRUE(image::pixels_equal(a, d));
}

TEST(Animate, TinyClipFramesAndMp4) {
  const fs::path run = synthetic_run("clip");
  const fs::path out = temp_dir("anim_clip");
  const AnimationResult r = animate_run(run, out, tiny_clip());
  EXPECT_EQ(r.frames, 4);
  EXPECT_EQ(count_frames(out), 4);
  ASSERT_TRUE(fs::exists(out / "frame-00003.png"));
  const auto png = image::read_png(out / "frame-00003.png");
  EXPECT_EQ(png.image.width, 320);
  EXPECT_EQ(png.metadata.at("t_s"), "0.150000");
  EXPECT_EQ(png.metadata.at("stack_fingerprint"), maker().fingerprint());
  EXPECT_FALSE(any_partial(out));
  if (!have("ffmpeg"))
    GTEST_SKIP() << "ffmpeg is not installed: the MP4 half of this test is skipped (" << r.note << ")";
  EXPECT_TRUE(r.video_written) << r.note;
  ASSERT_TRUE(fs::exists(out / "animation.mp4"));
  if (!have("ffprobe")) GTEST_SKIP() << "ffprobe is not installed: cannot count the MP4's frames";
  EXPECT_EQ(probe(out / "animation.mp4"), "320,180,4");
}

TEST(Animate, DeterministicFramesAcrossRuns) {
  const fs::path run = synthetic_run("det");
  AnimationOptions o = tiny_clip();
  o.write_video = false;
  const fs::path a = temp_dir("anim_det_a"), b = temp_dir("anim_det_b");
  (void)animate_run(run, a, o);
  (void)animate_run(run, b, o);
  for (int k = 0; k < 4; ++k) {
    const std::string f = "frame-0000" + std::to_string(k) + ".png";
    EXPECT_TRUE(image::pixels_equal(image::read_png(a / f).image, image::read_png(b / f).image)) << f;
  }
}

TEST(Animate, NoFramesWritesOnlyTheVideo) {
  if (!have("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path out = temp_dir("anim_noframes");
  AnimationOptions o = tiny_clip();
  o.write_frames = false;
  o.write_gif = true;
  const AnimationResult r = animate_run(synthetic_run("noframes"), out, o);
  EXPECT_EQ(r.frames, 4);
  EXPECT_EQ(count_frames(out), 0);
  EXPECT_TRUE(r.video_written) << r.note;
  EXPECT_TRUE(r.gif_written) << r.note;
  EXPECT_TRUE(fs::exists(out / "animation.mp4"));
  EXPECT_TRUE(fs::exists(out / "animation.gif"));
  EXPECT_FALSE(any_partial(out));
}

TEST(Animate, MissingFfmpegStillWritesFramesAndSaysWhy) {
  const fs::path out = temp_dir("anim_noffmpeg");
  AnimationOptions o = tiny_clip();
  o.ffmpeg = "/nonexistent/ffmpeg";
  const AnimationResult r = animate_run(synthetic_run("noffmpeg"), out, o);
  EXPECT_EQ(count_frames(out), 4);
  EXPECT_FALSE(r.video_written);
  EXPECT_NE(r.note.find("ffmpeg not found"), std::string::npos) << r.note;
  EXPECT_FALSE(fs::exists(out / "animation.mp4"));
}

TEST(Animate, ProgressReportsFramesRateAndTimeLeft) {
  const fs::path out = temp_dir("anim_progress");
  AnimationOptions o = tiny_clip();
  o.write_video = false;
  o.progress = true;
  testing::internal::CaptureStderr();
  (void)animate_run(synthetic_run("progress"), out, o);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("frame 4/4"), std::string::npos) << err;
  EXPECT_NE(err.find("frames/s"), std::string::npos) << err;
  EXPECT_NE(err.find("left"), std::string::npos) << err;
  o.progress = false;
  testing::internal::CaptureStderr();
  (void)animate_run(synthetic_run("progress"), out, o);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(Animate, BadInputIsAnInputError) {
  const fs::path run = synthetic_run("bad");
  const fs::path out = temp_dir("anim_bad");
  const auto message = [&](AnimationOptions o) {
    try {
      (void)animate_run(run, out, o);
    } catch (const tres::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no InputError)");
  };
  AnimationOptions o = tiny_clip();
  o.fps = 0;
  // The library names AnimationOptions' members; tres animate shows them as --fps, --camera, --end.
  EXPECT_EQ(message(o).rfind("fps: ", 0), 0U) << message(o);
  o = tiny_clip();
  o.width = 321;
  EXPECT_NE(message(o).find("even"), std::string::npos);
  o = tiny_clip();
  o.camera = "orbit";
  EXPECT_EQ(message(o).rfind("camera: ", 0), 0U) << message(o);
  o = tiny_clip();
  o.t_start_s = 0.3;
  o.t_end_s = 0.1;
  EXPECT_EQ(message(o).rfind("t_end_s: ", 0), 0U) << message(o);
  EXPECT_THROW((void)animate_run(out / "no-such-run", out, tiny_clip()), tres::InputError);
}

TEST(Animate, CommandLineExitCodes) {
  const fs::path run = synthetic_run("cli");
  const fs::path out = temp_dir("anim_cli");
  const std::string exe = TRES_EXE;
  const auto status = [](const std::string& cmd) {
    const int s = std::system((cmd + " >/dev/null 2>&1").c_str());
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  };
  EXPECT_EQ(status(exe + " animate '" + run.string() + "' -o '" + out.string() + "' --size 100x"), 2);
  EXPECT_EQ(status(exe + " animate '" + run.string() + "' -o '" + out.string() + "' --camera orbit"), 2);
  EXPECT_EQ(status(exe + " animate '" + run.string() + "' -o '" + out.string() +
                   "' --size 160x90 --start 0.1 --end 0.12 --fps 50 --slowmo 1 --no-video"),
            0);
  EXPECT_EQ(count_frames(out), 2);
}

TEST(Frame, HudDrawsTheVerdictBelowTheOtherLines) {
  BoxScene box("aircraft");
  SceneRenderer r(maker().renderer(), maker().text(), box.library);
  const image::Image without = r.render(build_scene(mid_escape_state(), box.setup), {1280, 720, 1});
  box.setup.verdict = "SUCCESS: Extracted at 0.26 s; egress 0.33 s; miss 8.2 ft (wing_left at 0.36 s)";
  const Scene scene = build_scene(mid_escape_state(), box.setup);
  ASSERT_EQ(scene.hud.size(), 6U);  // title, time, force, camera, two verdict lines
  const image::Image with = r.render(scene, {1280, 720, 1});
  // At 720 px the HUD's text is 16 px on 23.2 px lines from y = 19.2 (scene_renderer.cpp): the
  // verdict's lines 4 and 5 span y = 112 to 158. White text there only with the verdict.
  const auto white = [](const image::Image& img, int y0, int y1) {
    std::size_t n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = 10; x < 900; ++x) {
        const auto* p = img.at(x, y);
        n += (p[0] >= 245 && p[1] >= 245 && p[2] >= 245) ? 1 : 0;
      }
    }
    return n;
  };
  EXPECT_GT(white(with, 114, 133), 300U);
  EXPECT_GT(white(with, 137, 156), 200U);
  EXPECT_LT(white(without, 114, 158), 20U);
  // The lines above are the same in both frames.
  EXPECT_EQ(white(with, 20, 110), white(without, 20, 110));
  image::write_png(fs::path(TRES_BINARY_DIR) / "frame-with-verdict.png", with);
}
