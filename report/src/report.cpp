// The report pipeline (report.hpp): plan -> runs over --jobs threads -> sheets -> the appendix's
// sweeps and their figures (--sweeps) -> animations -> index.html and report.json, each stage
// redoing only what the manifest says is stale.
#include "tres/report/report.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "appendix_sweep.hpp"
#include "claims.hpp"
#include "launch_study.hpp"
#include "report_pages.hpp"
#include "tres/assets/model.hpp"
#include "tres/common/atomic_file.hpp"
#include "tres/common/error.hpp"
#include "tres/common/hash.hpp"
#include "tres/common/parallel_for.hpp"
#include "tres/common/verify.hpp"
#include "tres/common/version.hpp"
#include "tres/pipeline/run_and_judge.hpp"
#include "tres/sim/run_directory.hpp"
#include "tres/sim/scenario.hpp"

namespace tres::report {
namespace {

using pipeline::Judge;
using pipeline::JudgedRun;
using pipeline::run_and_judge;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::optional<std::string> read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Leaves an unchanged file alone (its time stamp too): a rerun that changes nothing writes nothing.
bool write_if_changed(const fs::path& p, const std::string& content) {
  if (const auto old = read_text(p); old && *old == content) return false;
  write_file_atomic(p, content);
  return true;
}

/// The input hash and the file hashes (XXH3-64, tres/common/verify.hpp) of every finished item.
/// An item is entered only after its files are under their final names; the file is rewritten
/// atomically after each entry, so a killed report loses at most the items in flight. A rerun
/// trusts an item only when its inputs match and its files still have the recorded hashes; a
/// manifest that cannot be read is rebuilt from the run directories that verify (their
/// summary.json says which inputs made them), and the rest is redone.
class Manifest {
 public:
  struct Entry {
    std::string input;
    std::map<std::string, std::string> files;  ///< path (relative to the report folder) -> hash
  };

  Manifest(fs::path file, std::vector<std::string>& notes) : file_(std::move(file)) {
    std::string damage;
    if (const auto text = read_text(file_)) {
      try {
        j_ = nlohmann::json::parse(*text);
        if (!j_.is_object())
          damage = "not a JSON object";
        else if (j_.value("format", 0) == 1)
          j_ = nlohmann::json::object();  // an older tres: rebuilt quietly
        else if (j_.value("format", 0) != kFormat)
          damage = "no \"format\": 2";
      } catch (const nlohmann::json::exception&) {
        damage = fmt::format("not valid JSON ({} bytes)", text->size());
      }
    } else if (fs::exists(file_)) {
      damage = "cannot be read";
    }
    if (!damage.empty()) {
      notes.push_back(fmt::format("{}: damaged ({}): rebuilt from the run directories that verify; the rest is redone",
                                  file_.string(), damage));
      j_ = nlohmann::json::object();
    }
    if (!j_.is_object()) j_ = nlohmann::json::object();
    j_["format"] = kFormat;
    for (const char* k : {"runs", "figures", "sequences", "animations", "sweeps", "sweep_figures", "launch",
                          "launch_figures", "claims"}) {
      if (!j_.contains(k) || !j_[k].is_object()) j_[k] = nlohmann::json::object();
    }
  }
  /// The entry of `key`, if it is well formed.
  [[nodiscard]] std::optional<Entry> entry(const char* kind, const std::string& key) const {
    const std::lock_guard lock(mutex_);
    const auto& m = j_.at(kind);
    if (!m.contains(key) || !m[key].is_object()) return std::nullopt;
    const auto& e = m[key];
    if (!e.contains("input") || !e["input"].is_string() || !e.contains("files") || !e["files"].is_object())
      return std::nullopt;
    Entry out{e["input"].get<std::string>(), {}};
    for (const auto& [name, h] : e["files"].items()) {
      if (!h.is_string()) return std::nullopt;
      out.files[name] = h.get<std::string>();
    }
    return out;
  }
  void set(const char* kind, const std::string& key, const std::string& input,
           const std::map<std::string, std::string>& files) {
    const std::lock_guard lock(mutex_);
    j_[kind][key] = {{"input", input}, {"files", files}};
    write_file_atomic(file_, j_.dump(2) + "\n");  // sorted keys: the bytes do not depend on the order of completion
  }

