// `tres report` end to end on the small report (--only 1,8,8b: three runs, Figs. 2, 4, 10, 15,
// 38), run as a user would: report.json against the per-run summary.json files, the figures'
// numbers in their PNG metadata, a rerun that does nothing, a changed input that redoes only
// what depends on it, --jobs 1 and 2 byte-identical, a SIGKILL partway leaving no truncated file
// under a final name, and index.html loaded in headless Chromium.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../cli/cli_harness.hpp"
#include "report_test_util.hpp"
#include "tres/image/image.hpp"

namespace tres::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* const kSmall = "--only 1,8,8b";
const std::vector<std::string> kSmallRuns = {"1", "8", "8b"};
const std::vector<std::string> kSmallFigures = {"fig-02.png", "fig-04.png", "fig-10.png", "fig-15.png", "fig-38.png"};

void set_environment() {
  // The GL shader cache belongs under the build folder (it changes time, not pixels).
  ::setenv("MESA_SHADER_CACHE_DIR", (std::string(TRES_BINARY_DIR) + "/mesa-shader-cache").c_str(), 0);
}

/// A copy of the committed conditions, so a test can change an input.
fs::path copy_conditions(const TempDir& tmp) {
  const fs::path dst = tmp / "conditions";
  fs::copy(source_path("report/conditions"), dst, fs::copy_options::recursive);
  return dst;
}

Invocation report(const TempDir& tmp, const fs::path& out, const fs::path& conditions, const std::string& extra = "") {
  return run_tres(std::string("report --no-animations ") + kSmall + " -o " + out.string() + " --conditions " +
                      conditions.string() + " " + extra,
                  tmp);
}

/// Every final file under `root` is whole: PNGs decode, JSON parses, CSV rows are complete.
void expect_no_truncated_file(const fs::path& root) {
  for (const auto& [rel, p] : final_files(root)) {
    SCOPED_TRACE(rel);
    const std::string ext = p.extension().string();
    const std::string text = slurp(p);
    if (ext == ".png") {
#ifdef TRES_TEST_HAVE_RENDER
      EXPECT_NO_THROW((void)image::decode_png(text, rel));
#endif
    } else if (ext == ".json") {
      EXPECT_NO_THROW({
        const auto j = nlohmann::json::parse(text);
        (void)j;
      });
    } else if (ext == ".csv") {
      ASSERT_FALSE(text.empty());
      EXPECT_EQ(text.back(), '\n');
      const auto header_end = text.find('\n');
      const auto commas = std::count(text.begin(), text.begin() + static_cast<long>(header_end), ',');
      std::size_t start = 0, lines = 0;
      while (start < text.size()) {
        const auto end = text.find('\n', start);
        EXPECT_EQ(std::count(text.begin() + static_cast<long>(start), text.begin() + static_cast<long>(end), ','),
                  commas)
            << "line " << lines + 1;
        start = end + 1;
        ++lines;
      }
    } else if (ext == ".html") {
      EXPECT_NE(text.find("</html>\n"), std::string::npos);
    }
  }
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override { set_environment(); }
};

