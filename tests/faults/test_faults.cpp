// The fault-injection suite (issue 19, docs/reliability.md). Every file tres writes is damaged
// the ways a disk, an interrupted copy or a hand damage files: cut at several points, a byte
// flipped, one digit changed in place (only a hash can tell), emptied, deleted. Each consumer
// is run on it and must redo the item or refuse with an exact exit-2 message: never a crash,
// a hang, exit 3 or a silent success. Writes are failed with a file-size limit (setrlimit in
// the child), a file in place of a folder and, when the machine lets us mount one, a full
// tmpfs: exit 4, the file and the system's reason, nothing under a final name, and a rerun
// that completes. Each test prints its counts ("faults: ...") for docs/reliability.md.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../cli/cli_harness.hpp"
#include "tres/common/verify.hpp"
#ifdef TRES_TEST_HAVE_RENDER
#include "tres/image/image.hpp"
#endif

namespace tres::test {
namespace {

namespace fs = std::filesystem;

const std::string kRefusalHint =
    "(the run directory is damaged: run it again, or give --accept-damaged to draw it anyway)\n";

/// Cases tried and how they ended, printed at the end of each test.
struct Counts {
  const char* what;
  int tried = 0, redone = 0, refused = 0, failed_writes = 0, skipped = 0;
  ~Counts() {
    std::printf("faults: %s: %d cases tried, %d redone, %d refused (exit 2), %d failed writes (exit 4), %d skipped\n",
                what, tried, redone, refused, failed_writes, skipped);
  }
};

void set_environment() {
  ::setenv("MESA_SHADER_CACHE_DIR", (std::string(TRES_BINARY_DIR) + "/mesa-shader-cache").c_str(), 0);
}

/// One way to damage a file: its new content, or nullopt to delete it.
struct Damage {
  std::string name;
  std::function<std::optional<std::string>(const std::string&)> apply;
};

/// Position of the first byte at or after the middle for which `pick` holds (wrapping around).
std::size_t from_middle(const std::string& s, const std::function<bool(char)>& pick) {
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::size_t i = (s.size() / 2 + k) % s.size();
    if (pick(s[i])) return i;
  }
  return std::string::npos;
}

std::vector<Damage> damages() {
  return {
      {"cut to one byte", [](const std::string& s) { return s.substr(0, 1); }},
      {"cut in half", [](const std::string& s) { return s.substr(0, s.size() / 2); }},
      {"cut by one byte", [](const std::string& s) { return s.substr(0, s.size() - 1); }},
      {"a byte flipped",
       [](const std::string& s) {
         std::string t = s;
         t[from_middle(t, [](char c) { return c != '\n' && c != '\x0b'; })] ^= 0x01;
         return t;
       }},
      {"a digit changed",
       [](const std::string& s) {
         std::string t = s;
         char& c = t[from_middle(t, [](char x) { return x >= '0' && x <= '9'; })];
         c = c == '9' ? '8' : static_cast<char>(c + 1);
         return t;
       }},
      {"emptied", [](const std::string&) { return std::string(); }},
      {"deleted", [](const std::string&) { return std::nullopt; }},
  };
}

/// Applies `d` to `file`; returns the damaged content (nullopt: deleted).
std::optional<std::string> damage(const fs::path& file, const Damage& d) {
  const auto content = d.apply(slurp(file));
  if (content)
    std::ofstream(file, std::ios::binary | std::ios::trunc) << *content;
  else
    fs::remove(file);
  return content;
}

void copy_tree(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
}

std::uint64_t rows_of(const std::string& csv) {
  const auto lines = static_cast<std::uint64_t>(std::count(csv.begin(), csv.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;
}

/// What the check says of run-directory file `name` whose pristine content and record in the
/// pristine summary.json are given and whose content is now `now` (nullopt: deleted).
std::string expected_problem(const std::string& name, const std::optional<std::string>& now,
                             const nlohmann::json& summary) {
  if (name == "summary.json") {
    if (!now) return "summary.json: missing: the folder cannot be checked";
    if (!nlohmann::json::accept(*now)) {
      return fmt::format("summary.json: not valid JSON ({} bytes): truncated or damaged", now->size());
    }
    const std::string key = "\"self_hash\": \"";
    std::string zeroed = *now;
    const std::size_t at = zeroed.find(key) + key.size();
    const std::string stated = zeroed.substr(at, 16);
    zeroed.replace(at, 16, std::string(kZeroHash));
    return fmt::format("summary.json: its content does not match its self_hash ({} vs {}): damaged or edited",
                       xxh3_hex(zeroed), stated);
  }
  const auto& rec = summary.at("files").at(name);
  const auto bytes = rec.at("bytes").get<std::uint64_t>();
  if (!now) return name + ": missing (summary.json lists it): deleted";
  if (now->empty()) return fmt::format("{}: empty, summary.json says {} bytes: emptied", name, bytes);
  if (rec.contains("rows") && rows_of(*now) != rec.at("rows").get<std::uint64_t>()) {
    return fmt::format("{}: {} rows, summary.json says {}: truncated or edited", name, rows_of(*now),
                       rec.at("rows").get<std::uint64_t>());
  }
  if (now->size() != bytes)
    return fmt::format("{}: {} bytes, summary.json says {}: truncated or edited", name, now->size(), bytes);
  return fmt::format("{}: content does not match its hash in summary.json ({} vs {}): damaged or edited", name,
                     xxh3_hex(*now), rec.at("hash").get<std::string>());
}

const std::vector<std::string> kRunFiles = {"history.csv", "history.units.json", "scenario.resolved.yaml",
                                            "summary.json"};

/// One run of condition 1 (725 rows), made once per test program.
const fs::path& pristine_run() {
  static const TempDir dir("faults_run");
  static const fs::path run = [] {
    const auto r = run_tres(
        "run " + source_path("report/conditions/condition-01.yaml") + " -o " + (dir / "run").string() + " -q", dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir / "run";
  }();
  return run;
}

/// Runs the shell command `cmd` under a file-size limit of `limit_bytes` (RLIMIT_FSIZE, as
/// `ulimit -f` sets it); returns the exit code and what it wrote on stderr (read through a
/// pipe, which the limit does not cover). stdout goes to /dev/null.
Invocation run_limited(const std::string& cmd, rlim_t limit_bytes) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit lim{limit_bytes, limit_bytes};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execl("/bin/sh", "sh", "-c", (cmd + " >/dev/null </dev/null").c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  Invocation r;
  char buf[4096];
  for (::ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR);) {
    if (n > 0) r.err.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

/// Names in `dir` (temporaries included).
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// --- Run directories: tres plot, animate and compare refuse what does not verify -----------

TEST(FaultsRunDirectory, PlotRefusesEveryDamageNamingTheFile) {
  Counts counts{"plot sheet on a damaged run directory"};
  const fs::path& run = pristine_run();
  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  TempDir tmp("faults_plot");
  for (const auto& name : kRunFiles) {
    for (const auto& d : damages()) {
      SCOPED_TRACE(name + ": " + d.name);
      const fs::path w = tmp / "w";
      copy_tree(run, w);
      const auto now = damage(w / name, d);
      const auto r = run_tres("plot sheet " + w.string() + " -o " + (tmp / "w.png").string() + " --dpi 50", tmp);
      ++counts.tried;
      EXPECT_EQ(r.exit_code, 2);
      EXPECT_EQ(r.err, w.string() + "/" + expected_problem(name, now, summary) + "\n" + kRefusalHint);
      EXPECT_FALSE(fs::exists(tmp / "w.png"));
      if (r.exit_code == 2) ++counts.refused;
    }
  }
}

TEST(FaultsRunDirectory, TruncatedAtARowBoundaryIsSaidInRows) {
  Counts counts{"history.csv cut at a row boundary"};
  const fs::path& run = pristine_run();
  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  const std::string csv = slurp(run / "history.csv");
  const auto rows = summary.at("files").at("history.csv").at("rows").get<std::uint64_t>();
  ASSERT_EQ(rows, rows_of(csv));
  TempDir tmp("faults_rows");
  const fs::path w = tmp / "w";
  copy_tree(run, w);
  std::size_t cut = 0;
  for (int line = 0; line < 1 + 311; ++line) cut = csv.find('\n', cut) + 1;  // the header and 311 rows
  std::ofstream(w / "history.csv", std::ios::binary | std::ios::trunc) << csv.substr(0, cut);
  for (const std::string& cmd :
       {"plot sheet " + w.string() + " -o " + (tmp / "a.png").string(),
        "animate " + w.string() + " -o " + (tmp / "anim").string() + " --size 64x36 --fps 2 --no-video",
        "compare " + run.string() + " " + w.string() + " -o " + (tmp / "diff").string()}) {
    SCOPED_TRACE(cmd);
    const auto r = run_tres(cmd, tmp);
    ++counts.tried;
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, fmt::format("{}/history.csv: 311 rows, summary.json says {}: truncated or edited\n{}", w.string(),
                                 rows, kRefusalHint));
    if (r.exit_code == 2) ++counts.refused;
  }
  EXPECT_FALSE(fs::exists(tmp / "a.png"));
  EXPECT_FALSE(fs::exists(tmp / "anim"));
  EXPECT_FALSE(fs::exists(tmp / "diff"));
}

TEST(FaultsRunDirectory, AnimateAndCompareRefuseADigitChangedInPlace) {
  Counts counts{"animate and compare on a digit changed in place"};
  const fs::path& run = pristine_run();
  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  TempDir tmp("faults_digit");
  const auto digit = damages()[4];
  for (const auto& name : kRunFiles) {
    const fs::path w = tmp / "w";
    copy_tree(run, w);
    const auto now = damage(w / name, digit);
    for (const std::string& cmd :
         {"animate " + w.string() + " -o " + (tmp / "anim").string() + " --size 64x36 --fps 2 --no-video",
          "compare " + run.string() + " " + w.string() + " -o " + (tmp / "diff").string()}) {
      SCOPED_TRACE(name + ": " + cmd);
      const auto r = run_tres(cmd, tmp);
      ++counts.tried;
      EXPECT_EQ(r.exit_code, 2);
      EXPECT_EQ(r.err, w.string() + "/" + expected_problem(name, now, summary) + "\n" + kRefusalHint);
      EXPECT_FALSE(fs::exists(tmp / "anim"));
      EXPECT_FALSE(fs::exists(tmp / "diff"));
      if (r.exit_code == 2) ++counts.refused;
    }
  }
}

TEST(FaultsRunDirectory, CompareRewritesDamagedDiffPages) {
  Counts counts{"compare's diff pages damaged"};
  const fs::path& run = pristine_run();
  TempDir tmp("faults_diffpages");
  const fs::path diff = tmp / "diff";
  const std::string cmd = "compare " + run.string() + " " + run.string() + " -q -o " + diff.string();
  ASSERT_EQ(run_tres(cmd, tmp).exit_code, 0);
  const std::string json = slurp(diff / "report.json"), html = slurp(diff / "index.html");
  for (const auto& [file, d] : {std::pair{"report.json", 4}, std::pair{"index.html", 1}, std::pair{"report.json", 6}}) {
    SCOPED_TRACE(std::string(file) + ": " + damages()[static_cast<std::size_t>(d)].name);
    (void)damage(diff / file, damages()[static_cast<std::size_t>(d)]);
    const auto r = run_tres(cmd, tmp);
    ++counts.tried;
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(slurp(diff / "report.json"), json);  // DIFF_DIR is written whole every time
    EXPECT_EQ(slurp(diff / "index.html"), html);
    ++counts.redone;
  }
}

TEST(FaultsRunDirectory, ByteIdenticalRunToRun) {
  TempDir tmp("faults_twice");
  const fs::path& run = pristine_run();
  const auto r = run_tres(
      "run " + source_path("report/conditions/condition-01.yaml") + " -o " + (tmp / "again").string() + " -q", tmp);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& name : kRunFiles) EXPECT_EQ(slurp(tmp / "again" / name), slurp(run / name)) << name;
  // The self hash is over the file with its 16 digits set to '0'; XXH3-64 of "" is its published value.
  EXPECT_EQ(xxh3_hex(""), "2d06800538d394c2");
}

#ifdef TRES_TEST_HAVE_RENDER
TEST(FaultsRunDirectory, AcceptDamagedDrawsWithAWarningOnTheFigure) {
  set_environment();
  Counts counts{"--accept-damaged and format 1"};
  const fs::path& run = pristine_run();
  TempDir tmp("faults_accept");
  const fs::path w = tmp / "w";
  copy_tree(run, w);
  const std::string csv = slurp(run / "history.csv");
  std::ofstream(w / "history.csv", std::ios::binary | std::ios::trunc)
      << csv.substr(0, csv.size() / 2 + 1 + csv.substr(csv.size() / 2).find('\n'));
  const auto rows =
      nlohmann::json::parse(slurp(run / "summary.json"))["files"]["history.csv"]["rows"].get<std::uint64_t>();
  const std::string warning =
      fmt::format("DAMAGED, drawn anyway: {}/history.csv: {} rows, summary.json says {}: truncated or edited",
                  w.string(), rows_of(slurp(w / "history.csv")), rows);
  const auto r =
      run_tres("plot sheet " + w.string() + " -o " + (tmp / "a.png").string() + " --dpi 50 --accept-damaged", tmp);
  ++counts.tried;
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + warning + "\n"), std::string::npos) << r.err;
  const auto png = image::read_png(tmp / "a.png");
  EXPECT_EQ(png.metadata.at("warning"), warning);
  const std::uint8_t* px = png.image.at(2, 2);
  EXPECT_EQ(px[0], 0xB0);  // the red band across the top
  EXPECT_EQ(px[1], 0x00);

  // File format 1 (no `files`, no `self_hash`): drawn, never refused, with a warning.
  copy_tree(run, w);
  auto j = nlohmann::ordered_json::parse(slurp(run / "summary.json"));
  j.erase("files");
  j.erase("self_hash");
  std::ofstream(w / "summary.json", std::ios::binary | std::ios::trunc) << j.dump(2) << "\n";
  const auto f = run_tres("plot sheet " + w.string() + " -o " + (tmp / "b.png").string() + " --dpi 50", tmp);
  ++counts.tried;
  ASSERT_EQ(f.exit_code, 0) << f.err;
  EXPECT_NE(f.err.find("warning: " + w.string() + ": unverified (format 1)\n"), std::string::npos) << f.err;
  EXPECT_EQ(image::read_png(tmp / "b.png").metadata.at("warning"), w.string() + ": unverified (format 1)");
}
#endif

// --- The report: a rerun checks the manifest's hashes and redoes what does not match -------

struct ReportCase {
  std::string file;              ///< relative to the report folder
  std::size_t damage;            ///< index into damages(); npos: the whole folder removed
  std::string note;              ///< expected "note: ..." line ("" for none); {W} is the folder
  std::string simulated, drawn;  ///< expected "(N simulated)", "(N drawn)"
};

TEST(FaultsReport, ARerunRedoesWhatIsDamagedAndSaysWhy) {
  set_environment();
  Counts counts{"tres report rerun on damaged outputs"};
  TempDir tmp("faults_report");
  const fs::path base = tmp / "base";
  const std::string args = " --only 1 --jobs 1 --conditions " + source_path("report/conditions");
  const auto first = run_tres("report --no-animations -o " + base.string() + args, tmp);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto manifest = nlohmann::json::parse(slurp(base / "manifest.json"));
  std::vector<std::string> figures;
  for (const auto& [name, e] : manifest.at("figures").items()) figures.push_back(name);
  ASSERT_FALSE(figures.empty());
  const std::string fig = figures.back();
  const std::string all_drawn = fmt::format("({} drawn)", figures.size());
  const std::string csv = slurp(base / "runs/1/history.csv");
  const auto sum = nlohmann::json::parse(slurp(base / "runs/1/summary.json"));
  std::vector<ReportCase> cases = {
      {"", 0, "", "(0 simulated)", "(0 drawn)"},  // nothing damaged: nothing redone
      {"runs/1/history.csv", 1, "run 1: redone: history.csv: {ROWS} rows, summary.json says {ALL}: truncated or edited",
       "(1 simulated)", "(0 drawn)"},
      {"runs/1/summary.json", 4, "run 1: redone: summary.json: its content does not match its self_hash",
       "(1 simulated)", "(0 drawn)"},
      {"runs/1/scenario.resolved.yaml", 6,
       "run 1: redone: scenario.resolved.yaml: missing (summary.json lists it): deleted", "(1 simulated)", "(0 drawn)"},
      {"runs/1", std::string::npos, "run 1: redone: {W}/runs/1 is missing", "(1 simulated)", "(0 drawn)"},
      {fig, 1, "figures " + fig + ": redone: " + fig + ": content does not match its hash in manifest.json",
       "(0 simulated)", "(1 drawn)"},
      {"thumbs/" + fig, 6, "figures " + fig + ": redone: thumbs/" + fig + ": missing", "(0 simulated)", "(1 drawn)"},
      {"manifest.json", 1, "{W}/manifest.json: damaged (not valid JSON", "(0 simulated)", all_drawn},
      {"manifest.json", 5,
       "{W}/manifest.json: damaged (not valid JSON (0 bytes)): rebuilt from the run directories that verify; the rest "
       "is redone",
       "(0 simulated)", all_drawn},
      {"report.json", 4, "", "(0 simulated)", "(0 drawn)"},
      {"index.html", 5, "", "(0 simulated)", "(0 drawn)"},
  };
  const fs::path w = tmp / "w";
  for (auto c : cases) {
    SCOPED_TRACE(c.file + " " + (c.damage < damages().size() ? damages()[c.damage].name : "removed"));
    copy_tree(base, w);
    if (c.damage == std::string::npos)
      fs::remove_all(w / c.file);
    else if (!c.file.empty())
      (void)damage(w / c.file, damages()[c.damage]);
    const auto replace = [&](std::string s, const std::string& key, const std::string& value) {
      if (const auto at = s.find(key); at != std::string::npos) s.replace(at, key.size(), value);
      return s;
    };
    c.note = replace(c.note, "{W}", w.string());
    c.note = replace(c.note, "{ROWS}", std::to_string(rows_of(csv.substr(0, csv.size() / 2))));
    c.note = replace(c.note, "{ALL}", std::to_string(sum["files"]["history.csv"]["rows"].get<std::uint64_t>()));
    const auto r = run_tres("report --no-animations -o " + w.string() + args, tmp);
    ++counts.tried;
    ASSERT_EQ(r.exit_code, 0) << r.err;
    if (c.note.empty())
      EXPECT_EQ(r.err.find("note: "), std::string::npos) << r.err;
    else
      EXPECT_NE(r.err.find("note: " + c.note), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.simulated), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.drawn), std::string::npos) << r.err;
    if (c.simulated != "(0 simulated)" || c.drawn != "(0 drawn)" || !c.file.empty()) ++counts.redone;
    // What was redone is what was there before, byte for byte.
    for (const std::string& f :
         {std::string("runs/1/history.csv"), std::string("runs/1/summary.json"), std::string("manifest.json"),
          std::string("report.json"), std::string("index.html"), fig, "thumbs/" + fig}) {
      EXPECT_EQ(slurp(w / f), slurp(base / f)) << f;
    }
  }
}