 private:
  static constexpr int kFormat = 2;
  fs::path file_;
  nlohmann::json j_;
  mutable std::mutex mutex_;
};

/// The hashes of `files` (relative to `root`); a file that cannot be read is left out.
std::map<std::string, std::string> hash_files(const fs::path& root, const std::vector<std::string>& files) {
  std::map<std::string, std::string> out;
  for (const auto& f : files) {
    if (const auto bytes = read_bytes_if_any(root / f)) out[f] = xxh3_hex(*bytes);
  }
  return out;
}

/// Why the files recorded in `e` are not to be trusted ("thumbs/fig-10.png: missing (manifest.json
/// lists it): deleted"), or "": record_problem, the test every index of tres's outputs shares.
std::string files_problem(const fs::path& root, const Manifest::Entry& e) {
  for (const auto& [f, h] : e.files) {
    if (std::string why =
            record_problem(root, f, {.bytes = std::nullopt, .rows = std::nullopt, .hash = h}, "manifest.json");
        !why.empty())
      return why;
  }
  return "";
}

/// The hashes a run directory's entry records: each file's as found by its check.
std::map<std::string, std::string> run_files(const RunCheck& c) { return c.hashes; }

/// The input hash of the run that wrote `dir`, from its summary.json (scenario_hash,
/// tres_version, format_version): how a lost manifest is rebuilt. "" when it cannot be told.
std::string input_hash_of_run(const fs::path& dir) {
  const auto text = read_text(dir / "summary.json");
  if (!text) return "";
  try {
    const auto j = nlohmann::json::parse(*text);
    return hash_hex(fmt::format("run\n{}\n{}\n{}\n", j.at("scenario_hash").get<std::string>(),
                                j.at("tres_version").get<std::string>(), j.at("format_version").get<int>()));
  } catch (const nlohmann::json::exception&) {
    return "";
  }
}

/// Live progress on stderr (only when enabled): items done per stage and the time left.
class Progress {
 public:
  Progress(bool enabled, int jobs) : enabled_(enabled), jobs_(std::max(1, jobs)), t0_(Clock::now()) {}
  void set_totals(int runs, int figures, int animations) {
    const std::lock_guard lock(mutex_);
    runs_total_ = runs;
    figures_total_ = figures;
    animations_total_ = animations;
    print_locked();
  }
  /// The appendix: runs of the sweeps to run, and sweep figures to draw.
  void set_sweep_totals(std::int64_t runs, int figures) {
    const std::lock_guard lock(mutex_);
    sweep_runs_total_ = runs;
    sweep_figures_total_ = figures;
    sweeps_t0_ = Clock::now();
    print_locked();
  }
  /// Runs of the appendix's sweeps done so far (resumed ones included).
  void sweep_runs_done(std::int64_t done) {
    const std::lock_guard lock(mutex_);
    if (done > 0) sweep_run_cost_s_ = seconds_since(sweeps_t0_) * jobs_ / static_cast<double>(done);
    sweep_runs_done_ = done;
    print_locked();
  }
  /// More runs of the appendix to do (the launch-instant study's).
  void add_sweep_runs(std::int64_t runs) {
    const std::lock_guard lock(mutex_);
    sweep_runs_total_ += runs;
  }
  void sweep_figure_done(double wall_s) { done(sweep_figures_done_, figure_cost_s_, wall_s); }
  void run_done(double wall_s) { done(runs_done_, run_cost_s_, wall_s); }
  void figure_done(double wall_s) { done(figures_done_, figure_cost_s_, wall_s); }
  void animation_done(double wall_s) { done(animations_done_, animation_cost_s_, wall_s); }
  void finish() {
    const std::lock_guard lock(mutex_);
    if (enabled_ && printed_) std::fputs("\r\033[K", stderr);
  }

 private:
  void done(int& counter, double& cost, double wall_s) {
    const std::lock_guard lock(mutex_);
    ++counter;
    cost = cost <= 0.0 ? wall_s : 0.7 * cost + 0.3 * wall_s;  // a running estimate per item
    print_locked();
  }
  void print_locked() {
    if (!enabled_) return;
    const double left = (runs_total_ - runs_done_) * run_cost_s_ / jobs_ +
                        (figures_total_ - figures_done_) * figure_cost_s_ +
                        static_cast<double>(sweep_runs_total_ - sweep_runs_done_) * sweep_run_cost_s_ / jobs_ +
                        (sweep_figures_total_ - sweep_figures_done_) * figure_cost_s_ +
                        (animations_total_ - animations_done_) * animation_cost_s_;
    std::string line =
        fmt::format("tres report: runs {}/{}, figures {}/{}", runs_done_, runs_total_, figures_done_, figures_total_);
    if (sweep_runs_total_ + sweep_figures_total_ > 0) {
      line += fmt::format(", sweep runs {}/{}, sweep figures {}/{}", sweep_runs_done_, sweep_runs_total_,
                          sweep_figures_done_, sweep_figures_total_);
    }
    if (animations_total_ > 0) line += fmt::format(", animations {}/{}", animations_done_, animations_total_);
    line += fmt::format("; {:.1f} s", seconds_since(t0_));
    if (runs_done_ + figures_done_ + sweep_runs_done_ + sweep_figures_done_ > 0) {
      line += fmt::format(", about {:.0f} s left", std::max(0.0, left));
    }
    std::fputs(("\r" + line + "\033[K").c_str(), stderr);
    std::fflush(stderr);
    printed_ = true;
  }

  bool enabled_;
  int jobs_;
  Clock::time_point t0_;
  std::mutex mutex_;
  int runs_total_ = 0, figures_total_ = 0, animations_total_ = 0;
  int runs_done_ = 0, figures_done_ = 0, animations_done_ = 0;
  std::int64_t sweep_runs_total_ = 0, sweep_runs_done_ = 0;
  int sweep_figures_total_ = 0, sweep_figures_done_ = 0;
  Clock::time_point sweeps_t0_;
  double run_cost_s_ = 0.4, figure_cost_s_ = 0.2, animation_cost_s_ = 20.0;  // first guesses, then measured
  double sweep_run_cost_s_ = 0.01;                                           // one run without a history, one thread
  bool printed_ = false;
};

/// Removes the temporaries (".NAME.tmp-PID-N", tres::temporary_sibling) that a killed tres
/// left behind: those of processes that no longer exist.
void remove_dead_temporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> dead;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto at = name.rfind(".tmp-");
    if (name.empty() || name.front() != '.' || at == std::string::npos) continue;
    const long pid = std::strtol(name.c_str() + at + 5, nullptr, 10);
    if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      dead.push_back(e.path());
  }
  for (const auto& p : dead) fs::remove_all(p, ec);
}

constexpr std::string_view kCaptionNote =
    "Representative reconstruction of the report's flight condition, not the test data; not tuned to the report's "
    "outcomes.";
constexpr std::string_view kSweepNote =
    "Base scenario: a representative reconstruction of the report's flight condition, not the test data; not tuned to "
    "the "
    "report's outcomes.";

