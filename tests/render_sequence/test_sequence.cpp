// The sequence still (render/sequence.hpp): its instants, the end of its window, the exposures
// drawn where the history puts the crewman (checked against PM1-3, which the drawing does not
// read), the aircraft only at launch and at the end, determinism, and `tres plot sequence`.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "../animation/anim_fixture.hpp"
#include "tres/common/error.hpp"
#include "tres/image/image.hpp"
#include "tres/render/run_data.hpp"
#include "tres/render/sequence.hpp"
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

// Box-built models: the pictures change only with the renderer, not with assets/.
const SequenceModels& box_models() {
  static const SequenceModels m{box_aircraft(), box_rocket(), box_crewman()};
  return m;
}

// A format-2 synthetic run: outcome.window_end_s is its box exit (about 0.455 s).
const RunData& synthetic() {
  static const RunData run = [] {
    const fs::path dir = temp_dir("sequence_run");
    SyntheticRun r;
    r.format_version = 2;
    write_synthetic_run(dir, r);
    return read_run(dir);
  }();
  return run;
}

const SequenceStill& still() {
  static const SequenceStill s = render_sequence(maker(), synthetic(), box_models(), {});
  return s;
}

// Linear interpolation of a history column at t (the rows are at 0.005 s).
double column_at(const History& h, std::string_view name, double t) {
  const auto& T = h.column("T");
  const auto& c = h.column(name);
  const auto i = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin());
  if (i == 0) return c.front();
  if (i >= T.size()) return c.back();
  const double u = (t - T[i - 1]) / (T[i] - T[i - 1]);
  return c[i - 1] + u * (c[i] - c[i - 1]);
}

// Sum of |channel difference| of one pixel against the picture's background.
int from_background(const image::Image& img, const Eigen::Vector3d& px) {
  const auto* bg = img.at(img.width - 2, img.height / 2);  // the right margin: background by construction
  const auto* p = img.at(static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y())));
  return std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]);
}

int status_of(const std::string& cmd, std::string* output = nullptr) {
  const std::string file =
      (fs::temp_directory_path() / ("tres_seq_cli_" + std::to_string(::getpid()) + ".txt")).string();
  const int s = std::system((cmd + " >'" + file + "' 2>&1").c_str());
  if (output != nullptr) {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    *output = ss.str();
  }
  fs::remove(file);
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

}  // namespace

TEST(SequenceTimes, EveryIntervalFromTheStartAndTheEndIncluded) {
  const std::vector<double> t = sequence_times(0.0, 0.4474834746035168, 0.1);
  ASSERT_EQ(t.size(), 6U);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(t[k], 0.1 * static_cast<double>(k), 1e-15);
  EXPECT_EQ(t.back(), 0.4474834746035168);
  // An end on the grid is not drawn twice (0.1 * 3 is 0.30000000000000004 in binary).
  const std::vector<double> on = sequence_times(0.0, 0.3, 0.1);
  ASSERT_EQ(on.size(), 4U);
  EXPECT_EQ(on.back(), 0.3);
  for (const double end : {0.2, 0.1}) {  // no span: the start alone
    const std::vector<double> one = sequence_times(0.2, end, 0.1);
    ASSERT_EQ(one.size(), 1U);
    EXPECT_EQ(one.front(), 0.2);
  }
  // From a later start, on the start's grid.
  const std::vector<double> later = sequence_times(1.0, 1.25, 0.1);
  ASSERT_EQ(later.size(), 4U);
  EXPECT_NEAR(later[2], 1.2, 1e-15);
  EXPECT_EQ(later[3], 1.25);
}

