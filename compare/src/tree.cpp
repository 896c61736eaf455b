#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <fstream>
#include <future>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "tres/common/atomic_file.hpp"
#include "tres/common/error.hpp"
#include "tres/common/hash.hpp"
#include "tres/compare/compare.hpp"
#include "tres/compare/json_diff.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace tres::compare {
namespace {

constexpr std::array<std::string_view, 6> kVideoExtensions{".mp4", ".gif", ".webm", ".mkv", ".mov", ".avi"};
/// PNG text chunks that name the writer, not the picture: not compared.
constexpr std::array<std::string_view, 3> kVolatileMetadata{"Software", "tres_version", "stack_fingerprint"};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p.string(), "", "cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(p.string(), "", "read failed");
  return ss.str();
}

bool is_temporary(const fs::path& rel) {
  for (const auto& part : rel) {
    const std::string s = part.string();
    if (s.starts_with(".") && s.find(".tmp-") != std::string::npos) return true;
  }
  return false;
}

/// Relative '/'-separated paths of the regular files under `root`, minus `exclude` (DIFF_DIR).
std::set<std::string> list_tree(const fs::path& root, const char* which, const fs::path& exclude) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    throw InputError(which, "",
                     fmt::format("'{}' is not a directory (expected an output tree to compare)", root.string()));
  }
  const fs::path canon_exclude = exclude.empty() ? fs::path() : fs::weakly_canonical(exclude, ec);
  std::set<std::string> files;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) throw InputError(root.string(), "", "cannot be listed: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw InputError(root.string(), "", "cannot be listed: " + ec.message());
    if (!canon_exclude.empty() && it->is_directory(ec) && fs::weakly_canonical(it->path(), ec) == canon_exclude) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec)) continue;
    const fs::path rel = it->path().lexically_relative(root);
    if (is_temporary(rel)) continue;
    files.insert(rel.generic_string());
  }
  return files;
}

json box_json(const Box& b) {
  if (b.empty()) return nullptr;
  return {{"x0", b.x0}, {"y0", b.y0}, {"x1", b.x1}, {"y1", b.y1}};
}

/// A JSON number, or null for NaN and infinity (JSON has neither).
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

FigureKind figure_kind(const std::string& rel, const image::Metadata& meta) {
  const std::string name = fs::path(rel).filename().string();
  if (const auto it = meta.find("figure_kind"); it != meta.end()) {
    if (it->second == "result_sheet") return FigureKind::kResultSheet;
    if (it->second == "conditions_page") return FigureKind::kConditionsPage;
    if (it->second == "animation_frame") return FigureKind::kAnimationFrame;
  }
  if (meta.count("conditions") != 0 || name.find("conditions") != std::string::npos) return FigureKind::kConditionsPage;
  if (name.starts_with("frame") || rel.find("anim") != std::string::npos) return FigureKind::kAnimationFrame;
  if (meta.count("scenario_hash") != 0 || name.find("sheet") != std::string::npos) return FigureKind::kResultSheet;
  return FigureKind::kOther;
}

std::string fingerprint_key(const std::string& fp) { return fp.empty() ? std::string() : hash_hex(fp).substr(0, 12); }