// --- Sweeps: a resume checks results.csv, sweep.json and its parts ----------------------------

TEST(FaultsSweep, AResumeRedoesDamagedResultsAndParts) {
  Counts counts{"tres sweep resume on damaged results and parts"};
  TempDir tmp("faults_sweep");
  const auto file = tmp.write(
      "s.yaml", "base: " + source_path("report/conditions/condition-01.yaml") +
                    "\ngrid:\n  LJTMAX: [1000 lbf, 2000 lbf]\n  TMAX: {from: 0.20 s, to: 0.34 s, steps: 2}\n");
  const fs::path base = tmp / "base";
  ASSERT_EQ(run_tres("sweep " + file.string() + " --out " + base.string() + " -j 1", tmp).exit_code, 0);
  const std::string results = slurp(base / "results.csv");
  ASSERT_EQ(rows_of(results), 4U);
  struct Case {
    std::string file;
    std::size_t damage;
    std::string note;  // {W} is the folder
  };
  const std::vector<Case> cases = {
      {"results.csv", 1,
       "{W}/results.csv: {ROWS} rows, results.check.json says 4: truncated or edited: the sweep is run again"},
      {"results.csv", 4, "{W}/results.csv: content does not match its hash in results.check.json"},
      {"results.csv", 5,
       "{W}/results.csv: empty, results.check.json says {BYTES} bytes: emptied: the sweep is run again"},
      {"results.check.json", 6,
       "{W}/results.check.json: missing: results.csv cannot be checked: the sweep is run again"},
      {"results.check.json", 1, "{W}/results.check.json: damaged (not the JSON tres writes): the sweep is run again"},
      {"sweep.json", 1, "{W}/sweep.json: damaged or edited: rewritten"},
      {"sweep.json", 5, "{W}/sweep.json: damaged or edited: rewritten"},
  };
  const fs::path w = tmp / "w";
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file + ": " + damages()[c.damage].name);
    copy_tree(base, w);
    (void)damage(w / c.file, damages()[c.damage]);
    std::string note = c.note;
    note.replace(note.find("{W}"), 3, w.string());
    if (const auto at = note.find("{ROWS}"); at != std::string::npos)
      note.replace(at, 6, std::to_string(rows_of(slurp(w / c.file))));
    if (const auto at = note.find("{BYTES}"); at != std::string::npos)
      note.replace(at, 7, std::to_string(results.size()));
    if (c.file == "results.csv") {  // merge refuses it too
      const auto m = run_tres("sweep merge " + w.string() + " -o " + (tmp / "m").string(), tmp);
      ++counts.tried;
      EXPECT_EQ(m.exit_code, 2);
      EXPECT_EQ(m.err.rfind(w.string() + "/results.csv: ", 0), 0U) << m.err;
      EXPECT_NE(m.err.find("(rerun the shard: tres sweep redoes it)\n"), std::string::npos) << m.err;
      if (m.exit_code == 2) ++counts.refused;
    }
    const auto r = run_tres("sweep " + file.string() + " --out " + w.string() + " -j 1", tmp);
    ++counts.tried;
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("note: " + note), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("(0 resumed, 4 run now)"), std::string::npos) << r.out;
    EXPECT_EQ(slurp(w / "results.csv"), results);
    ++counts.redone;
  }

  // Parts: a whole one is resumed; a damaged one is run again.
  const std::string fingerprint =
      nlohmann::json::parse(slurp(base / "sweep.json")).at("fingerprint").get<std::string>();
  const std::string rows = results.substr(results.find('\n') + 1);
  const std::string part = rows + "#xxh3 " + xxh3_hex(fingerprint + "\n" + rows) + "\n";
  const std::string part_name = "parts/0000000000-0000000004.csv";
  for (const std::size_t d : {std::size_t{99}, std::size_t{1}, std::size_t{3}, std::size_t{4}}) {
    SCOPED_TRACE(part_name + (d < 99 ? ": " + damages()[d].name : ": whole"));
    copy_tree(base, w);
    fs::remove(w / "results.csv");
    fs::remove(w / "results.check.json");
    fs::create_directories(w / "parts");
    std::ofstream(w / part_name, std::ios::binary) << part;
    if (d < 99) (void)damage(w / part_name, damages()[d]);
    const auto r = run_tres("sweep " + file.string() + " --out " + w.string() + " -j 1", tmp);
    ++counts.tried;
    ASSERT_EQ(r.exit_code, 0) << r.err;
    if (d == 99) {
      EXPECT_NE(r.out.find("(4 resumed, 0 run now)"), std::string::npos) << r.out;
      EXPECT_EQ(r.err.find("note: "), std::string::npos) << r.err;
    } else {
      EXPECT_NE(r.err.find("note: " + w.string() + "/" + part_name + ": "), std::string::npos) << r.err;
      EXPECT_NE(r.out.find("(0 resumed, 4 run now)"), std::string::npos) << r.out;
      ++counts.redone;
    }
    EXPECT_EQ(slurp(w / "results.csv"), results);
  }
}