/// A sweep of the appendix and its input hashes.
struct SweepItem {
  std::string name;  ///< the file's stem
  std::string file;  ///< the file's name
  std::unique_ptr<detail::AppendixSweep> sweep;
  std::string hash;         ///< its results' inputs (manifest "sweeps")
  std::string figure_hash;  ///< its figure's (manifest "sweep_figures")
};

/// One run of the report: its plan entry, its scenario, its input hash (the resolved scenario
/// and the tres version) and whether it must be redone.
struct RunItem {
  const PlannedRun* plan;
  sim::Scenario scenario;
  std::string hash;
  bool stale;
};

/// Whether an item other than a run is fresh: (kind, key, input hash, files it must have).
using FreshTest =
    std::function<bool(const char*, const std::string&, const std::string&, const std::vector<std::string>&)>;

std::string launch_file(const std::string& run) { return "launch/" + run + ".json"; }

/// 4b. The launch-instant study of every run (docs/report.md, "The launch instant"): its 24
/// instants judged over `jobs` threads, each run's result in launch/<run>.json. A run's study
/// depends on the run's input hash, the number of instants and the tres version. Returns the
/// studies in run order; `runs_done` the runs simulated now.
struct LaunchItem {
  const RunItem* run;
  std::string hash;
  detail::LaunchStudy study;
};
std::vector<LaunchItem> launch_stage(const std::vector<RunItem>& runs, const fs::path& out, Manifest& manifest,
                                     const FreshTest& fresh, bool force, int jobs, std::int64_t& runs_done,
                                     const std::function<void(std::int64_t)>& progress) {
  using Item = LaunchItem;
  std::vector<Item> items, todo;
  for (const auto& r : runs) {
    Item item{&r, hash_hex(fmt::format("launch\n{}\n{}\n{}\n", r.hash, detail::kLaunchInstants, version())), {}};
    item.study.run = r.plan->run;
    item.study.rotating = detail::rotating(r.scenario);
    item.study.period_s = detail::launch_period_s(r.scenario);
    const std::string file = launch_file(r.plan->run);
    if (force || !fresh("launch", r.plan->run, item.hash, {file})) {
      todo.push_back(std::move(item));
      continue;
    }
    const auto text = read_text(out / file);
    try {
      item.study = detail::launch_study_from_json(nlohmann::json::parse(text.value_or("")), (out / file).string());
      items.push_back(std::move(item));
    } catch (const std::exception&) {  // verified by its hash, so only an older tres's layout
      todo.push_back(std::move(item));
    }
  }
  if (!todo.empty()) {
    fs::create_directories(out / "launch");
    const auto n = static_cast<int>(todo.size()) * detail::kLaunchInstants;
    std::vector<std::vector<detail::LaunchPoint>> points(todo.size(),
                                                         std::vector<detail::LaunchPoint>(detail::kLaunchInstants));
    const Judge judge;
    std::atomic<std::int64_t> done{0};
    parallel_for(n, jobs, [&](int i) {
      const auto r = static_cast<std::size_t>(i / detail::kLaunchInstants);
      const auto k = static_cast<std::size_t>(i % detail::kLaunchInstants);
      const double t0_s = detail::launch_instants(todo[r].study.period_s)[k];
      const JudgedRun jr = run_and_judge(judge, detail::at_instant(todo[r].run->scenario, t0_s), sim::RunOptions{});
      points[r][k] = detail::launch_point(t0_s, jr.outcome);
      if (const auto d = ++done; d % detail::kLaunchInstants == 0) progress(d);
    });
    for (std::size_t r = 0; r < todo.size(); ++r) {
      todo[r].study.points = std::move(points[r]);
      const std::string file = launch_file(todo[r].study.run);
      write_file_atomic(out / file, detail::to_json(todo[r].study).dump(2) + "\n");
      manifest.set("launch", todo[r].study.run, todo[r].hash, hash_files(out, {file}));
    }
    runs_done = n;
    progress(n);
    for (auto& t : todo) items.push_back(std::move(t));
  }
  // In run order, whichever were read and whichever simulated.
  std::vector<Item> ordered;
  for (const auto& r : runs) {
    for (auto& it : items) {
      if (it.run == &r) ordered.push_back(std::move(it));
    }
  }
  return ordered;
}

/// The launch-instant figures: one per flight-condition figure (Figs. 2-9) that shows a rotating
/// condition, a panel per selected run of its rotating conditions: fig-launch-NN.png. A figure's
/// inputs: its runs' study hashes, the stack fingerprint, the note and the tres version.
std::vector<detail::LaunchFigurePage> launch_figure_stage(const Plan& plan, const std::vector<LaunchItem>& studies,
                                                          const fs::path& out, Manifest& manifest,
                                                          const FreshTest& fresh, bool force, FigureDrawer* drawer,
                                                          const std::string& fingerprint, int& drawn) {
  std::vector<detail::LaunchFigurePage> pages;
  for (const auto& cf : plan.conditions_figures) {
    detail::LaunchFigurePage page{cf.figure, fmt::format("fig-launch-{:02}.png", cf.figure), "", {}, false, false};
    LaunchPlot plot;
    std::string inputs =
        fmt::format("launch figure\n{}\n{}\n{}\n{}\n", cf.figure, fingerprint, kCaptionNote, version());
    std::vector<std::string> conditions;
    for (const auto& item : studies) {
      const PlannedRun& p = *item.run->plan;
      if (!item.study.rotating ||
          std::find(cf.conditions.begin(), cf.conditions.end(), p.condition) == cf.conditions.end()) {
        continue;
      }
      if (std::find(conditions.begin(), conditions.end(), p.condition) == conditions.end())
        conditions.push_back(p.condition);
      LaunchPlot::Series series{p.run,
                                fmt::format("Run {}: condition {}, THARV {:g}°", p.run, p.condition, p.THARV_deg),
                                item.study.period_s,
                                {}};
      for (const auto& pt : item.study.points) {
        series.points.push_back({pt.start_s, pt.success.value_or(false), pt.margin_ft().value_or(std::nan(""))});
      }
      plot.series.push_back(std::move(series));
      page.runs.push_back(p.run);
      inputs += p.run + "=" + item.hash + "\n";
    }
    if (plot.series.empty()) continue;
    std::string list;
    for (std::size_t i = 0; i < conditions.size(); ++i) {
      list += (i == 0 ? "" : i + 1 == conditions.size() ? " and " : ", ") + conditions[i];
    }
    page.title = fmt::format("Launch instant, {} {} (Fig. {})", conditions.size() == 1 ? "condition" : "conditions",
                             list, cf.figure);
    plot.title = page.title;
    if (drawer) {
      const std::string h = hash_hex(inputs);
      if (force || !fresh("launch_figures", page.file, h, {page.file, "thumbs/" + page.file})) {
        fs::create_directories(out / "thumbs");
        drawer->draw_launch(plot, out, page.file, std::string(kCaptionNote));
        manifest.set("launch_figures", page.file, h, hash_files(out, {page.file, "thumbs/" + page.file}));
        ++drawn;
      }
      page.exists = fs::exists(out / page.file);
      page.thumb = fs::exists(out / "thumbs" / page.file);
    }
    pages.push_back(std::move(page));
  }
  return pages;
}