std::string slug(const std::string& rel) {
  std::string s;
  for (const char c : rel) s += (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-') ? c : '_';
  return s;
}

std::string human_box(const Box& b) { return fmt::format("x {}-{}, y {}-{}", b.x0, b.x1, b.y0, b.y1); }

class TreeComparer {
 public:
  TreeComparer(fs::path base, fs::path next, const CompareOptions& o)
      : base_(std::move(base)), next_(std::move(next)), o_(o) {}

  void png(FileResult& r, CompareResult& result, int index) {
    // The two decodes (most of a page's comparison) run at once on two threads.
    auto pending = std::async(std::launch::async, [&] { return image::read_png(base_ / r.path); });
    std::exception_ptr next_error;
    image::DecodedPng next_png;
    try {
      next_png = image::read_png(next_ / r.path);
    } catch (...) {
      next_error = std::current_exception();
    }
    const image::DecodedPng a = pending.get();  // BASE's error first, as when read one after the other
    if (next_error) std::rethrow_exception(next_error);
    const image::DecodedPng& b = next_png;
    const auto fp = [](const image::DecodedPng& d) {
      const auto it = d.metadata.find("stack_fingerprint");
      return it == d.metadata.end() ? std::string() : it->second;
    };
    const std::string fa = fp(a), fb = fp(b);
    const bool exact = !o_.force_perceptual && !fa.empty() && fa == fb;
    const FigureKind kind = figure_kind(r.path, a.metadata);
    r.level = exact ? "exact" : "perceptual";
    auto& d = r.details;
    d["figure_kind"] = to_string(kind);
    d["base_size"] = {a.image.width, a.image.height};
    d["new_size"] = {b.image.width, b.image.height};
    d["base_fingerprint_key"] = fingerprint_key(fa);
    d["new_fingerprint_key"] = fingerprint_key(fb);
    if (!exact) {
      d["why_perceptual"] = o_.force_perceptual          ? "--perceptual"
                            : (fa.empty() || fb.empty()) ? "a PNG without a stack fingerprint"
                                                         : "the stack fingerprints differ";
      if (!o_.force_perceptual) ++result.perceptual_fallbacks;
    }
    json meta_diffs = json::array();
    std::set<std::string> keys;
    for (const auto& [k, v] : a.metadata) keys.insert(k);
    for (const auto& [k, v] : b.metadata) keys.insert(k);
    for (const auto& k : keys) {
      if (std::find(kVolatileMetadata.begin(), kVolatileMetadata.end(), k) != kVolatileMetadata.end()) continue;
      const auto ia = a.metadata.find(k), ib = b.metadata.find(k);
      const std::string va = ia == a.metadata.end() ? "(absent)" : ia->second;
      const std::string vb = ib == b.metadata.end() ? "(absent)" : ib->second;
      if (va != vb) meta_diffs.push_back({{"key", k}, {"base", va}, {"new", vb}});
    }
    if (!meta_diffs.empty()) d["metadata_differences"] = meta_diffs;

    std::vector<std::uint8_t> mask;
    const PixelDiff p = diff_pixels(a.image, b.image,
                                    {.level = exact ? PixelLevel::kExact : PixelLevel::kPerceptual,
                                     .threshold = o_.threshold,
                                     .ssim_window = o_.ssim_window},
                                    &mask);
    if (p.size_mismatch) {
      r.status = Status::kChanged;
      r.reason =
          fmt::format("size changed: {}x{} -> {}x{}", a.image.width, a.image.height, b.image.width, b.image.height);
      d["size_mismatch"] = true;
      write_assets(r, index, nullptr, Box{});
      return;
    }
    d["pixels"] = p.pixels;
    d["differing_pixels"] = p.differing;
    d["differing_fraction"] = p.fraction;
    d["bbox"] = box_json(p.bbox);
    d["largest_cluster_px"] = p.largest_cluster;
    d["largest_cluster_bbox"] = box_json(p.cluster_bbox);
    d["max_yiq_distance"] = p.max_yiq;
    d["min_ssim"] = p.min_ssim;
    d["min_ssim_window"] = {{"x", p.ssim_x}, {"y", p.ssim_y}, {"size", o_.ssim_window}};
    const bool identical = p.identical;
    const std::string counts =
        p.differing > 0 ? fmt::format("{} px differ ({:.4f} %), {}, largest cluster {} px, min SSIM {:.3f}",
                                      p.differing, 100.0 * p.fraction, human_box(p.bbox), p.largest_cluster, p.min_ssim)
                        : fmt::format("no pixel beyond the threshold (largest YIQ distance {:.3f}), min SSIM {:.3f}",
                                      p.max_yiq, p.min_ssim);
    if (identical) {
      r.status = Status::kSame;
      r.reason = "identical pixels";
    } else if (exact) {
      r.status = Status::kChanged;
      r.reason = counts;
    } else {
      const FigureLimits& lim = o_.limits[kind];
      json failed = json::array();
      if (p.fraction > lim.max_diff_fraction) {
        failed.push_back(fmt::format("differing fraction {:.5f} > {}", p.fraction, lim.max_diff_fraction));
      }
      if (p.largest_cluster > lim.max_cluster_px) {
        failed.push_back(fmt::format("largest cluster {} px > {} px", p.largest_cluster, lim.max_cluster_px));
      }
      if (lim.min_ssim && p.min_ssim < *lim.min_ssim) {
        failed.push_back(fmt::format("min SSIM {:.4f} < {}", p.min_ssim, *lim.min_ssim));
      }
      d["limits"] = {{"max_diff_fraction", lim.max_diff_fraction},
                     {"max_cluster_px", lim.max_cluster_px},
                     {"min_ssim", lim.min_ssim ? json(*lim.min_ssim) : json(nullptr)}};
      d["limits_failed"] = failed;
      r.status = failed.empty() ? Status::kWithinLimits : Status::kChanged;
      r.reason = counts + (failed.empty() ? "; within the " + std::string(to_string(kind)) + " limits"
                                          : "; beyond limits: " + failed[0].get<std::string>());
    }
    if (r.status != Status::kSame) write_assets(r, index, &mask, p.cluster_bbox, &a.image);
  }

  void csv(FileResult& r) {
    const Table a = parse_csv(read_bytes(base_ / r.path), (base_ / r.path).string());
    const Table b = parse_csv(read_bytes(next_ / r.path), (next_ / r.path).string());
    const TableDiff t = diff_tables(a, b, o_.tolerances);
    r.level = "numbers";
    auto& d = r.details;
    d["on_time_grid"] = t.on_time_grid;
    d["base_rows"] = t.base_rows;
    d["new_rows"] = t.new_rows;
    if (t.on_time_grid) {
      d["base_t_end"] = t.base_t_end;
      d["new_t_end"] = t.new_t_end;
    }
    d["added_columns"] = t.added_columns;
    d["removed_columns"] = t.removed_columns;
    d["problems"] = t.problems;
    json cols = json::array();
    const ColumnDiff* worst = nullptr;
    double worst_ratio = -1.0;
    int beyond_columns = 0, nonzero = 0;
    for (const auto& c : t.columns) {
      if (c.row < 0) continue;  // no difference at all
      ++nonzero;
      cols.push_back({{"column", c.column},
                      {"abs_tolerance", c.tolerance.abs},
                      {"rel_tolerance", c.tolerance.rel},
                      {"max_abs_diff", num(c.max_abs)},
                      {"base", num(c.base_value)},
                      {"new", num(c.new_value)},
                      {"t", num(c.t)},
                      {"row", c.row},
                      {"rows_beyond", c.beyond}});
      if (c.beyond > 0) ++beyond_columns;
      const double allowed =
          c.tolerance.abs + c.tolerance.rel * (std::isfinite(c.base_value) ? std::abs(c.base_value) : 0.0);
      const double ratio = allowed > 0.0 ? c.max_abs / allowed : (c.max_abs > 0.0 ? HUGE_VAL : 0.0);
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst = &c;
      }
    }
    d["columns"] = cols;
    const auto where = [&](const ColumnDiff& c) {
      const std::string at =
          std::isnan(c.t) ? fmt::format("row {}", c.row) : fmt::format("T = {} s (row {})", c.t, c.row);
      return std::isinf(c.max_abs) ? fmt::format("{}: a value against an empty cell at {}", c.column, at)
                                   : fmt::format("{}: {:.6g} at {}", c.column, c.max_abs, at);
    };
    if (t.changed()) {
      r.status = Status::kChanged;
      std::vector<std::string> parts;
      if (beyond_columns > 0 && worst != nullptr)
        parts.push_back(fmt::format("{} columns beyond tolerance, largest {}", beyond_columns, where(*worst)));
      if (!t.added_columns.empty()) parts.push_back(fmt::format("columns added: {}", fmt::join(t.added_columns, " ")));
      if (!t.removed_columns.empty())
        parts.push_back(fmt::format("columns removed: {}", fmt::join(t.removed_columns, " ")));
      for (const auto& pr : t.problems) parts.push_back(pr);
      r.reason = fmt::format("{}", fmt::join(parts, "; "));
    } else if (nonzero > 0 && worst != nullptr) {
      r.status = Status::kWithinLimits;
      r.reason = fmt::format("{} columns differ within tolerance, largest {}", nonzero, where(*worst));
    } else {
      r.status = Status::kSame;
      r.reason = "equal";
    }
  }

  void json_file(FileResult& r) {
    const auto parse = [](const fs::path& p) {
      try {
        return json::parse(read_bytes(p));
      } catch (const json::parse_error& e) {
        throw InputError(p.string(), "", fmt::format("not valid JSON (byte {}): {}", e.byte, e.what()));
      }
    };
    const json a = parse(base_ / r.path), b = parse(next_ / r.path);
    JsonDiffOptions jo;
    jo.overrides = o_.tolerances;
    const JsonDiff jd = diff_json(a, b, jo);
    r.level = "numbers";
    json diffs = json::array();
    int beyond = 0;
    const JsonDifference* first = nullptr;
    for (const auto& x : jd.differences) {
      diffs.push_back({{"path", x.path},
                       {"what", x.what},
                       {"base", x.base},
                       {"new", x.next},
                       {"abs_diff", x.abs_diff},
                       {"beyond_tolerance", x.beyond}});
      if (x.beyond) {
        ++beyond;
        if (first == nullptr) first = &x;
      }
    }
    r.details["differences"] = diffs;
    if (beyond > 0 && first != nullptr) {
      r.status = Status::kChanged;
      r.reason =
          fmt::format("{} fields differ, first {}: {} -> {}", beyond, first->path.empty() ? "(root)" : first->path,
                      first->base.empty() ? "(absent)" : first->base, first->next.empty() ? "(absent)" : first->next);
    } else if (!jd.differences.empty()) {
      r.status = Status::kWithinLimits;
      r.reason = fmt::format("{} numbers differ within tolerance", jd.differences.size());
    } else {
      r.status = Status::kSame;
      r.reason = "equal";
    }
  }

  void bytes(FileResult& r) {
    const std::string a = read_bytes(base_ / r.path), b = read_bytes(next_ / r.path);
    r.level = "bytes";
    if (a == b) {
      r.status = Status::kSame;
      r.reason = "equal bytes";
    } else {
      r.status = Status::kChanged;
      r.reason = fmt::format("bytes differ ({} -> {} bytes)", a.size(), b.size());
    }
  }

 private:
  void write_assets(FileResult& r, int index, const std::vector<std::uint8_t>* mask, const Box& cluster,
                    const image::Image* base_image = nullptr) {
    if (o_.assets_dir.empty()) return;
    const std::string dir_name = fmt::format("{:03}-{}", index, slug(r.path));
    const fs::path dir = o_.assets_dir / dir_name;
    fs::create_directories(dir);
    const std::string rel = o_.assets_dir.filename().string() + "/" + dir_name + "/";
    write_file_atomic(dir / "base.png", read_bytes(base_ / r.path));
    write_file_atomic(dir / "new.png", read_bytes(next_ / r.path));
    r.base_image = rel + "base.png";
    r.new_image = rel + "new.png";
    if (mask != nullptr && base_image != nullptr) {
      // As palette indices (a third of the bytes to deflate), without a row filter: on a faded
      // page that is both faster and smaller (as for the sheets).
      image::write_png(dir / "diff.png", diff_image_indexed(*base_image, *mask, cluster), {},
                       {.compression_level = 1, .filter = image::PngFilter::kNone});
      r.diff_image = rel + "diff.png";
    }
  }

  fs::path base_, next_;
  const CompareOptions& o_;
};

}  // namespace