TEST(SequenceTimes, TheSyntheticRunsWindow) {
  const RunData& run = synthetic();
  ASSERT_TRUE(run.summary.outcome.window_end_s.has_value());
  const double end = *run.summary.outcome.window_end_s;
  EXPECT_NEAR(end, 0.455, 0.0051);  // the first 0.005 s row outside the grown box (synthetic_run.cpp)
  EXPECT_EQ(sequence_end_s(run), end);
  const auto& t = still().layout.times_s;
  ASSERT_EQ(t.size(), 6U);  // 0, 0.1, 0.2, 0.3, 0.4 and the window's end
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(t[k], 0.1 * static_cast<double>(k), 1e-12);
  EXPECT_EQ(t.back(), end);
  char last[32];
  std::snprintf(last, sizeof(last), "%.6f", end);
  EXPECT_EQ(still().figure.metadata.at("exposures_s"),
            std::string("0.000000 0.100000 0.200000 0.300000 0.400000 ") + last);
}

TEST(SequenceTimes, EndFallsBackToTheBoxExitThenTheLastRow) {
  RunData run = synthetic();
  run.summary.outcome = Outcome{};  // format 1 or unjudged: no window_end_s
  const auto box_exit = run.summary.event("box_exit");
  ASSERT_TRUE(box_exit.has_value());
  EXPECT_EQ(sequence_end_s(run), *box_exit);
  run.summary.events.clear();
  EXPECT_EQ(sequence_end_s(run), run.history.column("T").back());
  // A window end past the history is clamped to its last row.
  run.summary.outcome.window_end_s = 99.0;
  EXPECT_EQ(sequence_end_s(run), run.history.column("T").back());
}