/// 4c. The report's three claims tested by simulation (docs/claims.md), kept in claims.json and
/// redone when what they depend on (claims::claims_fingerprint: the three scenarios as resolved,
/// the tres version, the module's definitions) changes. Needs condition-01, -08 and -09 in the
/// conditions folder; without them the appendix says so instead.
std::optional<std::vector<claims::ClaimResult>> claims_stage(const fs::path& conditions_dir, const fs::path& out,
                                                             Manifest& manifest, const FreshTest& fresh, bool force,
                                                             int jobs, ReportSummary& summary) {
  for (const char* f : {"condition-01.yaml", "condition-08.yaml", "condition-09.yaml"}) {
    if (!fs::exists(conditions_dir / f)) {
      summary.notes.push_back(
          fmt::format("the report's claims are not tested: {} is missing", (conditions_dir / f).string()));
      return std::nullopt;
    }
  }
  const std::string hash =
      hash_hex(fmt::format("claims\n{}\n{}\n", claims::claims_fingerprint(conditions_dir), version()));
  if (!force && fresh("claims", "claims", hash, {"claims.json"})) {
    try {
      return claims::from_json(nlohmann::ordered_json::parse(read_text(out / "claims.json").value_or("")));
    } catch (const std::exception&) {  // verified by its hash, so only an older tres's layout: redone
    }
  }
  const Judge judge;
  auto result = claims::test_claims(judge, conditions_dir, jobs);
  write_file_atomic(out / "claims.json", claims::to_json(result).dump(2) + "\n");
  manifest.set("claims", "claims", hash, hash_files(out, {"claims.json"}));
  summary.claims_done = true;
  return result;
}

/// True when `dir` holds a sweep other than the one with `fingerprint` (tres sweep would
/// refuse to resume it): a changed sweep file, base scenario or tres version.
bool holds_other_sweep(const fs::path& dir, const std::string& fingerprint) {
  const auto text = read_text(dir / "sweep.json");
  if (!text) return fs::exists(dir);
  try {
    const auto j = nlohmann::json::parse(*text);
    return !j.is_object() || j.value("fingerprint", "") != fingerprint;
  } catch (const nlohmann::json::exception&) {
    return true;
  }
}

}  // namespace

std::string ReportSummary::line() const {
  // The confusion matrix, not a bare agreement count: answering "success" every time would
  // agree on most of the report's runs.
  std::string s = fmt::format(
      "tres report: {} runs ({} simulated), {} successes; against the report's stated outcomes: "
      "{} both success, {} both failure, {} we succeed where it failed, {} we fail where it succeeded",
      runs, runs_done, successes, both_success, both_failure, ours_success_report_failure, ours_failure_report_success);
  if (figures_available)
    s += fmt::format("; {} figures ({} drawn), {} sequence stills drawn", figures, figures_drawn, sequences_drawn);
  else
    s += "; no figures (built without the renderer)";
  if (sweeps > 0) {
    s += fmt::format("; appendix: {} sweeps, {} runs ({} simulated)", sweeps, sweep_runs, sweep_runs_done);
    if (figures_available) s += fmt::format(", {} sweep figures ({} drawn)", sweeps, sweep_figures_drawn);
  }
  if (launch_runs > 0) {
    s += fmt::format("; launch instants: {} runs ({} simulated)", launch_runs, launch_runs_done);
    if (figures_available) s += fmt::format(", {} figures ({} drawn)", launch_figures, launch_figures_drawn);
    s += claims_done ? "; claims tested" : "; claims unchanged";
  }
  if (animations > 0) s += fmt::format("; {} animations ({} made)", animations, animations_done);
  s += fmt::format("; {:.1f} s (simulation {:.1f} s, sheets {:.1f} s", total_s, simulation_s, sheets_s);
  if (sweeps > 0) s += fmt::format(", sweeps {:.1f} s", sweeps_s);
  if (animations > 0) s += fmt::format(", animations {:.1f} s", animations_s);
  s += fmt::format(", HTML {:.2f} s)", html_s);
  return s;
}

namespace {

/// What every stage of make_report shares: the options and plan, the output folder, the
/// manifest, the progress line, the summary being filled, and the drawer (null without the
/// renderer) with its stack fingerprint.
struct Stages {
  const ReportOptions& options;
  const Plan& plan;
  fs::path out;
  int jobs;
  ReportSummary& summary;
  Manifest& manifest;
  Progress& progress;
  FigureDrawer* drawer = nullptr;
  std::string fingerprint;