const char* to_string(FigureKind kind) noexcept {
  switch (kind) {
    case FigureKind::kResultSheet:
      return "result_sheet";
    case FigureKind::kConditionsPage:
      return "conditions_page";
    case FigureKind::kAnimationFrame:
      return "animation_frame";
    case FigureKind::kOther:
      return "other";
  }
  return "other";
}

const char* to_string(Status status) noexcept {
  switch (status) {
    case Status::kSame:
      return "same";
    case Status::kWithinLimits:
      return "within_limits";
    case Status::kChanged:
      return "changed";
    case Status::kAdded:
      return "added";
    case Status::kRemoved:
      return "removed";
    case Status::kSkipped:
      return "skipped";
  }
  return "changed";
}

const FigureLimits& Limits::operator[](FigureKind kind) const {
  const auto it = by_kind.find(kind);
  if (it == by_kind.end()) throw InternalError(fmt::format("no limits for figure kind {}", to_string(kind)));
  return it->second;
}

Limits default_limits() {
  Limits l;
  l.by_kind[FigureKind::kResultSheet] = {.max_diff_fraction = 0.001, .max_cluster_px = 25};
  l.by_kind[FigureKind::kConditionsPage] = {.max_diff_fraction = 0.001, .max_cluster_px = 25};
  l.by_kind[FigureKind::kAnimationFrame] = {.max_diff_fraction = 0.005, .max_cluster_px = 100};
  l.by_kind[FigureKind::kOther] = {.max_diff_fraction = 0.001, .max_cluster_px = 25};
  return l;
}