TEST_F(Report, EndToEndMatchesSummariesAndIsIncremental) {
  const TempDir tmp("report_e2e");
  const fs::path cond = copy_conditions(tmp);
  const fs::path out = tmp / "out";
  const auto first = report(tmp, out, cond, "--jobs 2");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.err.find("3 runs (3 simulated)"), std::string::npos) << first.err;

  // report.json carries the runs' own numbers.
  const auto rj = read_json(out / "report.json");
  ASSERT_EQ(rj["runs"].size(), kSmallRuns.size());
  int successes = 0, agreements = 0;
  std::map<std::string, int> confusion = {
      {"both_success", 0}, {"both_failure", 0}, {"ours_success_report_failure", 0}, {"ours_failure_report_success", 0}};
  for (std::size_t i = 0; i < kSmallRuns.size(); ++i) {
    const auto& r = rj["runs"][i];
    SCOPED_TRACE(kSmallRuns[i]);
    EXPECT_EQ(r["run"], kSmallRuns[i]);
    const auto s = read_json(out / "runs" / kSmallRuns[i] / "summary.json");
    EXPECT_EQ(r["scenario_hash"], s["scenario_hash"]);
    EXPECT_EQ(r["title"], s["title"]);
    for (const char* key : {"extracted", "clear", "success", "emergence_s", "clearance_ft", "clearance_part",
                            "peak_gees", "dri", "text"}) {
      EXPECT_EQ(r[key], s["outcome"][key]) << key;
    }
    // The keys of docs/model.md §10's format 2, null where this summary does not have them yet.
    for (const char* key : {"egress_s", "miss_ft", "miss_t_s", "miss_part", "tail_clearance_ft", "envelope_ft",
                            "inside_envelope", "recontact", "snatch", "tow", "line_fouled", "misalignment"}) {
      ASSERT_TRUE(r.contains(key)) << key;
      EXPECT_EQ(r[key], s["outcome"].contains(key) ? s["outcome"][key] : nlohmann::json(nullptr)) << key;
    }
    const bool ours_ok = s["outcome"]["success"].get<bool>(), report_ok = s["meta"]["reference_outcome"] == "success";
    ++confusion[ours_ok ? (report_ok ? "both_success" : "ours_success_report_failure")
                        : (report_ok ? "ours_failure_report_success" : "both_failure")];
    EXPECT_EQ(r["reference_outcome"], s["meta"]["reference_outcome"]);
    EXPECT_EQ(r["outcome"], s["outcome"]["success"].get<bool>() ? "success" : "failure");
    EXPECT_EQ(r["agrees"], r["outcome"] == r["reference_outcome"]);
    EXPECT_EQ(s["meta"]["reconstruction"], true);
    successes += s["outcome"]["success"].get<bool>() ? 1 : 0;
    agreements += r["agrees"].get<bool>() ? 1 : 0;
  }
  EXPECT_EQ(rj["counts"]["runs"], 3);
  EXPECT_EQ(rj["counts"]["successes"], successes);
  EXPECT_EQ(rj["counts"]["agreements"], agreements);
  EXPECT_EQ(rj["counts"]["confusion"], nlohmann::json(confusion));
  EXPECT_EQ(rj["counts"]["not_compared"], 0);
  {
    const std::string html = slurp(out / "index.html");
    EXPECT_NE(html.find("<table id=\"confusion\">"), std::string::npos);
    EXPECT_NE(html.find("<td class=\"num\" id=\"both-success\">" + std::to_string(confusion["both_success"]) + "</td>"),
              std::string::npos);
    EXPECT_NE(html.find("On the diagonal, " + std::to_string(agreements) + " of 3 runs agree"), std::string::npos);
    EXPECT_NE(html.find("<th>miss (part)</th><th>tail clearance</th><th>envelope</th><th>snatch g</th><th>pull g</th>"
                        "<th>recontact</th>"),
              std::string::npos);
  }
  // The summary line gives the confusion matrix, as the page does.
  EXPECT_NE(first.err.find(
                fmt::format("against the report's stated outcomes: {} both success, {} both failure, {} we succeed "
                            "where it failed, {} we fail where it succeeded",
                            confusion["both_success"], confusion["both_failure"],
                            confusion["ours_success_report_failure"], confusion["ours_failure_report_success"])),
            std::string::npos)
      << first.err;

#ifdef TRES_TEST_HAVE_RENDER
  // The figures, numbered as in docs/conditions.md, each saying it shows a reconstruction.
  ASSERT_EQ(rj["figures"].size(), kSmallFigures.size() + 1);
  const std::map<std::string, std::string> conditions_of = {{"fig-02.png", "1"}, {"fig-04.png", "8"}};
  const std::map<std::string, std::string> run_of = {{"fig-10.png", "1"}, {"fig-15.png", "8"}, {"fig-38.png", "8b"}};
  for (const auto& f : kSmallFigures) {
    SCOPED_TRACE(f);
    const auto png = image::read_png(out / f);
    EXPECT_EQ(png.image.width, 1700);
    EXPECT_EQ(png.metadata.at("figure"), std::to_string(std::stoi(f.substr(4, 2))));
    EXPECT_NE(png.metadata.at("reconstruction_note").find("reconstruction"), std::string::npos);
    if (conditions_of.count(f)) {
      EXPECT_EQ(png.metadata.at("conditions"), conditions_of.at(f));
    } else {
      EXPECT_EQ(png.metadata.at("condition"), run_of.at(f));
    }
    EXPECT_TRUE(fs::exists(out / "thumbs" / f));
  }
  // Fig. 1 first: run 1's sequence still, the same picture as runs/1/sequence.png.
  EXPECT_EQ(rj["figures"][0]["file"], "fig-01.png");
  EXPECT_EQ(rj["figures"][0]["kind"], "sequence still");
  EXPECT_TRUE(image::pixels_equal(image::read_png(out / "fig-01.png").image,
                                  image::read_png(out / "runs/1/sequence.png").image));
  for (const auto& r : kSmallRuns) EXPECT_TRUE(fs::exists(out / "runs" / r / "sequence.png")) << r;
  EXPECT_EQ(rj["figures"][2]["conditions"], (nlohmann::json{"8", "9", "10", "11"}));
  EXPECT_EQ(rj["figures"][2]["runs"], (nlohmann::json{"8"}));
