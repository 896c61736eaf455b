// The sheets end to end from synthetic run directories: input errors, layout facts, golden
// images (exact when the stack fingerprint matches), determinism across runs and threads.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fixture.hpp"
#include "tres/common/atomic_file.hpp"
#include "tres/common/error.hpp"
#include "tres/image/image.hpp"
#include "tres/render/scene.hpp"
#include "tres/render/sheets.hpp"
#include "tres/render/silhouette.hpp"

namespace fs = std::filesystem;
using namespace tres::render;

namespace {

FigureMaker& maker() {
  // Made at once, not on a worker: a FigureMaker that outlives main must have Mesa set up before
  // its destructor is registered (sheets.hpp).
  static FigureMaker m(std::make_unique<Renderer>(), std::make_unique<TextEngine>());
  return m;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string input_error_text(const std::function<void()>& f) {
  try {
    f();
  } catch (const tres::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

/// The golden store: tests/golden/<fingerprint_key>/{fingerprint.txt, NAME}. See its README.
void check_golden(const tres::image::Image& image, const std::string& name) {
  const std::string fingerprint = maker().fingerprint();
  const fs::path store = fs::path(TRES_SOURCE_DIR) / "tests" / "golden";
  const fs::path dir = store / fingerprint_key(fingerprint);
  const char* update = std::getenv("TRES_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    fs::create_directories(dir);
    tres::write_file_atomic(dir / "fingerprint.txt", fingerprint + "\n");
    tres::image::write_png(dir / name, image, {{"stack_fingerprint", fingerprint}}, {.dpi = 200.0});
    std::cout << "updated " << (dir / name).string() << "\n";
    return;
  }
  std::string stored;
  if (fs::exists(dir / "fingerprint.txt")) {
    stored = read_file(dir / "fingerprint.txt");
    if (!stored.empty() && stored.back() == '\n') stored.pop_back();
  }
  if (stored != fingerprint || !fs::exists(dir / name)) {
    std::string known;
    if (fs::is_directory(store)) {
      for (const auto& e : fs::directory_iterator(store)) {
        if (fs::exists(e.path() / "fingerprint.txt")) {
          known += "\n  " + e.path().filename().string() + ": " + read_file(e.path() / "fingerprint.txt");
        }
      }
    }
    GTEST_SKIP() << "no golden " << name << " for this stack.\n  this stack: " << fingerprint_key(fingerprint) << ": "
                 << fingerprint << "\n  goldens were made on:" << (known.empty() ? " (none)" : known)
                 << "\n  to add this stack's goldens on purpose: TRES_UPDATE_GOLDEN=1 ctest -R Golden";
  }
  const auto golden = tres::image::read_png(dir / name).image;
  ASSERT_EQ(golden.width, image.width);
  ASSERT_EQ(golden.height, image.height);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    differing += std::equal(image.rgba.begin() + static_cast<std::ptrdiff_t>(i),
                            image.rgba.begin() + static_cast<std::ptrdiff_t>(i + 4),
                            golden.rgba.begin() + static_cast<std::ptrdiff_t>(i))
                     ? 0
                     : 1;
  }
  if (differing > 0) {
    const fs::path actual = fs::path(TRES_BINARY_DIR) / ("golden-actual-" + name);
    tres::image::write_png(actual, image);
    FAIL() << differing << " pixels differ from " << (dir / name).string() << "; this run's image: " << actual.string();
  }
}

struct Runs {
  fs::path root;
  Runs() : root(test_support::temp_dir("sheets")) {
    write_synthetic_run(root / "c1", {.changed_tharv = true});
    write_synthetic_run(root / "c22",
                        {.condition = "22", .title = "Condition 22", .speed_ft_s = 337.6, .pitch_deg = 1.0});
    write_synthetic_run(root / "c23", {.condition = "23",
                                       .title = "Condition 23",
                                       .speed_ft_s = 439.0,
                                       .pitch_deg = -9.0,
                                       .roll_rate_deg_s = 260.0,
                                       .with_outcome = false});
  }
};
const Runs& runs() {
  static Runs r;
  return r;
}

}  // namespace

TEST(RunData, ReadsTheContractFiles) {
  const RunData run = read_run(runs().root / "c1");
  EXPECT_EQ(run.history.names.size(), 59U);
  EXPECT_EQ(run.history.rows(), 241U);
  EXPECT_TRUE(std::isnan(run.history.column("S").back()));  // empty once free
  EXPECT_EQ(run.condition(), "1");
  ASSERT_TRUE(run.summary.event("emergence").has_value());
  EXPECT_DOUBLE_EQ(*run.summary.event("emergence"), 0.29);
  EXPECT_FALSE(run.summary.event("apogee").has_value());  // null
  EXPECT_EQ(run.summary.outcome_text.substr(0, 12), "Extracted at");
  ASSERT_EQ(run.scenario.changed.size(), 1U);
  EXPECT_EQ(run.scenario.changed[0].name, "THARV");
  EXPECT_EQ(run.scenario.changed[0].value, "63");
  EXPECT_DOUBLE_EQ(run.scenario.parameter("HMF", 0.0), 3.5);
  EXPECT_TRUE(run.warnings.empty());
  EXPECT_TRUE(read_run(runs().root / "c23").summary.outcome_text.empty());
}

TEST(RunData, ErrorsNameTheFileAndWhatIsMissing) {
  const fs::path dir = test_support::temp_dir("bad");
  EXPECT_NE(input_error_text([&] { (void)read_run(dir / "nowhere"); }).find("nowhere"), std::string::npos);
  fs::create_directories(dir / "empty");
  EXPECT_NE(input_error_text([&] { (void)read_run(dir / "empty"); }).find("history.csv"), std::string::npos);

  write_synthetic_run(dir / "nogees");
  {  // drop the GEES column
    std::ifstream in(dir / "nogees" / "history.csv");
    std::string line, out;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      std::string cell;
      int i = 0;
      while (std::getline(ss, cell, ',')) {
        if (i++ != 40) cells.push_back(cell);
      }
      for (std::size_t k = 0; k < cells.size(); ++k) out += (k ? "," : "") + cells[k];
      out += "\n";
    }
    std::ofstream(dir / "nogees" / "history.csv") << out;
  }
  const RunData run = read_run(dir / "nogees");
  const std::string msg = input_error_text([&] { (void)maker().result_sheet(run, nullptr, {}); });
  EXPECT_NE(msg.find("history.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("GEES"), std::string::npos) << msg;

  write_synthetic_run(dir / "short");
  std::ofstream(dir / "short" / "history.csv", std::ios::app) << "1.3,2,3\n";
  const std::string row = input_error_text([&] { (void)read_run(dir / "short"); });
  EXPECT_NE(row.find("history.csv:243"), std::string::npos) << row;
  EXPECT_NE(row.find("expected 59 fields, found 3"), std::string::npos) << row;

  std::ofstream(dir / "short" / "history.csv") << "T,GEES\n0,abc\n";
  const std::string num = input_error_text([&] { (void)read_run(dir / "short"); });
  EXPECT_NE(num.find("history.csv:2: GEES: 'abc' is not a number"), std::string::npos) << num;
}

TEST(Sheets, WindowConditionListAndWrapping) {
  EXPECT_EQ(parse_window("aircraft").mode, ViewWindow::Mode::kAircraft);
  EXPECT_EQ(parse_window("auto").mode, ViewWindow::Mode::kAuto);
  EXPECT_DOUBLE_EQ(parse_window("40ft").margin_ft, 40.0);
  EXPECT_THROW((void)parse_window("big"), tres::InputError);
  const std::vector<std::string> a = {"1", "22", "23"}, b = {"2", "3", "4", "5"}, c = {"17"}, d = {"20", "21"};
  EXPECT_EQ(condition_list(a), "Nos. 1, 22, and 23");
  EXPECT_EQ(condition_list(b), "Nos. 2 through 5");
  EXPECT_EQ(condition_list(c), "No. 17");
  EXPECT_EQ(condition_list(d), "Nos. 20 and 21");
  const auto lines = wrap_text(maker().text(), "one two three four five six seven", 20, 120.0);
  EXPECT_GT(lines.size(), 1U);
  for (const auto& l : lines) EXPECT_LE(maker().text().measure(l, 20), 120);
}

TEST(Sheets, ResultSheetIsALetterPageWithTheTracksDrawn) {
  const RunData run = read_run(runs().root / "c1");
  const auto model = test_support::box_aircraft();
  const Figure fig = maker().result_sheet(run, &model, {});
  EXPECT_EQ(fig.image.width, 1700);
  EXPECT_EQ(fig.image.height, 2200);
  std::size_t crew = 0, body = 0;
  for (std::size_t i = 0; i < fig.image.rgba.size(); i += 4) {
    const auto* p = &fig.image.rgba[i];
    crew += (p[0] == 0x1F && p[1] == 0x4F && p[2] == 0xB4) ? 1 : 0;
    body += (p[0] == 0xD3 && p[1] == 0xD9 && p[2] == 0xE1) ? 1 : 0;
  }
  EXPECT_GT(crew, 2000U);   // tracks and figures in three views
  EXPECT_GT(body, 20000U);  // the silhouettes
  EXPECT_EQ(fig.metadata.at("stack_fingerprint"), maker().fingerprint());
  EXPECT_EQ(fig.metadata.at("scenario_hash"), "0123456789abcdef");
  const Figure small = maker().result_sheet(run, nullptr, {.dpi = 100.0});
  EXPECT_EQ(small.image.width, 850);
  EXPECT_EQ(small.image.height, 1100);
  EXPECT_FALSE(small.warnings.empty());  // no model
}

TEST(Golden, ResultSheet) {
  const RunData run = read_run(runs().root / "c1");
  const auto model = test_support::box_aircraft();
  check_golden(maker().result_sheet(run, &model, {.figure = 33}).image, "result-sheet.png");
}

TEST(Golden, ConditionsPage) {
  std::vector<RunData> group;
  for (const char* c : {"c1", "c22", "c23"}) group.push_back(read_run(runs().root / c));
  check_golden(maker().conditions_sheet(group, {.figure = 2}).image, "conditions-page.png");
}

TEST(Determinism, SameInputSameBytesAcrossRunsAndThreads) {
  const RunData run = read_run(runs().root / "c1");
  const auto model = test_support::box_aircraft();
  const Figure a = maker().result_sheet(run, &model, {});
  const Figure b = maker().result_sheet(run, &model, {});
  EXPECT_EQ(tres::image::encode_png(a.image, a.metadata), tres::image::encode_png(b.image, b.metadata));
  // llvmpipe reads LP_NUM_THREADS when its screen starts, so each setting is its own process.
  const fs::path dir = test_support::temp_dir("threads");
  std::string bytes[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const fs::path out = dir / ("t" + std::to_string(threads) + ".png");
    const std::string cmd = "LP_NUM_THREADS=" + std::to_string(threads) + " '" + TRES_RENDER_PROBE + "' '" +
                            (runs().root / "c1").string() + "' '" + out.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    bytes[threads - 1] = read_file(out);
  }
  EXPECT_FALSE(bytes[0].empty());
  EXPECT_EQ(bytes[0], bytes[1]);
  // And the child's pixels are this process's.
  EXPECT_TRUE(tres::image::pixels_equal(tres::image::decode_png(bytes[0]).image, a.image));
}

TEST(Cli, BadInputExitsTwoAndWritesNothing) {
  if (!fs::exists(TRES_EXE)) GTEST_SKIP() << "the tres executable is not built (" << TRES_EXE << ")";
  const fs::path dir = test_support::temp_dir("cli");
  fs::create_directories(dir / "run");
  std::ofstream(dir / "run" / "history.csv") << "T,AMA1\n0,1\n";
  const fs::path out = dir / "sheet.png";
  const std::string cmd = std::string("'") + TRES_EXE + "' plot sheet '" + (dir / "run").string() + "' -o '" +
                          out.string() + "' 2> '" + (dir / "err.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(fs::exists(out));
  const std::string err = read_file(dir / "err.txt");
  EXPECT_NE(err.find("history.csv"), std::string::npos) << err;
  EXPECT_NE(err.find("GEES"), std::string::npos) << err;
  // A good run writes the PNG with its metadata.
  write_synthetic_run(dir / "good");
  const std::string ok = std::string("'") + TRES_EXE + "' plot sheet '" + (dir / "good").string() + "' -o '" +
                         out.string() + "' --figure 10 > /dev/null 2>&1";
  ASSERT_EQ(std::system(ok.c_str()), 0);
  const auto png = tres::image::read_png(out);
  EXPECT_EQ(png.metadata.at("figure"), "10");
  EXPECT_DOUBLE_EQ(png.dpi, 200.0);
}

TEST(Cli, DpiIsAFieldInTheLibraryAndAFlagOnTheCommandLine) {
  // The renderer names SheetOptions' member, not the flag (the libraries know no command line);
  // tres maps it back, so the user reads the same line as ever.
  const fs::path dir = test_support::temp_dir("dpi");
  write_synthetic_run(dir / "run");
  const RunData run = read_run(dir / "run");
  try {
    (void)maker().result_sheet(run, nullptr, {.dpi = 700.0});
    FAIL() << "dpi 700 accepted";
  } catch (const tres::InputError& e) {
    EXPECT_EQ(e.where(), "");
    EXPECT_EQ(e.field(), "dpi");
    EXPECT_STREQ(e.what(), "dpi: 700 is out of range (50 to 600)");
  }
  if (!fs::exists(TRES_EXE)) GTEST_SKIP() << "the tres executable is not built (" << TRES_EXE << ")";
  const fs::path out = dir / "sheet.png";
  const std::string cmd = std::string("'") + TRES_EXE + "' plot sheet '" + (dir / "run").string() + "' -o '" +
                          out.string() + "' --dpi 700 2> '" + (dir / "err.txt").string() + "'";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  EXPECT_EQ(read_file(dir / "err.txt"), "--dpi: 700 is out of range (50 to 600)\n");
  EXPECT_FALSE(fs::exists(out));
}

// ---------------------------------------------------------------------------------------------
// docs/model.md §10's outcome (format_version 2) on the sheet.

namespace {

/// The row labelled `label`, or one whose cells all read "(no such row)".
OutcomeTableRow find_row(const std::vector<OutcomeTableRow>& rows, const std::string& label) {
  for (const auto& r : rows) {
    if (r.label == label) return r;
  }
  return {"(no such row)", "(no such row)", "(no such row)"};
}

/// Pixels of `img` inside `r` whose three channels are all at most `level` (text and lines).
std::size_t dark_pixels(const tres::image::Image& img, const Rect& r, int level = 100) {
  std::size_t n = 0;
  for (int y = static_cast<int>(r.y0); y < static_cast<int>(r.y1); ++y) {
    for (int x = static_cast<int>(r.x0); x < static_cast<int>(r.x1); ++x) {
      const auto* p = img.at(x, y);
      n += (p[0] <= level && p[1] <= level && p[2] <= level) ? 1 : 0;
    }
  }
  return n;
}

const fs::path& v2_run() {
  static const fs::path dir = [] {
    const fs::path d = test_support::temp_dir("v2") / "c24";
    write_synthetic_run(d, {.format_version = 2});
    return d;
  }();
  return dir;
}

}  // namespace

TEST(RunData, ReadsTheFormat2Outcome) {
  const RunData run = read_run(v2_run());
  EXPECT_TRUE(run.warnings.empty());
  EXPECT_EQ(run.summary.format_version, 2);
  const Outcome& o = run.summary.outcome;
  ASSERT_TRUE(o.is_v2());
  EXPECT_EQ(o.text, run.summary.outcome_text);
  EXPECT_EQ(o.success, std::optional<bool>(true));
  ASSERT_TRUE(o.miss_ft.has_value());
  EXPECT_DOUBLE_EQ(*o.miss_ft, 8.2);
  EXPECT_EQ(o.miss_part, "wing_left");
  EXPECT_DOUBLE_EQ(o.tail_clearance_ft.value_or(0.0), 31.04);
  EXPECT_EQ(o.inside_envelope, std::optional<bool>(false));
  // The seven parts in docs/model.md's order; the propeller's entry is null.
  ASSERT_EQ(o.parts.size(), 7U);
  EXPECT_EQ(o.parts[0].part, "fin");
  EXPECT_DOUBLE_EQ(o.parts[0].min_ft.value_or(0.0), 12.46);
  EXPECT_EQ(o.parts[3].part, "wing_left");
  EXPECT_DOUBLE_EQ(o.parts[3].t_s.value_or(0.0), 0.36);
  EXPECT_EQ(o.parts[6].part, "propeller");
  EXPECT_FALSE(o.parts[6].min_ft.has_value());
  ASSERT_TRUE(o.snatch.has_value());
  EXPECT_DOUBLE_EQ(o.snatch->peak_g.value_or(0.0), 24.7);
  EXPECT_DOUBLE_EQ(o.snatch->peak_tension_lbf.value_or(0.0), 5230.0);
  ASSERT_TRUE(o.tow.has_value());
  EXPECT_DOUBLE_EQ(o.tow->mean_gmm2_g.value_or(0.0), 9.1);
  ASSERT_TRUE(o.recontact.has_value());
  EXPECT_EQ(o.recontact->late_strike, std::optional<bool>(true));
  EXPECT_DOUBLE_EQ(o.recontact->min_ft.value_or(0.0), -1.0);
  EXPECT_DOUBLE_EQ(o.misalignment.at_emergence_deg.value_or(0.0), 21.75);
  EXPECT_FALSE(o.misalignment.aircraft_rotation_deg.has_value());
  // A format-1 outcome has the text and nothing of the rest.
  const RunData old = read_run(runs().root / "c1");
  EXPECT_EQ(old.summary.format_version, 1);
  EXPECT_FALSE(old.summary.outcome.is_v2());
  EXPECT_TRUE(old.summary.outcome.parts.empty());
  EXPECT_FALSE(old.summary.outcome.miss_ft.has_value());
  EXPECT_FALSE(old.summary.outcome.text.empty());
}

TEST(RunData, FormatVersionsOneAndTwoAreReadOthersRefused) {
  const fs::path dir = test_support::temp_dir("versions");
  write_synthetic_run(dir / "v2", {.format_version = 2});
  EXPECT_NO_THROW((void)read_run(dir / "v2"));
  write_synthetic_run(dir / "v3", {.format_version = 3});
  const std::string msg = input_error_text([&] { (void)read_run(dir / "v3"); });
  EXPECT_NE(msg.find("format_version"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected 1 or 2"), std::string::npos) << msg;
  // A figure of the wrong type names its key path.
  write_synthetic_run(dir / "bad", {.format_version = 2});
  std::string summary = read_file(dir / "bad" / "summary.json");
  const std::string from = "\"fin\": {\"min_ft\": 12.46";
  ASSERT_NE(summary.find(from), std::string::npos);
  summary.replace(summary.find(from), from.size(), "\"fin\": {\"min_ft\": \"far\"");
  std::ofstream(dir / "bad" / "summary.json") << summary;
  const std::string bad = input_error_text([&] { (void)read_run(dir / "bad"); });
  EXPECT_NE(bad.find("summary.json: outcome.parts.fin.min_ft"), std::string::npos) << bad;
}

TEST(Sheets, OutcomeTableHoldsTheSummarysFigures) {
  const auto rows = outcome_table(read_run(v2_run()).summary.outcome);
  const auto expect = [&](const std::string& label, const std::string& value, const std::string& time) {
    const OutcomeTableRow r = find_row(rows, label);
    EXPECT_EQ(r.value, value) << label;
    EXPECT_EQ(r.time, time) << label;
  };
  expect("fin", "12.46", "0.610");
  expect("tailplane_left", "14.25", "0.660");
  expect("tailplane_right", "14.75", "0.665");
  expect("wing_left", "8.20", "0.360");
  expect("wing_right", "9.05", "0.370");
  expect("fuselage", "0.50", "0.300");
  expect("propeller", "\u2014", "");  // null
  expect("envelope (CG to hull)", "3.10", "0.400");
  expect("line to rail, taut", "12.3", "0.090");  // at the snatch's t_s, 0.0901
  expect("line to rail, emergence", "21.8", "0.290");
  expect("aircraft rotation", "\u2014", "");
  expect("snatch peak GEES", "24.7 g", "0.095");
  expect("snatch tension", "5230 lbf", "");
  expect("snatch \u0394v to rocket", "21.4 ft/s", "");
  expect("pull, mean GMM2", "9.1 g", "0.18\u20130.59");
  expect("late strike", "YES", "1.050");
  expect("least (wing_left)", "\u22121.00 ft", "");
  EXPECT_TRUE(find_row(rows, "late strike").alert);
  // Null recontact: none; a format-1 outcome: no table.
  Outcome none = read_run(v2_run()).summary.outcome;
  none.recontact.reset();
  const auto no_rows = outcome_table(none);
  EXPECT_EQ(find_row(no_rows, "late strike").value, "no (none)");
  EXPECT_FALSE(find_row(no_rows, "late strike").alert);
  EXPECT_TRUE(outcome_table(read_run(runs().root / "c1").summary.outcome).empty());
}

TEST(Sheets, OutcomeTableIsDrawnInItsColumn) {
  const auto model = test_support::box_aircraft();
  const RunData v2 = read_run(v2_run());
  const RunData v1 = read_run(runs().root / "c1");
  const ResultSheetLayout l2 = maker().result_sheet_layout(v2, &model, {});
  const ResultSheetLayout l1 = maker().result_sheet_layout(v1, &model, {});
  // The column stands right of the rear view, inside the page, and is longer with the table.
  EXPECT_GT(l2.table.x0, l2.rear.x1);
  EXPECT_LE(l2.table.x1, 1700.0);
  EXPECT_GT(l2.table.height(), l1.table.height() + 500.0);  // 22 more rows than the events alone
  const Figure f2 = maker().result_sheet(v2, &model, {});
  const Figure f1 = maker().result_sheet(v1, &model, {});
  // Below the events the v2 sheet's column has the table's text; the v1 sheet's column ends
  // with the events, white paper below.
  const double events_h = l1.table.height();
  const Rect below2{l2.table.x0, l2.table.y0 + events_h + 10.0, l2.table.x1, l2.table.y1};
  const Rect below1{l1.table.x0, l1.table.y1 + 10.0, l1.table.x1, l1.table.y1 + below2.height()};
  EXPECT_GT(dark_pixels(f2.image, below2), 3000U);
  EXPECT_EQ(dark_pixels(f1.image, below1), 0U);
  // The late strike's "YES" is red (0xB01E1E).
  std::size_t red = 0;
  for (int y = static_cast<int>(l2.table.y0); y < static_cast<int>(l2.table.y1); ++y) {
    for (int x = static_cast<int>(l2.table.x0); x < static_cast<int>(l2.table.x1); ++x) {
      const auto* p = f2.image.at(x, y);
      red += (p[0] == 0xB0 && p[1] == 0x1E && p[2] == 0x1E) ? 1 : 0;
    }
  }
  EXPECT_GT(red, 20U);
  tres::image::write_png(fs::path(TRES_BINARY_DIR) / "sheet-synthetic-v2.png", f2.image);
}

TEST(Sheets, ViewsRiseToShowHimUntilHeLeftTheBoxAndPassedTheFin) {
  const auto model = test_support::box_aircraft();
  const RunData run = read_run(v2_run());
  const ResultSheetLayout l = maker().result_sheet_layout(run, &model, {});
  // The grown box (model bounds + BOX_MARGIN) on every side but the top.
  const Eigen::AlignedBox3d bounds = model_bounds_ft(model);
  EXPECT_NEAR(l.window_A.min().x(), bounds.min().x() - 10.0, 1e-9);
  EXPECT_NEAR(l.window_A.max().x(), bounds.max().x() + 10.0, 1e-9);
  EXPECT_NEAR(l.window_A.min().y(), bounds.min().y() - 10.0, 1e-9);
  EXPECT_NEAR(l.window_A.min().z(), bounds.min().z() - 10.0, 1e-9);
  EXPECT_NEAR(l.window_A.max().z(), bounds.max().z() + 10.0, 1e-9);
  // He leaves the grown box through its top, then passes over the fin higher up: the window
  // holds his head at both instants.
  const auto box_exit = run.summary.event("box_exit");
  ASSERT_TRUE(box_exit.has_value());
  const SceneTrack track(run.history, BodySizes::from(run.scenario));
  const auto& x = run.history.column("AMA1");
  std::size_t r_fin = 0;
  while (r_fin < x.size() && x[r_fin] >= -22.5) ++r_fin;
  ASSERT_LT(r_fin, x.size()) << "the synthetic track passes aft of the fin tip";
  const double t_fin = run.history.column("T")[r_fin];
  EXPECT_GT(t_fin, *box_exit);
  EXPECT_NEAR(l.grown_until_s, t_fin, 1e-12);
  for (const std::size_t r : {track.row_at(*box_exit), r_fin}) {
    const ScenePose p = track.at_row(r);
    EXPECT_GT(p.head_A.y(), bounds.max().y() + 10.0 - 3.0) << "near or above the grown box's top at t = " << p.t_s;
    EXPECT_LE(p.head_A.y() + 2.0, l.window_A.max().y() + 1e-9) << "t = " << p.t_s;
  }
  EXPECT_GT(l.window_A.max().y(), bounds.max().y() + 10.0 + 10.0);  // raised by more than 10 ft
  // Side and rear views share the vertical range at the common scale.
  EXPECT_NEAR(l.side.height(), l.window_A.sizes().y() * l.px_per_ft, 1e-6);
  EXPECT_NEAR(l.rear.height(), l.side.height(), 1e-9);
  EXPECT_NEAR(l.top.height(), l.window_A.sizes().z() * l.px_per_ft, 1e-6);
  // His track is drawn above where the old window ended (10 ft above the aircraft).
  const Figure fig = maker().result_sheet(run, &model, {});
  const double y_old_top = l.side.y0 + (l.window_A.max().y() - (bounds.max().y() + 10.0)) * l.px_per_ft;
  std::size_t crew = 0;
  for (int y = static_cast<int>(l.side.y0) + 2; y < static_cast<int>(y_old_top) - 2; ++y) {
    for (int xp = static_cast<int>(l.side.x0) + 2; xp < static_cast<int>(l.side.x1) - 2; ++xp) {
      const auto* p = fig.image.at(xp, y);
      crew += (p[0] == 0x1F && p[1] == 0x4F && p[2] == 0xB4) ? 1 : 0;
    }
  }
  EXPECT_GT(crew, 300U);
  // A pass over the fin higher than twice the grown box's height is not chased: the window
  // holds him only until the box exit.
  const fs::path high = test_support::temp_dir("high");
  write_synthetic_run(high, {.climb_ft = 150.0, .drift_aft_ft = 30.0});
  const RunData hr = read_run(high);
  const ResultSheetLayout lh = maker().result_sheet_layout(hr, &model, {});
  ASSERT_TRUE(hr.summary.event("box_exit").has_value());
  EXPECT_NEAR(lh.grown_until_s, *hr.summary.event("box_exit"), 1e-12);
  const double grown_h = bounds.sizes().y() + 20.0;
  EXPECT_LT(lh.window_A.sizes().y(), 2.0 * grown_h);
  const SceneTrack high_track(hr.history, BodySizes::from(hr.scenario));
  EXPECT_LE(high_track.at_row(high_track.row_at(lh.grown_until_s)).head_A.y(), lh.window_A.max().y());
  // A run that never leaves the box nor passes the fin keeps the grown box.
  const fs::path dir = test_support::temp_dir("stays");
  write_synthetic_run(dir, {.climb_ft = 5.0, .drift_aft_ft = 0.0});
  const RunData stays = read_run(dir);
  EXPECT_FALSE(stays.summary.event("box_exit").has_value());
  const ResultSheetLayout ls = maker().result_sheet_layout(stays, &model, {});
  EXPECT_NEAR(ls.window_A.max().y(), bounds.max().y() + 10.0, 1e-9);
  EXPECT_LT(ls.grown_until_s, 0.0);
}

// The result sheets' silhouettes are remembered by the model's content: the same views as
// silhouette() itself, one computation per model and view, and an edited model is a new one.
TEST(Sheets, SilhouetteCacheKnowsAModelByItsContent) {
  const tres::assets::Model aircraft = test_support::box_aircraft();
  SilhouetteCache cache;
  const auto& side = cache.get(aircraft, View::kSide);
  EXPECT_EQ(&side, &cache.get(aircraft, View::kSide));  // remembered, not made again
  const auto fresh = silhouette(aircraft, View::kSide);
  ASSERT_EQ(side.size(), fresh.size());
  for (std::size_t i = 0; i < side.size(); ++i) {
    EXPECT_EQ(side[i].name, fresh[i].name);
    EXPECT_EQ(side[i].triangles, fresh[i].triangles);
    EXPECT_EQ(side[i].outline, fresh[i].outline);
  }
  EXPECT_NE(&side, &cache.get(aircraft, View::kTop));
  tres::assets::Model edited = aircraft;  // one vertex moved: its silhouette must be its own
  ASSERT_FALSE(edited.parts.empty());
  edited.parts.front().positions_ft.front().y() += 1.0;
  const auto& edited_side = cache.get(edited, View::kSide);
  EXPECT_NE(&edited_side, &side);
  const auto edited_fresh = silhouette(edited, View::kSide);
  ASSERT_EQ(edited_side.size(), edited_fresh.size());
  EXPECT_EQ(edited_side.front().triangles, edited_fresh.front().triangles);
  EXPECT_NE(edited_side.front().triangles, side.front().triangles);
}

// A FigureMaker whose worker could not make the context (here: no OSMesa) says so on every call
// that needs the renderer, not only the first (a future gives its exception once).
TEST(FigureMakerWorker, EveryCallAfterAFailedStartRethrowsItsError) {
  const std::string missing = "/nonexistent-tres-test/libOSMesa.so.8";
  ::setenv("TRES_OSMESA_LIBRARY", missing.c_str(), 1);
  FigureMaker m;
  const DrawList list;
  bool first_threw = false;
  try {
    (void)m.draw(list, {.width_px = 8, .height_px = 8});
  } catch (const tres::InputError& e) {
    first_threw = true;
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  ::unsetenv("TRES_OSMESA_LIBRARY");
  if (!first_threw) GTEST_SKIP() << "OSMesa was already open in this process (an earlier test in it)";
  EXPECT_THROW((void)m.draw(list, {.width_px = 8, .height_px = 8}), tres::InputError);
  EXPECT_THROW((void)m.fingerprint(), tres::InputError);
  EXPECT_THROW((void)m.renderer(), tres::InputError);
}