Limits read_limits(const fs::path& file) {
  json doc;
  try {
    doc = json::parse(read_bytes(file));
  } catch (const json::parse_error& e) {
    throw InputError(file.string(), "", fmt::format("not valid JSON (byte {}): {}", e.byte, e.what()));
  }
  if (!doc.is_object()) throw InputError(file.string(), "", "expected an object of figure kinds");
  Limits l = default_limits();
  for (const auto& [kind_name, entry] : doc.items()) {
    FigureKind kind{};
    if (kind_name == "result_sheet")
      kind = FigureKind::kResultSheet;
    else if (kind_name == "conditions_page")
      kind = FigureKind::kConditionsPage;
    else if (kind_name == "animation_frame")
      kind = FigureKind::kAnimationFrame;
    else if (kind_name == "other")
      kind = FigureKind::kOther;
    else
      throw InputError(file.string(), kind_name,
                       "unknown figure kind, expected result_sheet, conditions_page, animation_frame or other");
    if (!entry.is_object()) throw InputError(file.string(), kind_name, "expected an object of limits");
    FigureLimits& fl = l.by_kind[kind];
    for (const auto& [key, v] : entry.items()) {
      const std::string field = kind_name + "." + key;
      if (key == "min_ssim" && v.is_null()) {
        fl.min_ssim.reset();
        continue;
      }
      if (!v.is_number()) throw InputError(file.string(), field, "expected a number");
      const double x = v.get<double>();
      if (key == "max_diff_fraction" && x >= 0.0 && x <= 1.0)
        fl.max_diff_fraction = x;
      else if (key == "max_cluster_px" && x >= 0.0)
        fl.max_cluster_px = static_cast<std::int64_t>(x);
      else if (key == "min_ssim" && x >= -1.0 && x <= 1.0)
        fl.min_ssim = x;
      else if (key == "max_diff_fraction" || key == "max_cluster_px" || key == "min_ssim")
        throw InputError(file.string(), field, fmt::format("{} is out of range", x));
      else
        throw InputError(file.string(), field, "unknown limit, expected max_diff_fraction, max_cluster_px or min_ssim");
    }
  }
  return l;
}

