// Whole trees: the level each PNG is compared at (same fingerprint: exact; different:
// perceptual with limits), numbers files, added/removed/skipped files, the written DIFF_DIR.
#include <gtest/gtest.h>

#include <fstream>

#include "../cli/cli_harness.hpp"
#include "synthetic.hpp"
#include "tres/common/error.hpp"
#include "tres/compare/compare.hpp"

namespace tres::compare {
namespace {

namespace fs = std::filesystem;
using test::FigureSpec;
using test::make_figure;
using test::TempDir;

const std::string kStackA = "GL_RENDERER=llvmpipe (LLVM 15.0.6, 256 bits); freetype=2.12.1";
const std::string kStackB = "GL_RENDERER=llvmpipe (LLVM 19.1.0, 256 bits); freetype=2.13.3";

void put_png(const fs::path& p, const image::Image& img, const std::string& stack) {
  fs::create_directories(p.parent_path());
  image::write_png(p, img, {{"stack_fingerprint", stack}, {"Title", "Simulation Results, Condition 1"}});
}

const FileResult& file(const CompareResult& r, const std::string& path) {
  for (const auto& f : r.files)
    if (f.path == path) return f;
  throw std::runtime_error("no file " + path);
}

struct Case {
  const char* name;
  FigureSpec spec;
  Status exact, perceptual;
};

class Figures : public ::testing::Test {
 protected:
  TempDir tmp{"compare_tree"};
  fs::path base = tmp / "base", next = tmp / "new";
};

TEST_F(Figures, EachKnownDifferenceIsClassifiedAtBothLevels) {
  image::Image one_pixel = make_figure();
  one_pixel.at(200, 150)[0] = 0;
  const Case cases[] = {
      {"identical", {}, Status::kSame, Status::kSame},
      {"shifted-curve", {.curve_shift_px = 2.0}, Status::kChanged, Status::kChanged},
      {"changed-label", {.label = "T 0.61 S"}, Status::kChanged, Status::kChanged},
      {"slight-colour", {.curve_rgb = {33, 121, 183}}, Status::kChanged, Status::kWithinLimits},
      {"strong-colour", {.curve_rgb = {214, 39, 40}}, Status::kChanged, Status::kChanged},
      {"bigger", {.width = 420}, Status::kChanged, Status::kChanged},
  };
  for (const auto& c : cases) {
    const std::string name = std::string("sheets/") + c.name + "-sheet.png";
    put_png(base / name, make_figure(), kStackA);
    put_png(next / name, make_figure(c.spec), kStackA);  // exact
    put_png(base / ("p-" + name), make_figure(), kStackA);
    put_png(next / ("p-" + name), make_figure(c.spec), kStackB);  // perceptual
  }
  put_png(base / "sheets/one-pixel-sheet.png", make_figure(), kStackA);
  put_png(next / "sheets/one-pixel-sheet.png", one_pixel, kStackA);
  put_png(base / "p-sheets/one-pixel-sheet.png", make_figure(), kStackA);
  put_png(next / "p-sheets/one-pixel-sheet.png", one_pixel, kStackB);

  const CompareResult r = compare_trees(base, next);
  for (const auto& c : cases) {
    const std::string name = std::string("sheets/") + c.name + "-sheet.png";
    const FileResult& e = file(r, name);
    const FileResult& p = file(r, "p-" + name);
    EXPECT_EQ(e.level, "exact") << name;
    EXPECT_EQ(p.level, "perceptual") << name;
    EXPECT_EQ(e.status, c.exact) << name << ": " << e.reason;
    EXPECT_EQ(p.status, c.perceptual) << name << ": " << p.reason;
    EXPECT_EQ(p.details["figure_kind"], "result_sheet");
  }
  // One pixel: a change when the stack is the same, within the limits across stacks.
  EXPECT_EQ(file(r, "sheets/one-pixel-sheet.png").status, Status::kChanged);
  EXPECT_EQ(file(r, "sheets/one-pixel-sheet.png").details["differing_pixels"], 1);
  EXPECT_EQ(file(r, "p-sheets/one-pixel-sheet.png").status, Status::kWithinLimits);
  EXPECT_NE(file(r, "sheets/bigger-sheet.png").reason.find("size changed: 400x300 -> 420x300"), std::string::npos);
  EXPECT_EQ(r.perceptual_fallbacks, 7);
  EXPECT_TRUE(r.has_changes());
}

TEST_F(Figures, ForcedPerceptualAndLimitsFile) {
  put_png(base / "a-sheet.png", make_figure(), kStackA);
  put_png(next / "a-sheet.png", make_figure({.label = "T 0.61 S"}), kStackA);
  CompareOptions o;
  o.force_perceptual = true;
  EXPECT_EQ(file(compare_trees(base, next, o), "a-sheet.png").status, Status::kChanged);
  tmp.write("limits.json", R"({"result_sheet": {"max_cluster_px": 10000, "max_diff_fraction": 0.5}})");
  o.limits = read_limits(tmp / "limits.json");
  EXPECT_EQ(file(compare_trees(base, next, o), "a-sheet.png").status, Status::kWithinLimits);
  tmp.write("limits.json", R"({"result_sheet": {"min_ssim": 0.9, "max_cluster_px": 10000, "max_diff_fraction": 0.5}})");
  o.limits = read_limits(tmp / "limits.json");
  EXPECT_EQ(file(compare_trees(base, next, o), "a-sheet.png").status, Status::kChanged);
  tmp.write("bad.json", R"({"result_sheet": {"max_clusters": 3}})");
  EXPECT_THROW((void)read_limits(tmp / "bad.json"), InputError);
  tmp.write("bad.json", R"({"sheet": {}})");
  EXPECT_THROW((void)read_limits(tmp / "bad.json"), InputError);
}

TEST_F(Figures, IdenticalTreesHaveNoChange) {
  for (const auto& root : {base, next}) {
    put_png(root / "sheet.png", make_figure(), kStackA);
    fs::create_directories(root / "run");
    std::ofstream(root / "run/history.csv") << "T,PM1\n0,1\n0.005,1.1\n";
    std::ofstream(root / "run/summary.json") << R"({"title":"x","peak_gees":{"value":21.7,"t":0.1}})";
    std::ofstream(root / "run/scenario.resolved.yaml") << "title: x\n";
  }
  const CompareResult r = compare_trees(base, next);
  EXPECT_FALSE(r.has_changes());
  EXPECT_EQ(r.count(Status::kSame), 4);
}

TEST_F(Figures, AddedRemovedSkippedBytesAndNumbers) {
  fs::create_directories(base / "run");
  fs::create_directories(next / "run");
  std::ofstream(base / "only-base.txt") << "a";
  std::ofstream(next / "only-new.txt") << "b";
  std::ofstream(base / "anim.mp4") << "x";
  std::ofstream(next / "anim.mp4") << "y";
  std::ofstream(base / "notes.yaml") << "a: 1\n";
  std::ofstream(next / "notes.yaml") << "a: 2\n";
  std::ofstream(base / "run/history.csv") << "T,PM1\n0,1\n0.005,1.1\n";
  std::ofstream(next / "run/history.csv") << "T,PM1\n0,1\n0.005,1.2\n";
  std::ofstream(base / "run/summary.json") << R"({"outcome":{"clear":true}})";
  std::ofstream(next / "run/summary.json") << R"({"outcome":{"clear":false}})";
  std::ofstream(base / ".x.png.tmp-1-0") << "junk";  // an interrupted atomic write: not part of the tree
  const CompareResult r = compare_trees(base, next);
  EXPECT_EQ(file(r, "only-base.txt").status, Status::kRemoved);
  EXPECT_EQ(file(r, "only-new.txt").status, Status::kAdded);
  EXPECT_EQ(file(r, "anim.mp4").status, Status::kSkipped);
  EXPECT_EQ(file(r, "anim.mp4").type, "video");
  EXPECT_EQ(file(r, "notes.yaml").status, Status::kChanged);
  const FileResult& h = file(r, "run/history.csv");
  EXPECT_EQ(h.status, Status::kChanged);
  EXPECT_NE(h.reason.find("PM1"), std::string::npos);
  EXPECT_NE(h.reason.find("T = 0.005 s (row 2)"), std::string::npos);
  EXPECT_EQ(file(r, "run/summary.json").status, Status::kChanged);
  EXPECT_NE(file(r, "run/summary.json").reason.find("outcome.clear"), std::string::npos);
  EXPECT_EQ(r.files.size(), 6u);
}

TEST_F(Figures, BadInputIsAnInputError) {
  fs::create_directories(base);
  EXPECT_THROW((void)compare_trees(base, tmp / "missing"), InputError);
  fs::create_directories(next);
  std::ofstream(base / "x.png") << "not a png";
  std::ofstream(next / "x.png") << "not a png";
  EXPECT_THROW((void)compare_trees(base, next), InputError);
  fs::remove(base / "x.png");
  fs::remove(next / "x.png");
  std::ofstream(base / "h.csv") << "T\n0\n";
  std::ofstream(next / "h.csv") << "T\nzero\n";
  EXPECT_THROW((void)compare_trees(base, next), InputError);
}

TEST_F(Figures, DiffDirectoryHasPageReportAndPicturesAndEscapes) {
  const std::string evil = "<script>alert(1)</script>&-sheet.png";
  put_png(base / evil, make_figure(), kStackA);
  put_png(next / evil, make_figure({.curve_shift_px = 3.0}), kStackA);
  const fs::path diff = tmp / "diff";
  const CompareResult r = compare_to_directory(base, next, diff, {});
  EXPECT_TRUE(r.has_changes());
  const std::string html = test::slurp(diff / "index.html");
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;&amp;-sheet.png"), std::string::npos);
  const auto report = nlohmann::json::parse(test::slurp(diff / "report.json"));
  EXPECT_EQ(report["verdict"], "changed");
  ASSERT_EQ(report["files"].size(), 1u);
  const auto& images = report["files"][0]["images"];
  for (const char* k : {"base", "new", "diff"}) {
    const fs::path p = diff / images[k].get<std::string>();
    EXPECT_TRUE(fs::exists(p)) << p;
    EXPECT_NE(html.find(html_escape(images[k].get<std::string>())), std::string::npos);
  }
  const auto d = image::read_png(diff / images["diff"].get<std::string>());
  EXPECT_EQ(d.image.width, 400);
  // A second run replaces the folder; a DIFF_DIR inside a tree is not compared.
  const fs::path inside = next / "diff";
  (void)compare_to_directory(base, next, inside, {});
  const CompareResult again = compare_to_directory(base, next, inside, {});
  EXPECT_EQ(again.files.size(), 1u);
}

}  // namespace
}  // namespace tres::compare