  /// An item other than a run is fresh when its inputs match and its files have the hashes the
  /// manifest recorded (`files`: what it must have; a missing entry is redone quietly).
  bool item_is_fresh(const char* kind, const std::string& key, const std::string& input,
                     const std::vector<std::string>& files) const {
    const auto e = manifest.entry(kind, key);
    if (!e || e->input != input) return false;
    std::string why = files_problem(out, *e);
    for (const auto& f : files) {
      if (why.empty() && !e->files.contains(f)) why = fmt::format("{}: not in manifest.json", f);
    }
    if (!why.empty()) summary.notes.push_back(fmt::format("{} {}: redone: {}", kind, key, why));
    return why.empty();
  }
  [[nodiscard]] FreshTest fresh() const {
    return [this](const char* kind, const std::string& key, const std::string& input,
                  const std::vector<std::string>& files) { return item_is_fresh(kind, key, input, files); };
  }

  /// A run is fresh when its inputs match the manifest's and its directory verifies with the
  /// files the manifest recorded; without an entry (a lost manifest), when its directory
  /// verifies and its summary.json names the same inputs. Anything else is redone, saying why.
  bool run_is_fresh(const std::string& label, const std::string& input) const {
    const fs::path dir = out / "runs" / label;
    const auto e = manifest.entry("runs", label);
    std::error_code ec;
    if (!fs::exists(dir, ec)) {
      if (e) summary.notes.push_back(fmt::format("run {}: redone: {} is missing", label, dir.string()));
      return false;
    }
    if (e && e->input != input) return false;  // its scenario or tres changed: an ordinary redo
    const RunCheck c = check_run_directory(dir);
    std::string why;
    if (!c.ok())
      why = c.text();
    else if (c.status == RunCheck::Status::kUnverified)
      why = c.text() + ": not written by this tres";
    else if (e && run_files(c) != e->files)
      why = "its files are not those manifest.json recorded: replaced or edited";
    else if (!e && input_hash_of_run(dir) != input)
      return false;  // another scenario's run
    if (!why.empty()) {
      summary.notes.push_back(fmt::format("run {}: redone: {}", label, why));
      return false;
    }
    if (!e) manifest.set("runs", label, input, run_files(c));  // rebuilt from what verifies
    return true;
  }
};

/// The runs --only selects, in the plan's order (all of them without --only).
std::vector<std::string> selected_runs(const ReportOptions& options, const Plan& plan) {
  std::vector<std::string> selected;
  if (options.only.empty()) {
    for (const auto& r : plan.runs) selected.push_back(r.run);
    return selected;
  }
  std::string joined;
  for (const auto& o : options.only) joined += (joined.empty() ? "" : ",") + o;
  return parse_only(joined, plan);
}

/// The appendix's sweep files, read and checked before anything runs.
std::vector<SweepItem> load_appendix_sweeps(const ReportOptions& options) {
  std::vector<SweepItem> sweeps;
  if (!options.sweeps) return sweeps;
  for (const auto& file : load_appendix_list(options.sweeps_dir.empty() ? default_sweeps_dir() : options.sweeps_dir)) {
    SweepItem item{file.stem().string(), file.filename().string(), std::make_unique<detail::AppendixSweep>(file), "",
                   ""};
    item.hash =
        hash_hex(fmt::format("sweep\n{}\n{}\n{}\n", item.sweep->info().fingerprint, version(), format_version()));
    sweeps.push_back(std::move(item));
  }
  return sweeps;
}

/// 1. Scenarios and their input hashes (the resolved scenario and the tres version).
std::vector<RunItem> plan_runs(const Stages& st, const std::vector<std::string>& selected) {
  std::vector<RunItem> runs;
  for (const auto& label : selected) {
    const PlannedRun* p = st.plan.find(label);
    RunItem item{p, sim::load_scenario(st.plan.conditions_dir / p->file), "", false};
    item.hash =
        hash_hex(fmt::format("run\n{}\n{}\n{}\n", sim::scenario_hash(item.scenario), version(), format_version()));
    item.stale = st.options.force || !st.run_is_fresh(label, item.hash);
    runs.push_back(std::move(item));
  }
  return runs;
}

/// 2. The stale runs, over `jobs` threads (Judge is const and shared; each run writes its own folder).
void run_stage(Stages& st, const std::vector<RunItem>& runs) {
  const auto t_sim = Clock::now();
  std::vector<const RunItem*> todo;
  for (const auto& r : runs) {
    if (r.stale) todo.push_back(&r);
  }
  if (!todo.empty()) {
    const assets::Model aircraft = assets::load_aircraft();
    const Judge judge(aircraft);
    parallel_for(static_cast<int>(todo.size()), st.jobs, [&](int i) {
      const auto t0 = Clock::now();
      const RunItem& r = *todo[static_cast<std::size_t>(i)];
      const JudgedRun jr = run_and_judge(judge, r.scenario, sim::RunOptions{});
      sim::write_run_directory(st.out / "runs" / r.plan->run, r.scenario, jr.result, jr.outcome.json);
      st.manifest.set("runs", r.plan->run, r.hash, run_files(check_run_directory(st.out / "runs" / r.plan->run)));
      st.progress.run_done(seconds_since(t0));
    });
  }
  st.summary.runs_done = static_cast<int>(todo.size());
  st.summary.simulation_s = seconds_since(t_sim);
}

/// 3. The sheets. A figure's inputs: the hashes of the runs it draws, the stack fingerprint,
/// the note under its caption and the tres version. With figure_threads > 1 each thread draws
/// with a drawer (a GL context) of its own, made in that thread.
void sheets_stage(Stages& st, const std::vector<PlannedFigure>& figures,
                  const std::map<std::string, std::string>& run_hash) {
  struct FigureItem {
    const PlannedFigure* figure;
    std::string hash;
  };
  std::vector<FigureItem> todo;
  for (const auto& f : figures) {
    std::string inputs = fmt::format("figure\n{}\n{}\n{}\n{}\n{}\n", f.figure, f.conditions_sheet, st.fingerprint,
                                     kCaptionNote, version());
    for (const auto& r : f.runs) inputs += r + "=" + run_hash.at(r) + "\n";
    const std::string h = hash_hex(inputs);
    if (st.options.force ||
        !st.item_is_fresh("figures", f.file_name(), h, {f.file_name(), "thumbs/" + f.file_name()})) {
      todo.push_back({&f, h});
    }
  }
  fs::create_directories(st.out / "thumbs");
  st.progress.set_totals(st.summary.runs_done, static_cast<int>(todo.size()), 0);
  const std::string note(kCaptionNote);
  const int threads = std::max(1, st.options.figure_threads);
  if (!todo.empty()) {
    parallel_for_with(
        static_cast<int>(todo.size()), threads,
        [&]() -> std::unique_ptr<FigureDrawer> { return threads == 1 ? nullptr : make_figure_drawer(); },
        [&](const std::unique_ptr<FigureDrawer>& own, int i) {
          const auto t0 = Clock::now();
          const FigureItem& item = todo[static_cast<std::size_t>(i)];
          std::vector<fs::path> dirs;
          for (const auto& r : item.figure->runs) dirs.push_back(st.out / "runs" / r);
          // Counted once its files are on disk (the drawer's writer thread calls back).
          const std::string file = item.figure->file_name();
          FigureDrawer& drawer = own ? *own : *st.drawer;
          drawer.draw(*item.figure, dirs, st.out, note, [&st, &item, file, t0] {
            st.manifest.set("figures", file, item.hash, hash_files(st.out, {file, "thumbs/" + file}));
            st.progress.figure_done(seconds_since(t0));
          });
          if (own) own->flush();  // a thread's own drawer goes with the thread
        });
    st.drawer->flush();
  }
  st.summary.figures_drawn = static_cast<int>(todo.size());
}

/// 3b. The sequence stills: runs/<run>/sequence.png for every run, and run 1's as Fig. 1
/// (fig-01.png and its thumbnail). Inputs: the run's hash, the stack, the note, the version.
void sequences_stage(Stages& st, const std::vector<RunItem>& runs) {
  struct SequenceItem {
    const std::string* run;
    std::string hash;
    std::vector<std::string> files;
  };
  std::vector<SequenceItem> todo;
  for (const auto& r : runs) {
    SequenceItem item{
        &r.plan->run,
        hash_hex(fmt::format("sequence\n{}\n{}\n{}\n{}\n", r.hash, st.fingerprint, kCaptionNote, version())),
        {"runs/" + r.plan->run + "/sequence.png"}};
    if (r.plan->run == "1") item.files.insert(item.files.end(), {"fig-01.png", "thumbs/fig-01.png"});
    // A run redone now has a new directory (its still went with the old one): no note for that.
    if (st.options.force || r.stale || !st.item_is_fresh("sequences", r.plan->run, item.hash, item.files)) {
      todo.push_back(std::move(item));
    }
  }
  st.progress.set_totals(st.summary.runs_done, st.summary.figures_drawn + static_cast<int>(todo.size()), 0);
  for (const SequenceItem& item : todo) {
    const auto t0 = Clock::now();
    // Run 1's still is Fig. 1 too: drawn once, written to both.
    const bool fig1 = item.files.size() > 1;
    std::vector<fs::path> pngs = {st.out / item.files.front()};
    if (fig1) pngs.push_back(st.out / "fig-01.png");
    st.drawer->draw_sequence(st.out / "runs" / *item.run, pngs, fig1 ? st.out / "thumbs" / "fig-01.png" : fs::path(),
                             std::string(kCaptionNote), [&st, &item, t0] {
                               st.manifest.set("sequences", *item.run, item.hash, hash_files(st.out, item.files));
                               st.progress.figure_done(seconds_since(t0));
                             });
    ++st.summary.sequences_drawn;
  }
  st.drawer->flush();
}

/// 4. The appendix's sweeps: each run into sweeps/<name>/ over `jobs` threads (tres sweep
/// resumes a folder that a killed report left; one that holds another sweep is replaced), then
/// its figure. A sweep's inputs: its fingerprint (the sweep file's text, the base scenario as
/// resolved, the tres version) and the file-format version; its figure's: the sweep's hash, the
/// stack fingerprint, the note and the tres version. Results do not depend on `jobs`. Returns
/// the runs of the sweeps run now (the progress line's count before the launch study's).
std::int64_t sweeps_stage(Stages& st, std::vector<SweepItem>& sweeps) {
  std::vector<SweepItem*> todo, figure_todo;
  std::int64_t todo_runs = 0;
  for (auto& s : sweeps) {
    const std::string rel = "sweeps/" + s.name + "/";
    if (st.options.force || !st.item_is_fresh("sweeps", s.name, s.hash, {rel + "results.csv", rel + "sweep.json"})) {
      // A damaged results.csv is not resumed from: the sweep checks it against
      // results.check.json and runs again what does not verify (sweep/src/runner.cpp).
      todo.push_back(&s);
      todo_runs += s.sweep->info().runs;
    }
    if (!st.drawer) continue;
    const std::string file = detail::sweep_figure_file(s.name, s.sweep->info().sampling);
    s.figure_hash =
        hash_hex(fmt::format("sweep figure\n{}\n{}\n{}\n{}\n", s.hash, st.fingerprint, kSweepNote, version()));
    if (st.options.force || !st.item_is_fresh("sweep_figures", file, s.figure_hash, {file, "thumbs/" + file})) {
      figure_todo.push_back(&s);
    }
  }
  st.progress.set_sweep_totals(todo_runs, static_cast<int>(figure_todo.size()));
  std::int64_t runs_before = 0;
  for (SweepItem* s : todo) {
    const fs::path dir = st.out / "sweeps" / s->name;
    if (st.options.force || holds_other_sweep(dir, s->sweep->info().fingerprint)) fs::remove_all(dir);
    fs::create_directories(dir);
    st.summary.sweep_runs_done += s->sweep->run(
        dir, st.jobs, [&](std::int64_t done, std::int64_t) { st.progress.sweep_runs_done(runs_before + done); },
        st.summary.notes);
    runs_before += s->sweep->info().runs;
    if (!fs::exists(dir / "results.csv"))
      throw std::runtime_error(fmt::format("{}: no results.csv after its sweep", dir.string()));
    const std::string rel = "sweeps/" + s->name + "/";
    st.manifest.set("sweeps", s->name, s->hash, hash_files(st.out, {rel + "results.csv", rel + "sweep.json"}));
  }
  st.summary.sweeps_done = static_cast<int>(todo.size());
  if (!figure_todo.empty()) fs::create_directories(st.out / "thumbs");
  for (SweepItem* s : figure_todo) {
    const auto t0 = Clock::now();
    const std::string file = detail::sweep_figure_file(s->name, s->sweep->info().sampling);
    st.drawer->draw_sweep(st.out / "sweeps" / s->name, st.out, file, std::string(kSweepNote));
    st.manifest.set("sweep_figures", file, s->figure_hash, hash_files(st.out, {file, "thumbs/" + file}));
    st.progress.sweep_figure_done(seconds_since(t0));
  }
  st.summary.sweep_figures_drawn = static_cast<int>(figure_todo.size());
  return runs_before;
}

/// 5. Animations (one at a time: the animator renders with its own context and ffmpeg).
void animations_stage(Stages& st, const std::vector<RunItem>& runs) {
  std::vector<const RunItem*> todo;
  std::vector<std::string> hashes;
  for (const auto& r : runs) {
    const std::string h = hash_hex(fmt::format("animation\n{}\n{}\n{}\n", r.hash, st.fingerprint, version()));
    if (st.options.force ||
        !st.item_is_fresh("animations", r.plan->run, h, {"animations/" + r.plan->run + "/poster.png"})) {
      todo.push_back(&r);
      hashes.push_back(h);
    }
  }
  st.progress.set_totals(st.summary.runs_done, st.summary.figures_drawn, static_cast<int>(todo.size()));
  fs::create_directories(st.out / "animations");
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const auto t0 = Clock::now();
    const auto& r = *todo[i];
    const AnimationOutcome a = write_animation(st.out / "runs" / r.plan->run, st.out / "animations" / r.plan->run);
    if (!a.note.empty()) st.summary.notes.push_back(fmt::format("run {}: {}", r.plan->run, a.note));
    const std::string rel = "animations/" + r.plan->run + "/";
    st.manifest.set("animations", r.plan->run, hashes[i],
                    hash_files(st.out, {rel + "poster.png", rel + "animation.mp4", rel + "animation.gif"}));
    st.progress.animation_done(seconds_since(t0));
  }
  st.summary.animations_done = static_cast<int>(todo.size());
}