int CompareResult::count(Status s) const noexcept {
  return static_cast<int>(
      std::count_if(files.begin(), files.end(), [s](const FileResult& f) { return f.status == s; }));
}

bool CompareResult::has_changes() const noexcept {
  return count(Status::kChanged) + count(Status::kAdded) + count(Status::kRemoved) > 0;
}

CompareResult compare_trees(const fs::path& base, const fs::path& next, const CompareOptions& options) {
  if (!(options.threshold >= 0.0 && options.threshold <= 1.0)) {
    throw InputError("--threshold", "", fmt::format("{} is out of range (0 to 1)", options.threshold));
  }
  if (options.ssim_window < 2 || options.ssim_window > 64) {
    throw InputError("--ssim-window", "", fmt::format("{} is out of range (2 to 64)", options.ssim_window));
  }
  const auto a = list_tree(base, "BASE", options.exclude_dir), b = list_tree(next, "NEW", options.exclude_dir);
  CompareResult result;
  result.base = base;
  result.next = next;
  std::set<std::string> all(a.begin(), a.end());
  all.insert(b.begin(), b.end());
  TreeComparer cmp(base, next, options);
  int index = 0;
  for (const auto& rel : all) {
    FileResult r;
    r.path = rel;
    std::string ext = fs::path(rel).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool video = std::find(kVideoExtensions.begin(), kVideoExtensions.end(), ext) != kVideoExtensions.end();
    r.type = ext == ".png" ? "png" : ext == ".csv" ? "csv" : ext == ".json" ? "json" : video ? "video" : "bytes";
    if (a.count(rel) == 0) {
      r.status = Status::kAdded;
      r.reason = "only in NEW";
    } else if (b.count(rel) == 0) {
      r.status = Status::kRemoved;
      r.reason = "only in BASE";
    } else if (video) {
      r.status = Status::kSkipped;
      r.reason = "video: never byte-compared (encoder output is not reproducible); compare its frames";
    } else if (r.type == "png") {
      cmp.png(r, result, ++index);
    } else if (r.type == "csv") {
      cmp.csv(r);
    } else if (r.type == "json") {
      cmp.json_file(r);
    } else {
      cmp.bytes(r);
    }
    result.files.push_back(std::move(r));
  }
  return result;
}