#endif

  // A rerun with nothing changed simulates nothing, draws nothing and touches no file.
  const auto before = mtimes(out);
  const auto again = report(tmp, out, cond, "--jobs 2");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("3 runs (0 simulated)"), std::string::npos) << again.err;
#ifdef TRES_TEST_HAVE_RENDER
  EXPECT_NE(again.err.find("(0 drawn)"), std::string::npos) << again.err;
#endif
  EXPECT_EQ(mtimes(out), before);

  // --jobs 1 writes the same bytes.
  const fs::path out1 = tmp / "out1";
  const auto serial = report(tmp, out1, cond, "--jobs 1");
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  expect_same_bytes(out, out1);

  // A changed scenario redoes its run and its sheet only; a changed description (with markup
  // in it) changes the pages only, escaped.
  {
    std::string yaml = slurp(cond / "condition-08b.yaml");
    const std::string key = "parameters:\n  THARV: 63 deg\n";
    ASSERT_NE(yaml.find(key), std::string::npos);
    yaml.replace(yaml.find(key), key.size(), key + "  TL: 11 ft\n");
    tmp.write("conditions/condition-08b.yaml", yaml);
    auto groups = read_json(cond / "groups.json");
    for (auto& r : groups["runs"]) {
      if (r["run"] == "1") r["description"] = "level <b onclick=\"x()\">& slow</b>";
    }
    tmp.write("conditions/groups.json", groups.dump(2));
  }
  const auto changed = report(tmp, out, cond, "--jobs 2");
  ASSERT_EQ(changed.exit_code, 0) << changed.err;
  EXPECT_NE(changed.err.find("3 runs (1 simulated)"), std::string::npos) << changed.err;
  const auto after = mtimes(out);
  for (const auto& [rel, t] : before) {
    const bool redone = rel.rfind("runs/8b/", 0) == 0 || rel == "fig-38.png" || rel == "thumbs/fig-38.png" ||
                        rel == "report.json" || rel == "index.html" || rel == "manifest.json";
    if (!redone) {
      EXPECT_EQ(after.at(rel), t) << rel << " was rewritten";
    }
  }
  EXPECT_NE(after.at("runs/8b/summary.json"), before.at("runs/8b/summary.json"));
#ifdef TRES_TEST_HAVE_RENDER
  EXPECT_NE(changed.err.find("(1 drawn)"), std::string::npos) << changed.err;
  EXPECT_NE(after.at("fig-38.png"), before.at("fig-38.png"));
#endif
  const std::string html = slurp(out / "index.html");
  EXPECT_NE(html.find("level &lt;b onclick=&quot;x()&quot;&gt;&amp; slow&lt;/b&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<b onclick"), std::string::npos);

  // --force redoes everything.
  const auto forced = report(tmp, out, cond, "--jobs 2 --force");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.err.find("3 runs (3 simulated)"), std::string::npos) << forced.err;
}

TEST_F(Report, BadOptionsAreInputErrors) {
  const TempDir tmp("report_bad");
  const auto bad = run_tres("report --no-animations --only 1,7 -o " + (tmp / "out").string(), tmp);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'7' is not a run of the report"), std::string::npos) << bad.err;
  const auto jobs = run_tres("report --no-animations --jobs 0 -o " + (tmp / "out").string(), tmp);
  EXPECT_EQ(jobs.exit_code, 2) << jobs.err;
}

/// Starts `tres report` and SIGKILLs it after `delay`; returns true if it was still running.
bool start_and_kill(const std::string& args, std::chrono::duration<double> delay) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c",
            (std::string("exec ") + TRES_EXE + " " + args + " >/dev/null 2>&1 </dev/null").c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(delay);
  const bool running = ::waitpid(pid, nullptr, WNOHANG) == 0;
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return running;
}