/// What the appendix's studies give the page: the launch-instant studies and figures, the claims.
struct AppendixStudies {
  std::vector<LaunchItem> launch;
  std::vector<detail::LaunchFigurePage> launch_figures;
  std::optional<std::vector<claims::ClaimResult>> claims;
};

/// 4b-4c. The launch-instant study with its figures and the report's claims (with --sweeps);
/// `runs_before`: the appendix runs the progress line has counted so far.
AppendixStudies studies_stage(Stages& st, const std::vector<RunItem>& runs, std::int64_t runs_before) {
  AppendixStudies a;
  if (!st.options.sweeps) return a;
  st.summary.launch_runs = static_cast<std::int64_t>(runs.size()) * detail::kLaunchInstants;
  st.progress.add_sweep_runs(st.summary.launch_runs);
  a.launch = launch_stage(runs, st.out, st.manifest, st.fresh(), st.options.force, st.jobs, st.summary.launch_runs_done,
                          [&](std::int64_t d) { st.progress.sweep_runs_done(runs_before + d); });
  st.progress.sweep_runs_done(runs_before + st.summary.launch_runs);
  a.launch_figures = launch_figure_stage(st.plan, a.launch, st.out, st.manifest, st.fresh(), st.options.force,
                                         st.drawer, st.fingerprint, st.summary.launch_figures_drawn);
  st.summary.launch_figures = static_cast<int>(a.launch_figures.size());
  a.claims =
      claims_stage(st.plan.conditions_dir, st.out, st.manifest, st.fresh(), st.options.force, st.jobs, st.summary);
  return a;
}