CompareResult compare_to_directory(const fs::path& base, const fs::path& next, const fs::path& diff_dir,
                                   CompareOptions options) {
  // Check the trees before creating anything, so bad input leaves no DIFF_DIR behind.
  std::error_code ec;
  if (!fs::is_directory(base, ec))
    throw InputError("BASE", "",
                     fmt::format("'{}' is not a directory (expected an output tree to compare)", base.string()));
  if (!fs::is_directory(next, ec))
    throw InputError("NEW", "",
                     fmt::format("'{}' is not a directory (expected an output tree to compare)", next.string()));
  StagedDirectory staged(diff_dir);
  options.exclude_dir = diff_dir;  // a previous DIFF_DIR inside a tree is not part of it
  options.assets_dir = staged.path() / "figures";
  fs::create_directories(options.assets_dir);
  try {
    CompareResult result = compare_trees(base, next, options);
    write_file_atomic(staged.path() / "report.json", report_json(result).dump(2) + "\n");
    write_file_atomic(staged.path() / "index.html", report_html(result));
    staged.commit();
    return result;
  } catch (const EnvironmentError& e) {
    // A failed write is named by its final place in DIFF_DIR, not by the staging folder's.
    const std::string staging = staged.path().string();
    std::string path = e.path();
    if (path.starts_with(staging)) path = diff_dir.string() + path.substr(staging.size());
    throw e.renamed(path);
  }
}

}  // namespace tres::compare
