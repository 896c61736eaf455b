// The three forms of a comparison's result: report.json, index.html and the terminal summary.
#include <fmt/format.h>

#include "tres/common/version.hpp"
#include "tres/compare/compare.hpp"

using nlohmann::json;

namespace tres::compare {
namespace {

std::string mark(Status s) {
  switch (s) {
    case Status::kChanged:
      return "CHANGED";
    case Status::kAdded:
      return "ADDED";
    case Status::kRemoved:
      return "REMOVED";
    case Status::kWithinLimits:
      return "within";
    case Status::kSkipped:
      return "skipped";
    case Status::kSame:
      return "same";
  }
  return "?";
}

std::string totals(const CompareResult& r) {
  return fmt::format("{} files: {} same, {} changed, {} within limits, {} added, {} removed, {} skipped",
                     r.files.size(), r.count(Status::kSame), r.count(Status::kChanged), r.count(Status::kWithinLimits),
                     r.count(Status::kAdded), r.count(Status::kRemoved), r.count(Status::kSkipped));
}

constexpr const char* kStyle = R"(body{font-family:sans-serif;margin:1.5em;color:#222}
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;font-size:90%}
.changed,.added,.removed{color:#b00;font-weight:bold}.within_limits{color:#a60}.same{color:#080}.skipped{color:#666}
.fig{display:flex;gap:8px;flex-wrap:wrap}.fig figure{margin:0;flex:1 1 30%;min-width:250px}
.fig img{width:100%;border:1px solid #999;image-rendering:pixelated}code{background:#f4f4f4;padding:0 3px}
section{border-top:2px solid #ddd;margin-top:1.5em;padding-top:.5em}pre{background:#f8f8f8;padding:6px;overflow:auto}
)";

}  // namespace

json report_json(const CompareResult& r) {
  json files = json::array();
  for (const auto& f : r.files) {
    json j = {
        {"path", f.path}, {"type", f.type}, {"status", to_string(f.status)}, {"level", f.level}, {"reason", f.reason}};
    if (!f.details.is_null()) j["details"] = f.details;
    if (!f.base_image.empty()) j["images"] = {{"base", f.base_image}, {"new", f.new_image}, {"diff", f.diff_image}};
    files.push_back(std::move(j));
  }
  return {{"format_version", 1},
          {"tres_version", std::string(version())},
          {"base", r.base.string()},
          {"new", r.next.string()},
          {"verdict", r.has_changes() ? "changed" : "unchanged"},
          {"counts",
           {{"files", r.files.size()},
            {"same", r.count(Status::kSame)},
            {"changed", r.count(Status::kChanged)},
            {"within_limits", r.count(Status::kWithinLimits)},
            {"added", r.count(Status::kAdded)},
            {"removed", r.count(Status::kRemoved)},
            {"skipped", r.count(Status::kSkipped)}}},
          {"perceptual_fallbacks", r.perceptual_fallbacks},
          {"files", files}};
}

std::string report_html(const CompareResult& r) {
  const auto e = [](std::string_view s) { return html_escape(s); };
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>tres compare</title>\n<style>";
  h += kStyle;
  h += "</style></head><body>\n";
  h += fmt::format("<h1>tres compare: <span class=\"{}\">{}</span></h1>\n", r.has_changes() ? "changed" : "same",
                   r.has_changes() ? "changes found" : "no change beyond limits");
  h += fmt::format("<p>Base <code>{}</code>, new <code>{}</code>. {}.</p>\n", e(r.base.string()), e(r.next.string()),
                   e(totals(r)));
  if (r.perceptual_fallbacks > 0) {
    h += fmt::format(
        "<p class=\"within_limits\">{} figures were compared at the perceptual level because their stack "
        "fingerprints differ (another Mesa, FreeType or font): pixels may differ without a change.</p>\n",
        r.perceptual_fallbacks);
  }
  h += "<table><tr><th>file</th><th>status</th><th>level</th><th>what</th></tr>\n";
  int n = 0;
  for (const auto& f : r.files) {
    if (f.status == Status::kSame) continue;
    ++n;
    const std::string anchor =
        f.base_image.empty() && f.details.is_null() ? e(f.path) : fmt::format("<a href=\"#f{}\">{}</a>", n, e(f.path));
    h += fmt::format("<tr><td>{}</td><td class=\"{}\">{}</td><td>{}</td><td>{}</td></tr>\n", anchor,
                     to_string(f.status), to_string(f.status), e(f.level), e(f.reason));
  }
  h += "</table>\n";
  if (n == 0) h += "<p>Every file is the same.</p>\n";
  n = 0;
  for (const auto& f : r.files) {
    if (f.status == Status::kSame) continue;
    ++n;
    if (f.base_image.empty() && f.details.is_null()) continue;
    h += fmt::format("<section id=\"f{}\"><h2>{} <span class=\"{}\">{}</span></h2>\n<p>{}</p>\n", n, e(f.path),
                     to_string(f.status), to_string(f.status), e(f.reason));
    if (!f.base_image.empty()) {
      h += "<div class=\"fig\">";
      h += fmt::format(
          "<figure><figcaption>base</figcaption><a href=\"{0}\"><img src=\"{0}\" alt=\"base\"></a></figure>",
          e(f.base_image));
      h += fmt::format("<figure><figcaption>new</figcaption><a href=\"{0}\"><img src=\"{0}\" alt=\"new\"></a></figure>",
                       e(f.new_image));
      if (!f.diff_image.empty()) {
        h += fmt::format(
            "<figure><figcaption>diff (red: differing pixels; orange box: largest cluster)</figcaption>"
            "<a href=\"{0}\"><img src=\"{0}\" alt=\"diff\"></a></figure>",
            e(f.diff_image));
      }
      h += "</div>\n";
    }
    if (f.type == "csv" && f.details.contains("columns")) {
      h +=
          "<table><tr><th>column</th><th>largest |new &minus; base|</th><th>base</th><th>new</th><th>T</th><th>row</th>"
          "<th>rows beyond</th><th>tolerance abs, rel</th></tr>\n";
      for (const auto& c : f.details["columns"]) {
        h += fmt::format(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"{}\">{}</td><td>{}, "
            "{}</td></tr>\n",
            e(c["column"].get<std::string>()), e(c["max_abs_diff"].dump()), e(c["base"].dump()), e(c["new"].dump()),
            e(c["t"].dump()), c["row"].dump(), c["rows_beyond"].get<std::int64_t>() > 0 ? "changed" : "within_limits",
            c["rows_beyond"].dump(), c["abs_tolerance"].dump(), c["rel_tolerance"].dump());
      }
      h += "</table>\n";
    } else if (f.type == "json" && f.details.contains("differences")) {
      h += "<table><tr><th>path</th><th>what</th><th>base</th><th>new</th><th>beyond tolerance</th></tr>\n";
      for (const auto& x : f.details["differences"]) {
        h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                         e(x["path"].get<std::string>()), e(x["what"].get<std::string>()),
                         e(x["base"].get<std::string>()), e(x["new"].get<std::string>()),
                         x["beyond_tolerance"].get<bool>() ? "yes" : "no");
      }
      h += "</table>\n";
    }
    if (!f.details.is_null())
      h += "<details><summary>measured</summary><pre>" + e(f.details.dump(2)) + "</pre></details>\n";
    h += "</section>\n";
  }
  h += "</body></html>\n";
  return h;
}

std::string summary_text(const CompareResult& r, const std::string& diff_dir) {
  std::string s;
  for (const auto& f : r.files) {
    if (f.status == Status::kSame) continue;
    s += fmt::format("  {:<8} {}  {}{}\n", mark(f.status), f.path, f.level.empty() ? "" : f.level + ": ", f.reason);
  }
  if (r.perceptual_fallbacks > 0) {
    s += fmt::format("note: {} figures compared at the perceptual level: their stack fingerprints differ\n",
                     r.perceptual_fallbacks);
  }
  s += fmt::format("tres compare: {}: {}\n", r.has_changes() ? "CHANGES" : "no change beyond limits", totals(r));
  if (!diff_dir.empty()) s += fmt::format("report: {0}/index.html, {0}/report.json\n", diff_dir);
  return s;
}

}  // namespace tres::compare