// --- Failed writes: exit 4, the file and the reason, nothing under a final name, a rerun -----

TEST(FaultsWrites, FileSizeLimitEndsWithExitFourAndARerunCompletes) {
  set_environment();  // animate's GL shader cache
  Counts counts{"writes past a file-size limit (RLIMIT_FSIZE)"};
  TempDir tmp("faults_fsize");
  const std::string exe = TRES_EXE;
  const std::string scenario = source_path("report/conditions/condition-01.yaml");
  const fs::path& run = pristine_run();
  const auto sweep_file = tmp.write("s.yaml", "base: " + scenario + "\ngrid:\n  LJTMAX: [1000 lbf, 2000 lbf]\n");
  struct Case {
    std::string what, args;
    fs::path out;
    rlim_t limit;
    std::string expected_err;  // exact, or the start of it when `prefix`
    bool prefix;
  };
  const fs::path o = tmp / "o";
  const std::vector<Case> cases = {
      {"run", "run " + scenario + " -o " + o.string() + " -q", o, 100000,
       o.string() + "/history.csv: cannot write: File too large\n", false},
      {"report",
       "report --no-animations --only 1 --jobs 1 --conditions " + source_path("report/conditions") + " -o " +
           o.string(),
       o, 100000, o.string() + "/runs/1/history.csv: cannot write: File too large\n", false},
      {"sweep", "sweep " + sweep_file.string() + " --out " + o.string() + " -j 1", o, 100,
       o.string() + "/sweep.json: cannot write: File too large\n", false},
      {"compare", "compare " + run.string() + " " + run.string() + " -o " + o.string() + " -q", o, 1000,
       o.string() + "/", true},
#ifdef TRES_TEST_HAVE_RENDER
      {"animate", "animate " + run.string() + " -o " + o.string() + " --size 64x36 --fps 2 --slowmo 1 --no-video", o,
       1000, o.string() + "/frame-00000.png: cannot write: File too large\n", false},
#endif
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    fs::remove_all(c.out);
    const auto r = run_limited(exe + " " + c.args, c.limit);
    ++counts.tried;
    EXPECT_EQ(r.exit_code, 4) << r.err;
    if (c.prefix) {
      EXPECT_EQ(r.err.rfind(c.expected_err, 0), 0U) << r.err;
      EXPECT_TRUE(r.err.ends_with(": cannot write: File too large\n")) << r.err;
    } else {
      EXPECT_EQ(r.err, c.expected_err);
    }
    if (r.exit_code == 4) ++counts.failed_writes;
    if (c.what == "animate") {
      EXPECT_EQ(names_in(c.out), std::vector<std::string>{});  // OUT is made first; no frame in it
    } else if (c.what != "report" && c.what != "sweep") {
      EXPECT_FALSE(fs::exists(c.out));  // a report or sweep folder is resumed in place
    }
    for (const auto& n : names_in(tmp.path)) EXPECT_EQ(n.find(".tmp-"), std::string::npos) << n;  // no temporaries left
    const auto again = run_tres(c.args, tmp);
    EXPECT_TRUE(again.exit_code == 0 || (c.what == "compare" && again.exit_code == 1)) << again.err;
    ++counts.tried;
  }
}