TEST(SequenceTimes, ExposuresGrowFromFaintToOpaque) {
  EXPECT_DOUBLE_EQ(exposure_alpha(0, 6, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(exposure_alpha(5, 6, 0.2), 1.0);
  for (std::size_t k = 1; k < 6; ++k) EXPECT_GT(exposure_alpha(k, 6, 0.2), exposure_alpha(k - 1, 6, 0.2));
  EXPECT_DOUBLE_EQ(exposure_alpha(0, 1, 0.2), 1.0);  // a single exposure is the last
}

TEST(SequenceStill, ExposuresAreWhereTheHistoryPutsTheCrewman) {
  const SequenceStill& s = still();
  const image::Image& img = s.figure.image;
  ASSERT_EQ(img.width, 1600);
  ASSERT_EQ(img.height, 900);
  const History& h = synthetic().history;
  const SequenceLayout& l = s.layout;
  ASSERT_EQ(l.p_WM_W.size(), l.times_s.size());
  std::vector<Eigen::Vector3d> px;
  for (std::size_t k = 0; k < l.times_s.size(); ++k) {
    // The drawing places him from PA, THAV/THAB/THAR and AMA; history.csv's PM is the same
    // point computed by the writer. The synthetic aircraft does not turn, so both are linear
    // in t between rows and agree to rounding.
    const double t = l.times_s[k];
    const Eigen::Vector3d p_EM_E(column_at(h, "PM1", t), column_at(h, "PM2", t), column_at(h, "PM3", t));
    EXPECT_NEAR((l.p_EW_E + l.p_WM_W[k] - p_EM_E).norm(), 0.0, 1e-6) << "exposure " << k;
    const Eigen::Vector3d p = l.camera.to_pixel(p_EM_E - l.p_EW_E, img.width, img.height);
    ASSERT_GE(p.x(), 0.0);
    ASSERT_LT(p.x(), img.width);
    ASSERT_GE(p.y(), 0.0);
    ASSERT_LT(p.y(), img.height);
    px.push_back(p);
  }
  // He moves forward with the aircraft (185.6 ft/s) and rises: left to right, bottom to top.
  for (std::size_t k = 1; k < px.size(); ++k) EXPECT_GT(px[k].x(), px[k - 1].x());
  const Eigen::Vector3d first = l.camera.to_pixel(l.p_WM_W[0], img.width, img.height);
  const Eigen::Vector3d last = l.camera.to_pixel(l.p_WM_W[l.p_WM_W.size() - 1], img.width, img.height);
  EXPECT_LT(last.y(), first.y() - 100.0);
  // The box crewman's torso covers his CG: every exposure's CG pixel is drawn, the earliest
  // faintly (measured on this stack: 142 of 0-765 for the first, rising to 346 for the last).
  for (std::size_t k = 0; k < px.size(); ++k) {
    EXPECT_GT(from_background(img, px[k]), 20) << "exposure " << k;
  }
  image::write_png(fs::path(TRES_BINARY_DIR) / "sequence-synthetic.png", img, s.figure.metadata);
  EXPECT_LT(from_background(img, first), from_background(img, last) / 2);
  // Between two exposures (his CG at 0.35 s, 9 ft from the ones at 0.3 and 0.4 s and above the
  // aircraft at the end, whose fin tip is 4 ft lower there) there is nothing.
  const double t = 0.35;
  const Eigen::Vector3d mid_E(column_at(h, "PM1", t), column_at(h, "PM2", t), column_at(h, "PM3", t));
  EXPECT_EQ(from_background(img, l.camera.to_pixel(mid_E - l.p_EW_E, img.width, img.height)), 0);
}

TEST(SequenceStill, BackgroundFarFromEveryExposureAndTheAircraftOnlyAtTheEnds) {
  const SequenceStill& s = still();
  const image::Image& img = s.figure.image;
  const SequenceLayout& l = s.layout;
  const History& h = synthetic().history;
  // 18 ft above and 6 ft behind his seat at launch: more than 10 ft from every exposure's
  // crewman CG and rocket CG (checked), above the aircraft at launch (its fin tip is 6.5 ft up).
  const Eigen::Vector3d far_W(-6.0, 18.0, 0.0);
  for (std::size_t k = 0; k < l.times_s.size(); ++k) {
    const double t = l.times_s[k];
    const Eigen::Vector3d p_ER_E(column_at(h, "PR1", t), column_at(h, "PR2", t), column_at(h, "PR3", t));
    ASSERT_GT((l.p_WM_W[k] - far_W).norm(), 10.0);
    ASSERT_GT((p_ER_E - l.p_EW_E - far_W).norm(), 10.0);
  }
  EXPECT_EQ(from_background(img, l.camera.to_pixel(far_W, img.width, img.height)), 0);
  // A point of the fuselage (8 ft ahead of the seat, 1.5 ft below: inside the box aircraft's
  // fuselage) is drawn at launch and at the last exposure, not in between (at 0.2 s it is
  // 8 ft ahead of that exposure's seat, where there is no body).
  const auto fuselage_point = [&](double t) {
    const Eigen::Vector3d p_EA_E(column_at(h, "PA1", t), column_at(h, "PA2", t), column_at(h, "PA3", t));
    const double theta = column_at(h, "THAV", t) * std::numbers::pi / 180.0;
    const Eigen::Vector3d off_E(8.0 * std::cos(theta) + 1.5 * std::sin(theta),
                                8.0 * std::sin(theta) - 1.5 * std::cos(theta), 0.0);
    return l.camera.to_pixel(p_EA_E + off_E - l.p_EW_E, img.width, img.height);
  };
  EXPECT_GT(from_background(img, fuselage_point(0.0)), 20);
  EXPECT_GT(from_background(img, fuselage_point(l.times_s.back())), 20);
  EXPECT_EQ(from_background(img, fuselage_point(0.2)), 0);
  // The aircraft at launch is fainter than at the end.
  EXPECT_LT(from_background(img, fuselage_point(0.0)), from_background(img, fuselage_point(l.times_s.back())));
}

TEST(SequenceStill, LabelsTheLastExposureAndSkipsOverlaps) {
  const SequenceLayout& l = still().layout;
  ASSERT_EQ(l.labelled.size(), l.times_s.size());
  for (std::size_t k = 0; k < l.labelled.size(); ++k) EXPECT_TRUE(l.labelled[k]) << "exposure " << k;  // 100+ px apart
  EXPECT_GT(l.px_per_ft, 5.0);
  EXPECT_GT(l.scale_bar_ft, 0.0);
  // Small and dense: 0.02 s exposures at 320 px wide crowd the labels; the last keeps its own.
  SequenceOptions o;
  o.width_px = 320;
  o.height_px = 180;
  o.interval_s = 0.02;
  const SequenceStill dense = render_sequence(maker(), synthetic(), box_models(), o);
  ASSERT_GT(dense.layout.times_s.size(), 20U);
  EXPECT_TRUE(dense.layout.labelled.back());
  const auto shown = std::count(dense.layout.labelled.begin(), dense.layout.labelled.end(), true);
  EXPECT_LT(shown, static_cast<long>(dense.layout.times_s.size()));
  EXPECT_GE(shown, 2);
}

TEST(SequenceStill, SameInputSameBytes) {
  const SequenceStill again = render_sequence(maker(), synthetic(), box_models(), {});
  EXPECT_TRUE(image::pixels_equal(still().figure.image, again.figure.image));
  EXPECT_EQ(image::encode_png(still().figure.image, still().figure.metadata),
            image::encode_png(again.figure.image, again.figure.metadata));
  // A second context (as another process) draws the same pixels.
  FigureMaker other;
  const SequenceStill third = render_sequence(other, synthetic(), box_models(), {});
  EXPECT_EQ(image::pixel_hash(still().figure.image), image::pixel_hash(third.figure.image));
}

TEST(SequenceStill, BadOptionsAreInputErrors) {
  SequenceOptions o;
  o.width_px = 8;
  EXPECT_THROW((void)render_sequence(maker(), synthetic(), box_models(), o), tres::InputError);
  o = {};
  o.interval_s = 0.0;
  EXPECT_THROW((void)render_sequence(maker(), synthetic(), box_models(), o), tres::InputError);
  RunData no_columns = synthetic();
  no_columns.history.names.at(1) = "NOT_PA1";
  EXPECT_THROW((void)render_sequence(maker(), no_columns, box_models(), {}), tres::InputError);
}

TEST(SequenceCommand, WritesThePngAndRefusesBadInput) {
  const fs::path run = temp_dir("sequence_cli_run");
  write_synthetic_run(run, {});
  const fs::path out = temp_dir("sequence_cli_out") / "seq.png";
  const std::string exe = TRES_EXE;
  std::string said;
  ASSERT_EQ(status_of(exe + " plot sequence '" + run.string() + "' -o '" + out.string() + "' --size 640x360", &said), 0)
      << said;
  const image::DecodedPng png = image::read_png(out);
  EXPECT_EQ(png.image.width, 640);
  EXPECT_EQ(png.image.height, 360);
  EXPECT_EQ(png.metadata.at("Title"), "Escape sequence, Condition 1");
  EXPECT_EQ(png.metadata.at("stack_fingerprint"), maker().fingerprint());
  // A missing run directory: exit 2, naming it; nothing written.
  const fs::path none = run.parent_path() / "no-such-run";
  const fs::path out2 = out.parent_path() / "none.png";
  EXPECT_EQ(status_of(exe + " plot sequence '" + none.string() + "' -o '" + out2.string() + "'", &said), 2);
  EXPECT_NE(said.find("no-such-run"), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(out2));
  EXPECT_EQ(status_of(exe + " plot sequence '" + run.string() + "' -o '" + out2.string() + "' --size 640", &said), 2);
  EXPECT_NE(said.find("--size"), std::string::npos) << said;
  EXPECT_EQ(status_of(exe + " plot sequence '" + run.string() + "' -o '" + out2.string() + "' --size 8x8", &said), 2);
  EXPECT_NE(said.find("--size"), std::string::npos) << said;
  EXPECT_EQ(status_of(exe + " plot sequence --help", &said), 0);
  EXPECT_NE(said.find("multi-exposure"), std::string::npos) << said;
}