/// 6. The page and its numbers, from what is on disk; the run counts and the confusion matrix
/// into the summary.
detail::PageInput page_stage(Stages& st, const std::vector<RunItem>& runs, const std::vector<PlannedFigure>& figures,
                             const std::vector<SweepItem>& sweeps, AppendixStudies studies) {
  detail::PageInput page;
  page.plan = &st.plan;
  page.fingerprint = st.fingerprint;
  ReportSummary& summary = st.summary;
  for (const auto& r : runs) {
    detail::RunPage rp;
    rp.plan = r.plan;
    const fs::path file = st.out / "runs" / r.plan->run / "summary.json";
    const auto text = read_text(file);
    if (!text) throw std::runtime_error(fmt::format("{}: missing after its run", file.string()));
    rp.summary = nlohmann::json::parse(*text);
    rp.animation = fs::exists(st.out / "animations" / r.plan->run / "animation.mp4");
    rp.sequence = fs::exists(st.out / "runs" / r.plan->run / "sequence.png");
    rp.poster = fs::exists(st.out / "animations" / r.plan->run / "poster.png");
    for (auto& l : studies.launch) {
      if (l.run == &r) rp.launch = l.study;
    }
    page.runs.push_back(std::move(rp));
  }
  const detail::Confusion matrix = detail::confusion(page.runs);
  summary.successes = detail::successes(page.runs);
  for (const auto& rp : page.runs) {
    const std::string ours = detail::our_outcome(rp.summary);
    summary.agreements += !ours.empty() && ours == rp.plan->reference_outcome ? 1 : 0;
  }
  summary.both_success = matrix.both_success;
  summary.both_failure = matrix.both_failure;
  summary.ours_success_report_failure = matrix.ours_success_report_failure;
  summary.ours_failure_report_success = matrix.ours_failure_report_success;
  page.launch_figures = std::move(studies.launch_figures);
  page.claims = std::move(studies.claims);
  if (st.drawer) {
    for (const auto& f : figures) {
      page.figures.push_back({f, fs::exists(st.out / f.file_name()), fs::exists(st.out / "thumbs" / f.file_name())});
    }
  }
  page.fig01 = fs::exists(st.out / "fig-01.png");
  page.fig01_thumb = fs::exists(st.out / "thumbs" / "fig-01.png");
  page.appendix = st.options.sweeps;
  for (const auto& s : sweeps) {
    detail::SweepPage sp{s.name, s.file, s.sweep->info(), {}, false, false};
    sp.finding = detail::sweep_finding(read_sweep_results(st.out / sp.dir()), sp.info);
    sp.figure = st.drawer && fs::exists(st.out / sp.figure_file());
    sp.thumb = st.drawer && fs::exists(st.out / "thumbs" / sp.figure_file());
    page.sweeps.push_back(std::move(sp));
  }
  return page;
}

}  // namespace

