// The report's animations (on by default): one MP4 per run (H.264, yuv420p, 30 fps, at least
// 960x540, moov before mdat), a poster each, the page's gallery (video elements with controls,
// preload none, poster and source; failures by clearance first, then successes by miss) as
// headless Chromium sees it; a rerun renders nothing; a damaged MP4 is redone, saying why.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "../cli/cli_harness.hpp"
#include "report_test_util.hpp"

namespace tres::test {
namespace {

namespace fs = std::filesystem;

std::string capture(const std::string& cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

bool have(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

#ifdef TRES_TEST_HAVE_RENDER
TEST(ReportAnimations, VideosPostersGalleryIncrementalAndRedoneWhenDamaged) {
  if (!have("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed: the report makes no videos";
  const TempDir tmp("report_animations");
  const fs::path out = tmp / "out";
  const std::string args =
      "report --only 1,8b --jobs 2 -o " + out.string() + " --conditions " + source_path("report/conditions");
  const auto first = run_tres(args, tmp);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.err.find("2 animations (2 made)"), std::string::npos) << first.err;
  for (const char* run : {"1", "8b"}) {
    SCOPED_TRACE(run);
    const fs::path mp4 = out / "animations" / run / "animation.mp4";
    ASSERT_TRUE(fs::exists(mp4));
    EXPECT_TRUE(fs::exists(out / "animations" / run / "poster.png"));
    if (have("ffprobe")) {
      const std::string probe = capture(
          "ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,pix_fmt,width,height,"
          "r_frame_rate -of csv=p=0 '" +
          mp4.string() + "'");
      EXPECT_EQ(probe, "h264,960,540,yuv420p,30/1\n");
    }
    const std::string bytes = slurp(mp4);
    const auto moov = bytes.find("moov"), mdat = bytes.find("mdat");
    ASSERT_NE(moov, std::string::npos);
    ASSERT_NE(mdat, std::string::npos);
    EXPECT_LT(moov, mdat) << "+faststart: the index before the data";
  }
  const auto rj = nlohmann::json::parse(slurp(out / "report.json"));
  for (const auto& r : rj["runs"]) {
    EXPECT_EQ(r["animation"], "animations/" + r["run"].get<std::string>() + "/animation.mp4");
    EXPECT_EQ(r["poster"], "animations/" + r["run"].get<std::string>() + "/poster.png");
  }

  // The page as a browser reads it: each video with controls, preload none, a poster and an
  // MP4 source; 8b (a strike) before 1 (a success); no script.
  std::string page = slurp(out / "index.html");
  if (have("chromium")) {
    const std::string dom = capture(
        "timeout 120 chromium --headless --no-sandbox --disable-gpu --no-first-run "
        "--disable-background-networking --user-data-dir=" +
        (tmp / "profile").string() + " --dump-dom file://" + fs::absolute(out / "index.html").string() +
        " 2>/dev/null");
    ASSERT_FALSE(dom.empty());
    page = dom;
  }
  EXPECT_EQ(page.find("<script"), std::string::npos);
  const std::regex video_re(R"re(<figure id="video-([^"]+)"><video ([^>]*)><source src="([^"]+)" type="video/mp4">)re");
  std::vector<std::string> order;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), video_re); it != std::sregex_iterator(); ++it) {
    const std::string run = (*it)[1].str(), attrs = (*it)[2].str();
    order.push_back(run);
    EXPECT_NE(attrs.find("controls"), std::string::npos) << attrs;
    EXPECT_NE(attrs.find("preload=\"none\""), std::string::npos) << attrs;
    EXPECT_NE(attrs.find("poster=\"animations/" + run + "/poster.png\""), std::string::npos) << attrs;
    EXPECT_EQ((*it)[3].str(), "animations/" + run + "/animation.mp4");
  }
  EXPECT_EQ(order, (std::vector<std::string>{"8b", "1"}));

  // Nothing changed: nothing rendered.
  const auto again = run_tres(args, tmp);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("2 animations (0 made)"), std::string::npos) << again.err;

  // A damaged video (cut short) is redone, naming it; the redone one is whole again.
  const fs::path mp4 = out / "animations" / "1" / "animation.mp4";
  const auto size = fs::file_size(mp4);
  fs::resize_file(mp4, size / 2);
  const auto redo = run_tres(args, tmp);
  ASSERT_EQ(redo.exit_code, 0) << redo.err;
  EXPECT_NE(redo.err.find("animations 1: redone: animations/1/animation.mp4"), std::string::npos) << redo.err;
  EXPECT_NE(redo.err.find("2 animations (1 made)"), std::string::npos) << redo.err;
  EXPECT_EQ(fs::file_size(mp4), size);
  std::printf("fault cases on animation.mp4: 1 tried, 1 redone, 0 refused\n");
}
#endif

}  // namespace
}  // namespace tres::test
