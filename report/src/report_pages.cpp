// index.html (one static page: no network, no script) and report.json. Every string that comes
// from an input file (titles, meta, parts, sweep titles and variables) is escaped, so a scenario
// or a sweep file cannot inject markup.
#include "report_pages.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "tres/common/version.hpp"
#include "tres/sim/parameters.hpp"
#include "tres/sim/units.hpp"

namespace tres::report {

namespace detail {
namespace {

using Json = nlohmann::ordered_json;

const nlohmann::json& outcome_of(const nlohmann::json& summary) {
  static const nlohmann::json kEmpty = nlohmann::json::object();
  if (summary.is_object() && summary.contains("outcome") && summary["outcome"].is_object()) return summary["outcome"];
  return kEmpty;
}

std::optional<double> number(const nlohmann::json& j, const char* key) {
  if (j.is_object() && j.contains(key) && j[key].is_number()) return j[key].get<double>();
  return std::nullopt;
}
std::optional<bool> boolean(const nlohmann::json& j, const char* key) {
  if (j.is_object() && j.contains(key) && j[key].is_boolean()) return j[key].get<bool>();
  return std::nullopt;
}
std::string text(const nlohmann::json& j, const char* key) {
  if (j.is_object() && j.contains(key) && j[key].is_string()) return j[key].get<std::string>();
  return "";
}
Json copy(const nlohmann::json& j, const char* key) {
  if (j.is_object() && j.contains(key)) return Json::parse(j[key].dump());
  return nullptr;
}

std::string fixed(std::optional<double> v, int digits) {
  if (!v) return "&mdash;";
  return fmt::format("{:.{}f}", *v, digits);
}

/// The page's text for a run's clearance: "3.4 ft (fin)", "NOT clear: 0.0 ft (canopy)".
std::string clearance_cell(const nlohmann::json& o) {
  if (!boolean(o, "extracted").value_or(false)) return "&mdash; (not extracted)";
  const auto d = number(o, "clearance_ft");
  const std::string part = html_escape(text(o, "clearance_part"));
  const bool clear = boolean(o, "clear").value_or(false);
  if (!d) return clear ? "clear (never within the aircraft&#39;s box)" : "NOT clear";
  return fmt::format("{}{:.1f} ft{}", clear ? "" : "NOT clear: ", *d, part.empty() ? "" : fmt::format(" ({})", part));
}

const nlohmann::json& member(const nlohmann::json& j, const char* key) {
  static const nlohmann::json kNull;  // const: only something to refer to
  if (j.is_object() && j.contains(key)) return j[key];
  return kNull;
}

/// "8.2 ft (wing_left)": the miss distance after egress and its part (docs/model.md §10).
std::string miss_cell(const nlohmann::json& o) {
  const auto d = number(o, "miss_ft");
  if (!d) return "&mdash;";
  const std::string part = html_escape(text(o, "miss_part"));
  return fmt::format("{:.1f} ft{}", *d, part.empty() ? "" : fmt::format(" ({})", part));
}

/// "+31.0 ft": the capsule's lowest point above the fin tip as his CG passes aft of it.
std::string tail_cell(const nlohmann::json& o) {
  const auto d = number(o, "tail_clearance_ft");
  return d ? fmt::format("{:+.1f} ft", *d) : "&mdash;";
}

/// "+2.4 ft" or "-1.5 ft, inside": his CG's least signed distance to the aircraft's hull.
std::string envelope_cell(const nlohmann::json& o) {
  const auto d = number(o, "envelope_ft");
  if (!d) return "&mdash;";
  return fmt::format("{:+.1f} ft{}", *d, boolean(o, "inside_envelope").value_or(false) ? ", inside" : "");
}

/// "2.61 s (tailplane_left), late strike": the first re-entry into the grown box after the
/// exit, the part it came nearest to, flagged when that came within CLEAR_MARGIN; "none" when
/// the outcome says there was none, a dash when it does not say (a format-1 summary).
std::string recontact_cell(const nlohmann::json& o) {
  if (!o.is_object() || !o.contains("recontact")) return "&mdash;";
  const auto& r = o["recontact"];
  if (!r.is_object()) return "none";
  const std::string part = html_escape(text(r, "part"));
  std::string cell = fmt::format("{} s{}", fixed(number(r, "t_s"), 2), part.empty() ? "" : fmt::format(" ({})", part));
  if (boolean(r, "late_strike").value_or(false)) cell += ", <span class=\"differ\">late strike</span>";
  return cell;
}

bool has_reference(const PlannedRun& p) { return p.reference_outcome == "success" || p.reference_outcome == "failure"; }

std::string animation_path(const std::string& run, const char* file) {
  return fmt::format("animations/{}/{}", run, file);
}

const char* sampling_text(const std::string& sampling) {
  if (sampling == "grid") return "grid";
  if (sampling == "one_at_a_time") return "one factor at a time";
  if (sampling == "monte_carlo") return "Monte Carlo";
  if (sampling == "latin_hypercube") return "Latin hypercube";
  return "sample";
}

Json appendix_json(const std::vector<SweepPage>& sweeps) {
  Json list = Json::array();
  for (const auto& s : sweeps) {
    Json e;
    e["name"] = s.name;
    e["file"] = s.file;
    e["title"] = s.info.title;
    e["sampling"] = s.info.sampling;
    e["runs"] = s.finding.runs;
    e["successes"] = s.finding.successes;
    e["fingerprint"] = s.info.fingerprint;
    e["dir"] = s.dir();
    e["results"] = s.dir() + "/results.csv";
    e["figure"] = s.figure ? Json(s.figure_file()) : Json(nullptr);
    e["thumbnail"] = s.thumb ? Json("thumbs/" + s.figure_file()) : Json(nullptr);
    e["finding"] = s.finding.text;
    e["numbers"] = s.finding.numbers;
    list.push_back(std::move(e));
  }
  Json j;
  j["sweeps"] = std::move(list);
  // The tornado charts (one-at-a-time sweeps): per chart the base run's outputs and per factor
  // its name, low and high values and the outputs at each (the finding's numbers).
  Json sensitivity = Json::array();
  for (const auto& s : sweeps) {
    if (s.info.sampling != "one_at_a_time" || s.finding.numbers.value("kind", "") != "sensitivity") continue;
    sensitivity.push_back({{"name", s.name},
                           {"title", s.info.title},
                           {"figure", s.figure ? Json(s.figure_file()) : Json(nullptr)},
                           {"base", s.finding.numbers["base"]},
                           {"factors", s.finding.numbers["factors"]}});
  }
  j["sensitivity"] = std::move(sensitivity);
  return j;
}

/// The launch-instant study's figures, for report.json's appendix.
Json launch_figures_json(const std::vector<LaunchFigurePage>& figures) {
  Json list = Json::array();
  for (const auto& f : figures) {
    list.push_back({{"conditions_figure", f.conditions_figure},
                    {"title", f.title},
                    {"runs", f.runs},
                    {"figure", f.exists ? Json(f.file) : Json(nullptr)},
                    {"thumbnail", f.thumb ? Json("thumbs/" + f.file) : Json(nullptr)}});
  }
  return list;
}

/// The run table's launch-instant cell: "0.25 (0.12-0.45), 3.1 / 5.2 ft".
std::string launch_cell(const RunPage& r) {
  if (!r.launch || r.launch->points.empty()) return "&mdash;";
  const LaunchStudy& l = *r.launch;
  const Interval ci = l.interval_95();
  const auto p = static_cast<double>(l.successes()) / static_cast<double>(l.points.size());
  std::string miss = "no miss";
  if (const auto lo = l.miss_min_ft(), med = l.miss_median_ft(); lo && med)
    miss = fmt::format("{:.1f} / {:.1f} ft", *lo, *med);
  return fmt::format("{}/{}, {:.2f}<br>({:.2f}&ndash;{:.2f})<br>{}", l.successes(), l.points.size(), p, ci.lo, ci.hi,
                     miss);
}

/// The appendix's section on the report's three claims: each with its verdict and sentence.
std::string claims_html(const std::optional<std::vector<claims::ClaimResult>>& list) {
  std::string h = "<h2 id=\"claims\">Appendix: the report&#39;s claims, tested</h2>\n";
  h +=
      "<p>The report states three relationships it inferred from physical reasoning, not from its simulations. Each is "
      "tested here by simulation; the verdict is &ldquo;holds&rdquo; when the stated direction holds at every step of "
      "the "
      "range, &ldquo;holds only where&rdquo; (naming the part) when it holds on part of it, else &ldquo;does not "
      "hold&rdquo; (docs/claims.md).</p>\n";
  if (!list) return h + "<p>Not tested: the conditions folder lacks condition 1, 8 or 9.</p>\n";
  h += "<ol id=\"claims-list\">\n";
  for (const auto& c : *list) {
    h += fmt::format("<li><strong>{}</strong><br><span class=\"{}\">{}</span>: {}</li>\n", html_escape(c.claim),
                     c.verdict == claims::Verdict::holds ? "agree" : "differ", claims::to_string(c.verdict),
                     html_escape(c.sentence));
  }
  return h + "</ol>\n";
}

/// The appendix's section on the launch instant: what was done, and the figures.
std::string launch_html(const PageInput& in) {
  std::string h = "<h2 id=\"launch\">Appendix: the launch instant</h2>\n";
  h += fmt::format(
      "<p>Each run above starts its manoeuvre at one invented instant. Here every run is judged again with the "
      "ejection entered at {} instants spread evenly over the first period P of its condition&#39;s rotation "
      "(T0 = k&middot;P/{}, k = 0 to {}; P = 1 s for a non-rotating condition; k = 0 is the run above). The run "
      "table gives the successes, P(success) with its 95 % Wilson score interval, and the least and median miss "
      "distance over the instants. Each figure shows, for the rotating conditions of one flight-condition "
      "figure, the miss distance (or the clearance when struck) against the instant, successful instants "
      "shaded.</p>\n",
      kLaunchInstants, kLaunchInstants, kLaunchInstants - 1);
  h += "<div class=\"figs\">\n";
  for (const auto& f : in.launch_figures) {
    if (!f.exists) continue;
    h += fmt::format(
        "<figure id=\"{0}\"><a href=\"{1}\"><img src=\"{2}\" width=\"212\" alt=\"{3}\"></a>"
        "<figcaption>{3}</figcaption></figure>\n",
        html_escape(f.file.substr(0, f.file.size() - 4)), html_escape(f.file),
        html_escape(f.thumb ? "thumbs/" + f.file : f.file), html_escape(f.title));
  }
  return h + "</div>\n";
}

std::string appendix_html(const std::vector<SweepPage>& sweeps) {
  std::string h = "<h2 id=\"appendix\">Appendix: envelope sweeps</h2>\n";
  h += "<p>Each sweep runs one base scenario many times with some of its values varied, and judges every run as above "
       "(extracted, then clear of the aircraft). The base scenarios are representative reconstructions, not the test "
       "data. "
       "The report&#39;s claims they are set against: success while roll and pitch rates stay below about 100&deg;/s, "
       "and "
       "about 15&deg; of launcher tilt suffices up to 340 kt for a non-rotating aircraft. Each sentence below is "
       "computed "
       "from the sweep&#39;s results.</p>\n";
  if (sweeps.empty()) h += "<p>No sweeps.</p>\n";
  for (const auto& s : sweeps) {
    const std::string title = html_escape(s.info.title.empty() ? s.name : s.info.title);
    h += fmt::format("<figure class=\"sweep\" id=\"sweep-{}\">", html_escape(s.name));
    if (s.figure) {
      h += fmt::format("<a href=\"{0}\"><img src=\"{1}\" width=\"425\" alt=\"Sweep: {2}\"></a>",
                       html_escape(s.figure_file()),
                       html_escape(s.thumb ? "thumbs/" + s.figure_file() : s.figure_file()), title);
    }
    h += fmt::format(
        "<figcaption><p><strong>{}</strong><br>{} runs ({}), {} successful; {}, <a "
        "href=\"{}/results.csv\">results.csv</a>{}"
        "</p>\n<p>{}</p></figcaption></figure>\n",
        title, s.finding.runs, sampling_text(s.info.sampling), s.finding.successes, html_escape(s.file),
        html_escape(s.dir()), s.figure ? "" : "; no figure (built without the renderer)", html_escape(s.finding.text));
  }
  return h;
}

}  // namespace

std::string our_outcome(const nlohmann::json& summary) {
  const auto success = boolean(outcome_of(summary), "success");
  if (!success) return "";
  return *success ? "success" : "failure";
}

int successes(const std::vector<RunPage>& runs) {
  return static_cast<int>(
      std::count_if(runs.begin(), runs.end(), [](const RunPage& r) { return our_outcome(r.summary) == "success"; }));
}

namespace {

/// `ours(run)`: "success", "failure" or "" (not compared).
template <class Ours>
Confusion confusion_of(const std::vector<RunPage>& runs, Ours&& ours_of) {
  Confusion c;
  for (const auto& r : runs) {
    const std::string ours = ours_of(r);
    if (ours.empty() || !has_reference(*r.plan)) {
      ++c.not_compared;
      continue;
    }
    const bool ours_ok = ours == "success", report_ok = r.plan->reference_outcome == "success";
    if (ours_ok && report_ok)
      ++c.both_success;
    else if (!ours_ok && !report_ok)
      ++c.both_failure;
    else if (ours_ok)
      ++c.ours_success_report_failure;
    else
      ++c.ours_failure_report_success;
  }
  return c;
}

Json confusion_json(const Confusion& m) {
  return {{"both_success", m.both_success},
          {"both_failure", m.both_failure},
          {"ours_success_report_failure", m.ours_success_report_failure},
          {"ours_failure_report_success", m.ours_failure_report_success}};
}

}  // namespace

Confusion confusion(const std::vector<RunPage>& runs) {
  return confusion_of(runs, [](const RunPage& r) { return our_outcome(r.summary); });
}

Confusion launch_confusion(const std::vector<RunPage>& runs) {
  return confusion_of(runs, [](const RunPage& r) -> std::string {
    if (!r.launch || r.launch->points.empty()) return "";
    return r.launch->majority_success() ? "success" : "failure";
  });
}

std::string report_json(const PageInput& in) {
  Json j;
  j["format_version"] = 1;
  j["tres_version"] = std::string(version());
  j["stack_fingerprint"] = in.fingerprint.empty() ? Json(nullptr) : Json(in.fingerprint);
  j["reconstruction_note"] = in.plan->reconstruction_note;
  Json runs = Json::array();
  for (const auto& r : in.runs) {
    const auto& o = outcome_of(r.summary);
    const std::string ours = our_outcome(r.summary);
    Json e;
    e["run"] = r.plan->run;
    e["condition"] = r.plan->condition;
    e["description"] = r.plan->description;
    e["THARV_deg"] = r.plan->THARV_deg;
    e["figure"] = r.plan->figure;
    e["conditions_figure"] = r.plan->conditions_figure ? Json(*r.plan->conditions_figure) : Json(nullptr);
    e["dir"] = "runs/" + r.plan->run;
    e["scenario_hash"] = copy(r.summary, "scenario_hash");
    e["title"] = copy(r.summary, "title");
    e["end_reason"] = copy(r.summary, "end_reason");
    e["reference_outcome"] = r.plan->reference_outcome;
    e["outcome"] = ours.empty() ? Json(nullptr) : Json(ours);
    e["agrees"] = ours.empty() || !has_reference(*r.plan) ? Json(nullptr) : Json(ours == r.plan->reference_outcome);
    // The outcome's keys as summary.json has them (docs/model.md §10); null where a summary lacks one.
    for (const char* key : {"extracted",
                            "clear",
                            "success",
                            "emergence_s",
                            "rail_travel_ft",
                            "clearance_ft",
                            "clearance_part",
                            "clearance_t_s",
                            "egress_s",
                            "miss_ft",
                            "miss_t_s",
                            "miss_part",
                            "tail_clearance_ft",
                            "envelope_ft",
                            "inside_envelope",
                            "recontact",
                            "rocket_clearance_ft",
                            "line_clearance_ft",
                            "line_fouled",
                            "snatch",
                            "tow",
                            "peak_gees",
                            "peak_gees_t_s",
                            "dri",
                            "dri_above_18",
                            "misalignment",
                            "text"}) {
      e[key] = copy(o, key);
    }
    e["animation"] = r.animation ? Json(animation_path(r.plan->run, "animation.mp4")) : Json(nullptr);
    e["poster"] = r.poster ? Json(animation_path(r.plan->run, "poster.png")) : Json(nullptr);
    e["sequence"] = r.sequence ? Json("runs/" + r.plan->run + "/sequence.png") : Json(nullptr);
    if (in.appendix) e["launch_instants"] = r.launch ? launch_instants_json(*r.launch) : Json(nullptr);
    runs.push_back(std::move(e));
  }
  const Confusion matrix = confusion(in.runs);
  Json counts;
  counts["runs"] = in.runs.size();
  counts["successes"] = successes(in.runs);
  counts["agreements"] = matrix.agreements();
  counts["confusion"] = confusion_json(matrix);
  counts["not_compared"] = matrix.not_compared;  // no stated outcome, or not judged
  if (in.appendix) {
    // "Success at the majority of the launch instants" against the report's outcomes.
    const Confusion launch = launch_confusion(in.runs);
    counts["confusion_majority_of_instants"] = confusion_json(launch);
    counts["confusion_majority_of_instants"]["not_compared"] = launch.not_compared;
  }
  j["counts"] = std::move(counts);
  j["runs"] = std::move(runs);
  Json figures = Json::array();
  if (in.fig01) figures.push_back({{"figure", 1}, {"file", "fig-01.png"}, {"kind", "sequence still"}, {"runs", {"1"}}});
  for (const auto& f : in.figures) {
    Json e;
    e["figure"] = f.figure.figure;
    e["file"] = f.exists ? Json(f.figure.file_name()) : Json(nullptr);
    e["kind"] = f.figure.conditions_sheet ? "flight conditions" : "result sheet";
    e["runs"] = f.figure.runs;
    if (f.figure.conditions_sheet) {
      for (const auto& c : in.plan->conditions_figures) {
        if (c.figure == f.figure.figure) e["conditions"] = c.conditions;
      }
    }
    figures.push_back(std::move(e));
  }
  j["figures"] = std::move(figures);
  if (in.appendix) {
    j["appendix"] = appendix_json(in.sweeps);
    j["appendix"]["launch_instants"] = {{"instants_per_run", kLaunchInstants},
                                        {"figures", launch_figures_json(in.launch_figures)}};
    j["appendix"]["claims"] = in.claims ? claims::to_json(*in.claims) : Json(nullptr);
  }
  return j.dump(2) + "\n";
}

/// The gallery's order: failures first, by clearance ascending (the deepest strike first),
/// then successes by miss distance ascending (the closest call first); unjudged runs last.
std::vector<const RunPage*> gallery_order(const PageInput& in) {
  std::vector<const RunPage*> order;
  for (const auto& r : in.runs) order.push_back(&r);
  const auto key = [](const RunPage* r) {
    const auto& o = outcome_of(r->summary);
    const std::string ours = our_outcome(r->summary);
    const int group = ours == "failure" ? 0 : ours == "success" ? 1 : 2;
    const double v =
        number(o, group == 0 ? "clearance_ft" : "miss_ft").value_or(std::numeric_limits<double>::infinity());
    return std::pair{group, v};
  };
  std::stable_sort(order.begin(), order.end(), [&](const RunPage* a, const RunPage* b) { return key(a) < key(b); });
  return order;
}

/// Every run's animation, embedded without script: controls, nothing loaded until played,
/// the poster the frame that decided the run.
std::string gallery_html(const PageInput& in) {
  bool any = false;
  for (const auto& r : in.runs) any = any || r.animation;
  if (!any) return "";
  std::string h =
      "<h2 id=\"gallery\">Animations</h2>\n<p>Failures first, by clearance (the deepest strike first), then "
      "successes by miss distance (the closest call first). Each video runs at 4&times; slow motion to the box "
      "exit and 0.5 s beyond, 16&times; around the strike or nearest approach (held 1 s), then 1&times;.</p>\n"
      "<div class=\"gallery\">\n";
  for (const RunPage* r : gallery_order(in)) {
    if (!r->animation) continue;
    const auto& o = outcome_of(r->summary);
    const std::string run = html_escape(r->plan->run);
    const std::string poster =
        r->poster ? fmt::format(" poster=\"{}\"", animation_path(r->plan->run, "poster.png")) : "";
    h += fmt::format(
        "<figure id=\"video-{0}\"><video controls preload=\"none\" width=\"480\" height=\"270\"{1}>"
        "<source src=\"{2}\" type=\"video/mp4\"></video><figcaption>Run {0}: {3}</figcaption></figure>\n",
        run, poster, animation_path(r->plan->run, "animation.mp4"), html_escape(text(o, "text")));
  }
  return h + "</div>\n";
}

namespace {

/// The run counts and the confusion matrices against the report's stated outcomes, and the appendix's link.
std::string counts_html(const PageInput& in) {
  std::string h;
  auto add = [&h](std::string_view s) { h += s; };
  const int n_success = successes(in.runs);
  const Confusion matrix = confusion(in.runs);
  const auto count = [](std::size_t n, const char* one, const char* many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
  };
  const auto runs_of = [&count](int n) { return count(static_cast<std::size_t>(n), "run", "runs"); };
  add(fmt::format(
      "<p>{}: {} (extracted and clear). Our outcomes against the report&#39;s stated outcomes (the "
      "conditions were not tuned to match them):</p>\n",
      count(in.runs.size(), "run", "runs"), count(static_cast<std::size_t>(n_success), "success", "successes")));
  add(fmt::format(
      "<table id=\"confusion\">\n<thead><tr><th></th><th>report: success</th><th>report: failure</th></tr></thead>\n"
      "<tbody>\n<tr><th>ours: success</th><td class=\"num\" id=\"both-success\">{}</td>"
      "<td class=\"num\" id=\"ours-success-report-failure\">{}</td></tr>\n"
      "<tr><th>ours: failure</th><td class=\"num\" id=\"ours-failure-report-success\">{}</td>"
      "<td class=\"num\" id=\"both-failure\">{}</td></tr>\n</tbody>\n</table>\n",
      matrix.both_success, matrix.ours_success_report_failure, matrix.ours_failure_report_success,
      matrix.both_failure));
  std::string agreement_text = fmt::format(
      "<p id=\"agreement\">On the diagonal, {} of {} agree; answering &ldquo;success&rdquo; for every "
      "run would agree on {}.",
      matrix.agreements(), runs_of(matrix.compared()), matrix.report_successes());
  if (matrix.not_compared > 0) {
    agreement_text +=
        fmt::format(" Not counted: {} without the report&#39;s outcome or ours.", runs_of(matrix.not_compared));
  }
  add(agreement_text + "</p>\n");
  if (in.appendix) {
    const Confusion launch = launch_confusion(in.runs);
    add(
        fmt::format("<p>The same for success at the majority of the {} launch instants of each run (at least {}; <a "
                    "href=\"#launch\">the launch instant</a>):</p>\n",
                    kLaunchInstants, kLaunchInstants / 2 + 1));
    add(fmt::format(
        "<table id=\"confusion-launch\">\n<thead><tr><th></th><th>report: success</th><th>report: failure</th></tr>"
        "</thead>\n<tbody>\n<tr><th>ours: success at most instants</th><td class=\"num\">{}</td><td class=\"num\">{}"
        "</td></tr>\n<tr><th>ours: failure at most instants</th><td class=\"num\">{}</td><td class=\"num\">{}</td>"
        "</tr>\n</tbody>\n</table>\n<p id=\"agreement-launch\">On the diagonal, {} of {} agree.</p>\n",
        launch.both_success, launch.ours_success_report_failure, launch.ours_failure_report_success,
        launch.both_failure, launch.agreements(), runs_of(launch.compared())));
  }
  if (in.appendix) {
    std::int64_t sweep_runs = 0;
    for (const auto& sw : in.sweeps) sweep_runs += sw.finding.runs;
    add(fmt::format(
        "<p>Appendix: <a href=\"#launch\">the launch instant</a> (every run at {} instants), <a "
        "href=\"#claims\">the report&#39;s claims, tested</a>, and <a href=\"#appendix\">envelope sweeps</a>: {} "
        "sweeps, {} runs, set against the report&#39;s claims on rotation rates and launcher tilt.</p>\n",
        kLaunchInstants, in.sweeps.size(), sweep_runs));
  }
  return h;
}

/// The run table and what its columns mean.
std::string runs_html(const PageInput& in) {
  std::string h;
  auto add = [&h](std::string_view s) { h += s; };
  add("<h2>Runs</h2>\n<table id=\"runs\">\n<thead><tr><th>run</th><th>condition: what it represents</th>"
      "<th>THARV</th><th>extracted</th><th>clearance (strike test)</th><th>miss (part)</th><th>tail clearance</th>"
      "<th>envelope</th><th>snatch g</th><th>pull g</th><th>recontact</th><th>DRI</th><th>our outcome</th>"
      "<th>report&#39;s outcome</th><th>agreement</th>");
  if (in.appendix) add("<th>launch instants</th>");
  add("<th>figures</th><th>animation</th></tr></thead>\n<tbody>\n");
  for (const auto& r : in.runs) {
    const auto& p = *r.plan;
    const auto& o = outcome_of(r.summary);
    const std::string ours = our_outcome(r.summary);
    std::string agreement = "&mdash;";
    if (!ours.empty() && has_reference(p)) {
      agreement = ours == p.reference_outcome ? "<span class=\"agree\">&#10003; agrees</span>"
                                              : "<span class=\"differ\">&#10007; differs</span>";
    }
    std::string extracted = "&mdash;";
    if (const auto e = boolean(o, "extracted")) {
      extracted = *e ? fmt::format("yes, {} s", fixed(number(o, "emergence_s"), 2)) : "no";
    }
    std::string figs;
    for (const auto& f : in.figures) {
      const bool mine = f.figure.conditions_sheet ? (p.conditions_figure && *p.conditions_figure == f.figure.figure)
                                                  : f.figure.figure == p.figure;
      if (mine && f.exists) {
        figs += fmt::format("{}<a href=\"{}\">Fig. {}</a>", figs.empty() ? "" : ", ", f.figure.file_name(),
                            f.figure.figure);
      }
    }
    if (r.sequence)
      figs +=
          fmt::format("{}<a href=\"runs/{}/sequence.png\">sequence</a>", figs.empty() ? "" : ", ", html_escape(p.run));
    if (figs.empty()) figs = "&mdash;";
    std::string anim = "&mdash;";
    if (r.animation) anim = fmt::format("<a href=\"#video-{0}\">video</a>", html_escape(p.run));
    add(fmt::format(
        "<tr id=\"run-{0}\"><td>{0}</td><td>{1}: {2}</td><td class=\"num\">{3:g}&deg;</td><td class=\"nw\">{4}</td>"
        "<td>{5}</td><td class=\"nw\">{6}</td><td class=\"num\">{7}</td><td class=\"num\">{8}</td>"
        "<td class=\"num\">{9}</td><td class=\"num\">{10}</td><td>{11}</td><td class=\"num\">{12}</td>"
        "<td>{13}</td><td>{14}</td><td>{15}</td>{18}<td>{16}</td><td>{17}</td></tr>\n",
        html_escape(p.run), html_escape(p.condition), html_escape(p.description), p.THARV_deg, extracted,
        clearance_cell(o), miss_cell(o), tail_cell(o), envelope_cell(o),
        fixed(number(member(o, "snatch"), "peak_g"), 1), fixed(number(member(o, "tow"), "mean_gmm2_g"), 1),
        recontact_cell(o), fixed(number(o, "dri"), 1), ours.empty() ? "not judged" : ours,
        html_escape(p.reference_outcome), agreement, figs, anim,
        in.appendix ? "<td class=\"num\">" + launch_cell(r) + "</td>" : std::string()));
  }
  add("</tbody>\n</table>\n");
  add("<p>Clearance (the strike test, which decides the outcome): the least distance between the crewman and the "
      "aircraft "
      "from emergence until he leaves the aircraft&#39;s box, with the part it came nearest to. Miss: the least "
      "distance to "
      "the fin, tailplanes, wings and propeller disc once he is out of the cockpit, the figure that ranks successes. "
      "Tail "
      "clearance: his lowest point above the fin tip as he passes aft of it. Envelope: his centre of gravity&#39;s "
      "least "
      "distance to the aircraft&#39;s convex hull, &ldquo;inside&rdquo; when his path dips into it (information only). "
      "Snatch g: the peak GEES as the towline comes taut; pull g: the mean GMM2 of the rocket&#39;s steady pull. "
      "Recontact: a re-entry into the aircraft&#39;s box after he left it, with the part it came nearest to, flagged "
      "as a "
      "late strike when it touched. DRI: the dynamic response index. THARV 77&deg; is the rocket 13&deg; ahead of "
      "vertical, 63&deg; is 27&deg; ahead.</p>\n");
  if (in.appendix) {
    add(fmt::format(
        "<p>Launch instants: the run judged again at {} ejection instants over its manoeuvre&#39;s period (<a "
        "href=\"#launch\">below</a>): the successes, P(success) with its 95 % Wilson interval, and the least and "
        "median miss distance over the instants.</p>\n",
        kLaunchInstants));
  }

  return h;
}

/// The figures' thumbnails, Fig. 1 first.
std::string figures_html(const PageInput& in) {
  std::string h;
  auto add = [&h](std::string_view s) { h += s; };
  add("<h2>Figures</h2>\n<div class=\"figs\">\n");
  if (in.fig01) {
    add(fmt::format(
        "<figure id=\"fig-01\"><a href=\"fig-01.png\"><img src=\"{}\" width=\"212\" height=\"119\" alt=\"Fig. 1\"></a>"
        "<figcaption>Fig. 1 The escape sequence of run 1, every 0.1 s (representative reconstruction)"
        "</figcaption></figure>\n",
        in.fig01_thumb ? "thumbs/fig-01.png" : "fig-01.png"));
  }
  for (const auto& f : in.figures) {
    if (!f.exists) continue;
    std::string what;
    if (f.figure.conditions_sheet) {
      what = "Flight conditions";
      for (const auto& c : in.plan->conditions_figures) {
        if (c.figure != f.figure.figure) continue;
        std::string list;
        for (const auto& cond : c.conditions) list += (list.empty() ? " " : ", ") + html_escape(cond);
        what += list;
      }
    } else {
      const PlannedRun* p = in.plan->find(f.figure.runs.front());
      what = fmt::format("Simulation results, condition {}", p != nullptr ? html_escape(p->run) : std::string());
    }
    const std::string src = f.thumb ? "thumbs/" + f.figure.file_name() : f.figure.file_name();
    add(
        fmt::format("<figure><a href=\"{0}\"><img src=\"{1}\" width=\"212\" height=\"275\" alt=\"Fig. {2}\"></a>"
                    "<figcaption>Fig. {2} {3} (representative reconstruction)</figcaption></figure>\n",
                    f.figure.file_name(), src, f.figure.figure, what));
  }
  add("</div>\n");

  return h;
}

/// The parameter table and the model's [choice] list.
std::string parameters_html() {
  std::string h;
  auto add = [&h](std::string_view s) { h += s; };
  add("<h2>Parameters</h2>\n<table id=\"parameters\">\n<thead><tr><th>name</th><th>default</th><th>unit</th>"
      "<th>meaning</th><th>[choice]</th></tr></thead>\n<tbody>\n");
  const sim::Parameters defaults;
  std::vector<const sim::ParameterInfo*> choices;
  for (const auto& info : sim::parameter_table()) {
    const double v = defaults.*(info.field) / sim::bare_scale(info.unit);
    add(fmt::format("<tr><td>{}</td><td class=\"num\">{:g}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                    html_escape(info.name), v, html_escape(info.unit.bare_unit), html_escape(info.meaning),
                    info.choice ? "[choice]" : ""));
    if (info.choice) choices.push_back(&info);
  }
  add("<tr><td>ignition</td><td>deploy</td><td></td><td>deploy (at deployment + TDB) or timer (at "
      "TRF)</td><td></td></tr>\n"
      "<tr><td>TRF</td><td>&mdash;</td><td>s</td><td>timer ignition time, with ignition: timer</td><td></td></tr>\n");
  add("</tbody>\n</table>\n");
  add("<h2>The model&#39;s choices</h2>\n<p>Where the report is silent the model makes a choice, exposed as a "
      "parameter with a default (marked [choice] in the model document):</p>\n<ul id=\"choices\">\n");
  for (const auto* c : choices) {
    add(fmt::format("<li><strong>{}</strong> = {:g} {}: {}</li>\n", html_escape(c->name),
                    defaults.*(c->field) / sim::bare_scale(c->unit), html_escape(c->unit.bare_unit),
                    html_escape(c->meaning)));
  }
  add("</ul>\n");
  return h;
}

}  // namespace

std::string index_html(const PageInput& in) {
  std::string h;
  auto add = [&h](std::string_view s) { h += s; };
  add("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
  add("<title>tres report: Three-Dimensional Tractor Rocket Ejection Studies</title>\n");
  add("<style>\n"
      "body{font-family:sans-serif;margin:2em auto;max-width:100em;padding:0 1em;color:#222;line-height:1.4}\n"
      "table{border-collapse:collapse;margin:1em 0;font-size:0.9em}\n"
      "th,td{border:1px solid #bbb;padding:0.25em 0.5em;text-align:left;vertical-align:top}\n"
      "th{background:#eef1f5}\n"
      "td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}td.nw{white-space:nowrap}\n"
      ".agree{color:#176b27;font-weight:bold}.differ{color:#b3261e;font-weight:bold}\n"
      ".note{background:#fff6d6;border:1px solid #e0c860;padding:0.6em 0.9em}\n"
      ".figs{display:flex;flex-wrap:wrap;gap:1em}\n"
      ".figs figure{margin:0;width:214px;font-size:0.8em}\n"
      ".figs img{border:1px solid #ccc}\n"
      ".gallery{display:flex;flex-wrap:wrap;gap:1em}.gallery figure{margin:0;width:480px;font-size:0.8em}\n"
      ".sweep{display:flex;gap:1.2em;align-items:flex-start;margin:1.2em 0}.sweep img{border:1px solid #ccc}\n"
      ".sweep figcaption{max-width:44em}.sweep figcaption p{margin:0 0 0.6em}\n"
      "footer{margin-top:2em;font-size:0.8em;color:#555;word-break:break-all}\n"
      "</style>\n</head>\n<body>\n");
  add("<h1>Three-Dimensional Tractor Rocket Ejection Studies, regenerated by tres</h1>\n");
  add(
      fmt::format("<p class=\"note\" id=\"reconstruction\"><strong>The flight conditions are representative "
                  "reconstructions, not the test data.</strong> {}</p>\n",
                  html_escape(in.plan->reconstruction_note)));

  add(counts_html(in));
  add(runs_html(in));
  add(gallery_html(in));
  add(figures_html(in));
  add(parameters_html());
  if (in.appendix) {
    add(launch_html(in));
    add(claims_html(in.claims));
    add(appendix_html(in.sweeps));
  }
  add(fmt::format("<footer>tres {} &middot; run-directory format {} &middot; stack fingerprint: {}</footer>\n",
                  html_escape(version()), format_version(),
                  in.fingerprint.empty() ? "none (built without the renderer)" : html_escape(in.fingerprint)));
  add("</body>\n</html>\n");
  return h;
}

}  // namespace detail
}  // namespace tres::report