ReportSummary make_report(const ReportOptions& options) {
  const auto t_start = Clock::now();
  ReportSummary summary;
  const Plan plan = load_plan(options.conditions_dir.empty() ? default_conditions_dir() : options.conditions_dir);
  const std::vector<std::string> selected = selected_runs(options, plan);
  const int hw = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  const int jobs = options.jobs > 0 ? options.jobs : hw;
  if (options.jobs > 1024)
    throw InputError("", "jobs", fmt::format("{} is out of range; expected 1 to 1024", options.jobs));
  std::vector<SweepItem> sweeps = load_appendix_sweeps(options);
  summary.sweeps = static_cast<int>(sweeps.size());
  for (const auto& s : sweeps) summary.sweep_runs += s.sweep->info().runs;

  const fs::path out = options.out;
  fs::create_directories(out / "runs");
  for (const char* sub : {"", "runs", "thumbs", "animations", "sweeps", "launch"}) remove_dead_temporaries(out / sub);
  for (const auto& s : sweeps) {
    remove_dead_temporaries(out / "sweeps" / s.name);
    remove_dead_temporaries(out / "sweeps" / s.name / "parts");
  }
  Manifest manifest(out / "manifest.json", summary.notes);
  Progress progress(options.progress.value_or(::isatty(STDERR_FILENO) != 0), jobs);
  Stages st{options, plan, out, jobs, summary, manifest, progress, nullptr, ""};

  const std::vector<RunItem> runs = plan_runs(st, selected);
  std::map<std::string, std::string> run_hash;
  for (const auto& r : runs) run_hash[r.plan->run] = r.hash;
  const auto figures = plan_figures(plan, selected);
  summary.runs = static_cast<int>(runs.size());
  summary.figures = static_cast<int>(figures.size());
  summary.animations = options.animations ? summary.runs : 0;

  // The drawer is needed for the fingerprint (part of every figure's hash) even when nothing
  // is drawn; it costs one GL context.
  const std::unique_ptr<FigureDrawer> drawer = make_figure_drawer();
  st.drawer = drawer.get();
  summary.figures_available = drawer != nullptr;
  if (!drawer) summary.figures = 0;
  if (options.animations && !animations_available()) {
    throw InputError("", "animations", "this tres was built without the renderer; animations cannot be made");
  }
  st.fingerprint = drawer ? drawer->fingerprint() : std::string();
  progress.set_totals(static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const auto& r) { return r.stale; })),
                      0, 0);

  run_stage(st, runs);
  const auto t_sheets = Clock::now();
  if (drawer) {
    sheets_stage(st, figures, run_hash);
    sequences_stage(st, runs);
  }
  summary.sheets_s = seconds_since(t_sheets);
  const auto t_sweeps = Clock::now();
  const std::int64_t sweep_runs_done_now = sweeps_stage(st, sweeps);
  AppendixStudies studies = studies_stage(st, runs, sweep_runs_done_now);
  summary.sweeps_s = seconds_since(t_sweeps);
  const auto t_anim = Clock::now();
  if (options.animations) animations_stage(st, runs);
  summary.animations_s = seconds_since(t_anim);

  const auto t_html = Clock::now();
  const detail::PageInput page = page_stage(st, runs, figures, sweeps, std::move(studies));
  write_if_changed(out / "report.json", detail::report_json(page));
  write_if_changed(out / "index.html", detail::index_html(page));
  summary.html_s = seconds_since(t_html);
  progress.finish();
  summary.total_s = seconds_since(t_start);
  return summary;
}

}  // namespace tres::report