TEST(FaultsWrites, AFileInPlaceOfAFolderAndAFullDisk) {
  Counts counts{"a file in place of a folder, a full tmpfs, no permission"};
  TempDir tmp("faults_paths");
  const std::string scenario = source_path("report/conditions/condition-01.yaml");
  const auto blocker = tmp.write("blocker", "a file, not a folder\n");
  for (const std::string& cmd :
       {"run " + scenario + " -q -o " + (blocker / "r").string(),
        "compare " + pristine_run().string() + " " + pristine_run().string() + " -q -o " + (blocker / "d").string()}) {
    SCOPED_TRACE(cmd);
    const auto r = run_tres(cmd, tmp);
    ++counts.tried;
    EXPECT_EQ(r.exit_code, 4);
    EXPECT_EQ(r.err, blocker.string() + ": cannot create the output folder: Not a directory\n");
    if (r.exit_code == 4) ++counts.failed_writes;
  }
  {
    const auto r = run_tres("report --no-animations --only 1 -o " + (blocker / "rep").string(), tmp);
    ++counts.tried;
    EXPECT_EQ(r.exit_code, 4);
    EXPECT_EQ(r.err.rfind(blocker.string(), 0), 0U) << r.err;
    EXPECT_TRUE(r.err.ends_with(": Not a directory\n")) << r.err;
    if (r.exit_code == 4) ++counts.failed_writes;
  }
  if (::geteuid() == 0) {
    std::printf("faults: EACCES skipped: running as root, which permissions do not stop\n");
    ++counts.skipped;
  } else {
    const fs::path locked = tmp / "locked";
    fs::create_directories(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    const auto r = run_tres("run " + scenario + " -q -o " + (locked / "r").string(), tmp);
    ++counts.tried;
    EXPECT_EQ(r.exit_code, 4);
    EXPECT_TRUE(r.err.ends_with(": Permission denied\n")) << r.err;
    if (r.exit_code == 4) ++counts.failed_writes;
    fs::permissions(locked, fs::perms::owner_all);
  }
  const fs::path mnt = tmp / "small";
  fs::create_directories(mnt);
  if (::mount("tres-faults", mnt.c_str(), "tmpfs", 0, "size=128k") != 0) {
    std::printf("faults: tmpfs skipped: mount: %s\n", std::strerror(errno));
    ++counts.skipped;
    return;
  }
  const auto r = run_tres("run " + scenario + " -q -o " + (mnt / "r").string(), tmp);
  ++counts.tried;
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_EQ(r.err, (mnt / "r").string() + "/history.csv: cannot write: No space left on device\n");
  EXPECT_EQ(names_in(mnt), std::vector<std::string>{});  // nothing left, not even the staging folder
  if (r.exit_code == 4) ++counts.failed_writes;
#ifdef TRES_TEST_HAVE_RENDER
  {
    // Frames fill the disk partway: the ones already written go too (no part of an animation
    // under a final name), and OUT is left empty.
    set_environment();
    const auto a = run_tres("animate " + pristine_run().string() + " -o " + (mnt / "a").string() +
                                " --size 320x180 --fps 10 --slowmo 1 --no-video",
                            tmp);
    ++counts.tried;
    EXPECT_EQ(a.exit_code, 4) << a.err;
    EXPECT_TRUE(a.err.ends_with(": cannot write: No space left on device\n")) << a.err;
    EXPECT_EQ(names_in(mnt / "a"), std::vector<std::string>{});
    if (a.exit_code == 4) ++counts.failed_writes;
  }
#endif
  ::umount2(mnt.c_str(), MNT_DETACH);
}

}  // namespace
}  // namespace tres::test