TEST_F(Report, SigkillPartwayLeavesNoTruncatedFileAndARerunCompletes) {
  const TempDir tmp("report_kill");
  const fs::path cond = source_path("report/conditions");
  const fs::path ref = tmp / "ref";
  const auto t0 = Clock::now();
  const auto made = report(tmp, ref, cond, "--jobs 2");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::chrono::duration<double> full = Clock::now() - t0;

  const fs::path out = tmp / "out";
  const std::string args = std::string("report --no-animations ") + kSmall + " -o " + out.string() + " --conditions " +
                           cond.string() + " --jobs 2";
  int killed = 0;
  for (const double fraction : {0.2, 0.5, 0.8}) {
    killed += start_and_kill(args, full * fraction) ? 1 : 0;
    expect_no_truncated_file(out);
  }
  EXPECT_GE(killed, 1) << "the report finished before every kill (full report " << full.count() << " s)";
  const auto rerun = report(tmp, out, cond, "--jobs 2");
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  expect_same_bytes(ref, out);
  // The killed processes' temporaries are gone too.
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

std::string find_chromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const std::string cmd = std::string("command -v ") + name + " >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return name;
  }
  return "";
}

TEST_F(Report, IndexLoadsInHeadlessChromium) {
  const std::string chromium = find_chromium();
  if (chromium.empty()) {
    GTEST_SKIP()
        << "chromium not found on PATH (Debian: apt-get install chromium; scripts/setup.sh --test installs it)";
  }
  const TempDir tmp("report_browser");
  const fs::path out = tmp / "out";
  const auto made = report(tmp, out, source_path("report/conditions"), "--jobs 2");
  ASSERT_EQ(made.exit_code, 0) << made.err;

  const fs::path profile = tmp / "chromium-profile";
  const std::string common = chromium +
                             " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                             " --disable-background-networking --disable-component-update --disable-sync"
                             " --user-data-dir=" +
                             profile.string();
  const std::string url = "file://" + fs::absolute(out / "index.html").string();
  const fs::path dom = tmp / "dom.html";
  const std::string dump =
      "timeout 120 " + common + " --dump-dom " + url + " >" + dom.string() + " 2>" + (tmp / "chromium.err").string();
  ASSERT_EQ(std::system(dump.c_str()), 0) << slurp(tmp / "chromium.err");
  const std::string text = slurp(dom);

  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("<title>([^<]*)</title>")));
  EXPECT_EQ(m[1].str(), "tres report: Three-Dimensional Tractor Rocket Ejection Studies");
  EXPECT_NE(text.find("representative reconstructions, not the test data"), std::string::npos);
  std::size_t rows = 0;
  for (std::size_t at = text.find("<tr id=\"run-"); at != std::string::npos; at = text.find("<tr id=\"run-", at + 1))
    ++rows;
  EXPECT_EQ(rows, kSmallRuns.size());
  EXPECT_EQ(text.find("<script"), std::string::npos);

  // Every image and link on the page names a file that is there (no network: all relative).
  const std::regex ref_re(R"re((src|href)="([^"]*)")re");
  std::size_t images = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ref_re); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[2].str();
    EXPECT_EQ(target.find(':'), std::string::npos) << "not a relative reference: " << target;
    EXPECT_TRUE(fs::is_regular_file(out / target)) << target;
    images += (*it)[1].str() == "src" ? 1 : 0;
  }
#ifdef TRES_TEST_HAVE_RENDER
  EXPECT_EQ(images, kSmallFigures.size() + 1);  // and Fig. 1, run 1's sequence still
#endif

  const fs::path shot = tmp / "screenshot.png";
  const std::string screenshot = "timeout 120 " + common + " --window-size=1280,1600 --screenshot=" + shot.string() +
                                 " " + url + " >/dev/null 2>" + (tmp / "chromium.err").string();
  ASSERT_EQ(std::system(screenshot.c_str()), 0) << slurp(tmp / "chromium.err");
  const auto png = image::read_png(shot);
  EXPECT_EQ(png.image.width, 1280);
  EXPECT_EQ(png.image.height, 1600);
}

}  // namespace
}  // namespace tres::test
