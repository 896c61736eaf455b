// Sweep figures (sweep_plot.hpp): success maps for grids, the tornado page for one_at_a_time
// (tornado_plot.cpp), the Monte Carlo page otherwise.
#include "tres/render/sweep_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/version.hpp"
#include "tres/render/plot.hpp"
#include "tres/render/tornado_plot.hpp"

namespace fs = std::filesystem;

namespace tres::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Outcome colours: success, extracted but not clear, not extracted.
constexpr Color kSuccess = rgb(0x9ED39A);
constexpr Color kNotClear = rgb(0xF6C26B);
constexpr Color kNotExtracted = rgb(0xE4817A);
constexpr Color kBoundary = rgb(0x101010);
constexpr Color kContour = rgb(0x1F4E99);

std::string label_of(const SweepVariable& v) {
  return v.unit.empty() ? v.name : fmt::format("{} ({})", v.name, v.unit);
}

std::string value_label(double v) {
  std::string s = fmt::format("{:.6g}", v);
  if (s.starts_with("-")) s = "\u2212" + s.substr(1);
  return s;
}

Color mix(int n_ok, int n_clear_fail, int n_extract_fail) {
  const int n = n_ok + n_clear_fail + n_extract_fail;
  if (n == 0) return rgb(0xFFFFFF);
  auto ch = [&](std::uint8_t a, std::uint8_t b, std::uint8_t c) {
    return static_cast<std::uint8_t>(
        std::lround((n_ok * a + n_clear_fail * b + n_extract_fail * c) / static_cast<double>(n)));
  };
  return {ch(kSuccess.r, kNotClear.r, kNotExtracted.r), ch(kSuccess.g, kNotClear.g, kNotExtracted.g),
          ch(kSuccess.b, kNotClear.b, kNotExtracted.b), 255};
}

/// Cell edges around sorted axis values: midpoints, the ends extended by half a step.
std::vector<double> edges_of(const std::vector<double>& v) {
  std::vector<double> e;
  if (v.size() == 1) return {v[0] - 0.5, v[0] + 0.5};
  e.push_back(v[0] - 0.5 * (v[1] - v[0]));
  for (std::size_t i = 0; i + 1 < v.size(); ++i) e.push_back(0.5 * (v[i] + v[i + 1]));
  e.push_back(v.back() + 0.5 * (v.back() - v[v.size() - 2]));
  return e;
}

std::size_t index_of(const std::vector<double>& sorted, double x) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), x);
  return static_cast<std::size_t>(it - sorted.begin());
}

int px_round(double v) { return static_cast<int>(std::lround(v)); }

void header(DrawList& list, TextEngine& text, const PlotStyle& style, double left, double top, const std::string& title,
            const std::string& subtitle) {
  const int tsize = px_round(12.0 * style.px_per_pt);
  list.text(text, {left, top}, title,
            {.size_px = tsize, .color = style.text_color, .font = FontStyle::kBold, .valign = VAlign::kTop});
  list.text(text, {left, top + 1.5 * tsize}, subtitle,
            {.size_px = style.tick_font_px, .color = rgb(0x505050), .valign = VAlign::kTop});
}

/// A row of colour swatches and line samples.
void outcome_legend(DrawList& list, TextEngine& text, const PlotStyle& style, double x, double y,
                    const std::string& contour_label, double max_x) {
  const bool lines = !contour_label.empty();
  const double x_start = x;
  const int size = style.label_font_px;
  const double sw = 1.2 * size;
  struct Item {
    std::string label;
    Color fill;
    bool line;
    Stroke stroke;
  };
  std::vector<Item> items = {{"success (extracted and clear)", kSuccess, false, {}},
                             {"extracted, not clear", kNotClear, false, {}},
                             {"not extracted", kNotExtracted, false, {}}};
  if (lines) {
    items.push_back({"success boundary", {}, true, {.width_px = 0.9 * style.frame_width_px * 2, .color = kBoundary}});
    items.push_back({contour_label, {}, true, {.width_px = 1.6 * style.grid_width_px, .color = kContour}});
  }
  for (const auto& it : items) {
    const double w = (it.line ? 2.2 * sw : sw) + 0.4 * size + text.measure(it.label, size) + 1.2 * size;
    if (x > x_start && x + w - 1.2 * size > max_x) {  // next line
      x = x_start;
      y += 1.8 * sw;
    }
    if (it.line) {
      const Point seg[2] = {{x, y + 0.5 * sw}, {x + 2.2 * sw, y + 0.5 * sw}};
      list.polyline(seg, it.stroke);
    } else {
      list.fill_rect({x, y, x + sw, y + sw}, it.fill);
      list.rect_outline({x, y, x + sw, y + sw}, 1.0, rgb(0x808080));
    }
    list.text(text, {x + (it.line ? 2.2 * sw : sw) + 0.4 * size, y + 0.5 * sw}, it.label,
              {.size_px = size, .color = style.text_color, .valign = VAlign::kMiddle});
    x += w;
  }
}

/// Marching squares on a grid of node values z[j][i] at (xs[i], ys[j]); squares with a NaN
/// corner are skipped; the saddle case is resolved by the centre's mean. Data coordinates.
std::vector<std::array<Eigen::Vector2d, 2>> contour_segments(const std::vector<double>& xs,
                                                             const std::vector<double>& ys,
                                                             const std::vector<std::vector<double>>& z, double level) {
  std::vector<std::array<Eigen::Vector2d, 2>> out;
  for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      // Corners counter-clockwise from (i, j).
      const std::array<double, 4> v = {z[j][i], z[j][i + 1], z[j + 1][i + 1], z[j + 1][i]};
      const std::array<double, 4> cx = {xs[i], xs[i + 1], xs[i + 1], xs[i]};
      const std::array<double, 4> cy = {ys[j], ys[j], ys[j + 1], ys[j + 1]};
      if (std::any_of(v.begin(), v.end(), [](double a) { return std::isnan(a); })) continue;
      std::vector<Eigen::Vector2d> cross;
      std::array<int, 4> edge_of{};
      int n_cross = 0;
      for (int e = 0; e < 4; ++e) {
        const int a = e, b = (e + 1) % 4;
        const bool above_a = v[static_cast<std::size_t>(a)] >= level, above_b = v[static_cast<std::size_t>(b)] >= level;
        if (above_a == above_b) continue;
        const double t = (level - v[static_cast<std::size_t>(a)]) /
                         (v[static_cast<std::size_t>(b)] - v[static_cast<std::size_t>(a)]);
        const double x =
            cx[static_cast<std::size_t>(a)] + t * (cx[static_cast<std::size_t>(b)] - cx[static_cast<std::size_t>(a)]);
        const double y =
            cy[static_cast<std::size_t>(a)] + t * (cy[static_cast<std::size_t>(b)] - cy[static_cast<std::size_t>(a)]);
        cross.emplace_back(x, y);
        edge_of[static_cast<std::size_t>(n_cross++)] = e;
      }
      if (cross.size() == 2) {
        out.push_back({cross[0], cross[1]});
      } else if (cross.size() == 4) {
        // Saddle: pair the crossings so the centre's side (mean of the corners) is respected.
        const double centre = 0.25 * (v[0] + v[1] + v[2] + v[3]);
        const bool corner0_above = v[0] >= level;
        if ((centre >= level) == corner0_above) {
          out.push_back({cross[0], cross[1]});
          out.push_back({cross[2], cross[3]});
        } else {
          out.push_back({cross[0], cross[3]});
          out.push_back({cross[1], cross[2]});
        }
      }
    }
  }
  return out;
}

/// A grid sweep laid out as a map: the variables on x, y and panels, sorted axis values, and per
/// panel and cell the outcome counts and the mean of the contoured figure.
struct MapGrid {
  int ix = -1, iy = -1, ip = -1;
  std::vector<double> xs, ys, ps;
  struct Cell {
    int ok = 0, not_clear = 0, not_extracted = 0, value_n = 0, runs = 0;
    double value_sum = 0.0;
  };
  std::vector<std::vector<Cell>> cells;  ///< [panel][b * nx + a]
  ContourField field = ContourField::kMargin;
  double vmin = std::numeric_limits<double>::infinity(), vmax = -std::numeric_limits<double>::infinity();
  std::vector<double> levels;  ///< contour levels strictly inside (vmin, vmax), zero among them when spanned

  /// The cell's mean of the field, NaN unless every run of the cell has a value.
  [[nodiscard]] double mean(std::size_t p, std::size_t a, std::size_t b) const {
    const Cell& c = cells[p][b * xs.size() + a];
    return c.value_n > 0 && c.value_n == c.runs ? c.value_sum / c.value_n : kNaN;
  }
};

MapGrid map_grid(const SweepData& d, const SweepPlotOptions& o) {
  MapGrid g;
  auto find = [&](const std::string& name, const char* role) -> int {
    for (std::size_t i = 0; i < d.variables.size(); ++i)
      if (d.variables[i].name == name) return static_cast<int>(i);
    throw InputError("", role, name.empty() ? "not a variable of this sweep" : name + ": not a variable of this sweep");
  };
  auto pick = [&](const std::string& opt, const char* key, int fallback) -> int {
    if (!opt.empty()) return find(opt, key);
    if (const auto it = d.plot.find(key); it != d.plot.end()) return find(it->second, key);
    return fallback < static_cast<int>(d.variables.size()) ? fallback : -1;
  };
  g.ix = pick(o.x, "x", 0);
  g.iy = pick(o.y, "y", g.ix == 1 ? 0 : 1);
  if (g.iy == g.ix) g.iy = -1;
  g.ip = pick(o.panels, "panels", -1);
  if (g.ip < 0 && o.panels.empty() && !d.plot.count("panels")) {
    for (int i = 0; i < static_cast<int>(d.variables.size()); ++i)
      if (i != g.ix && i != g.iy) {
        g.ip = i;
        break;
      }
  }
  if (g.ip == g.ix || g.ip == g.iy) g.ip = -1;
  if (g.ix < 0) throw InputError("plot sweep", "x", "the sweep has no variable to map");

  auto sorted_values = [&](int i) {
    std::vector<double> v = i < 0 ? std::vector<double>{0.0} : d.variables[static_cast<std::size_t>(i)].values;
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  };
  g.xs = sorted_values(g.ix);
  g.ys = sorted_values(g.iy);
  // Panels in the file's order (THARV: [77 deg, 63 deg] reads left to right as written).
  for (const double v : g.ip < 0 ? std::vector<double>{0.0} : d.variables[static_cast<std::size_t>(g.ip)].values)
    if (std::find(g.ps.begin(), g.ps.end(), v) == g.ps.end()) g.ps.push_back(v);
  const std::size_t nx = g.xs.size(), ny = g.ys.size(), np = g.ps.size();

  // The contoured figure: margin_ft, whose zero is the success boundary (docs/model.md §10); a sweep
  // written before that column has only the clearance.
  g.field = d.has_column("margin_ft") ? ContourField::kMargin : ContourField::kClearance;
  const auto value = [&](const SweepRow& r) { return g.field == ContourField::kMargin ? r.margin_ft : r.clearance_ft; };
  g.cells.assign(np, std::vector<MapGrid::Cell>(nx * ny));
  auto at = [](const SweepRow& r, int i) { return i < 0 ? 0.0 : r.values[static_cast<std::size_t>(i)]; };
  for (const auto& r : d.rows) {
    const std::size_t a = index_of(g.xs, at(r, g.ix)), b = index_of(g.ys, at(r, g.iy)),
                      p = static_cast<std::size_t>(std::find(g.ps.begin(), g.ps.end(), at(r, g.ip)) - g.ps.begin());
    if (a >= nx || b >= ny || p >= np) continue;
    MapGrid::Cell& c = g.cells[p][b * nx + a];
    ++c.runs;
    if (r.success)
      ++c.ok;
    else if (r.extracted)
      ++c.not_clear;
    else
      ++c.not_extracted;
    if (!std::isnan(value(r))) {
      c.value_sum += value(r);
      ++c.value_n;
    }
  }
  for (std::size_t p = 0; p < np; ++p)
    for (std::size_t b = 0; b < ny; ++b)
      for (std::size_t a = 0; a < nx; ++a)
        if (const double m = g.mean(p, a, b); !std::isnan(m)) {
          g.vmin = std::min(g.vmin, m);
          g.vmax = std::max(g.vmax, m);
        }
  if (std::isfinite(g.vmin) && g.vmax > g.vmin) {
    for (const double l : loose_ticks(g.vmin, g.vmax, 6).values)
      if (l > g.vmin && l < g.vmax) g.levels.push_back(l);
    // The success boundary always, even where the nice steps skip zero.
    if (g.field == ContourField::kMargin && g.vmin < 0.0 && g.vmax > 0.0 &&
        std::none_of(g.levels.begin(), g.levels.end(), [](double l) { return l == 0.0; })) {
      g.levels.insert(std::upper_bound(g.levels.begin(), g.levels.end(), 0.0), 0.0);
    }
  }
  return g;
}

/// The contour lines of panel p, in data coordinates, by level (over the cell centres).
std::vector<MapContour> panel_contours(const MapGrid& g, std::size_t p) {
  const std::size_t nx = g.xs.size(), ny = g.ys.size();
  std::vector<std::vector<double>> z(ny, std::vector<double>(nx, kNaN));
  for (std::size_t b = 0; b < ny; ++b)
    for (std::size_t a = 0; a < nx; ++a) z[b][a] = g.mean(p, a, b);
  std::vector<MapContour> out;
  for (const double level : g.levels) out.push_back({p, level, contour_segments(g.xs, g.ys, z, level)});
  return out;
}

/// The success map's page: up to two panels per row.
struct MapLayout {
  double dpi = 200.0;
  int width = 0, height = 0;
  std::size_t cols = 1, rows = 1;
  double left = 0.0, right = 0.0, top = 0.0, gap_x = 0.0, gap_y = 0.0, pw = 0.0, ph = 0.0;

  /// A length given at 200 dpi, at this page's dpi.
  [[nodiscard]] double px(double pt200) const { return pt200 * dpi / 200.0; }
  /// Panel p's frame.
  [[nodiscard]] Rect frame(std::size_t p) const {
    const std::size_t col = p % cols, row = p / cols;
    return {left + static_cast<double>(col) * (pw + gap_x), top + static_cast<double>(row) * (ph + gap_y),
            left + static_cast<double>(col) * (pw + gap_x) + pw, top + static_cast<double>(row) * (ph + gap_y) + ph};
  }
};

MapLayout map_layout(double dpi, std::size_t panels) {
  MapLayout l;
  l.dpi = dpi;
  l.width = px_round(8.5 * dpi);
  l.cols = panels == 1 ? 1 : 2;
  l.rows = (panels + l.cols - 1) / l.cols;
  l.left = l.px(170);
  l.right = l.width - l.px(60);
  l.top = l.px(370);
  l.gap_x = l.px(170);
  l.gap_y = l.px(190);
  l.pw = (l.right - l.left - l.gap_x * static_cast<double>(l.cols - 1)) / static_cast<double>(l.cols);
  l.ph = std::min(l.pw, l.px(1100));
  l.height =
      px_round(l.top + static_cast<double>(l.rows) * l.ph + static_cast<double>(l.rows - 1) * l.gap_y + l.px(260));
  return l;
}

/// The title and counts, the outcome legend and what the contours show.
void draw_map_header(DrawList& list, TextEngine& text, const PlotStyle& style, const MapLayout& l, const SweepData& d,
                     const MapGrid& g) {
  const bool margin = g.field == ContourField::kMargin;
  header(list, text, style, l.left, l.px(50), d.title.empty() ? "Sweep" : d.title,
         fmt::format("Success map: {} runs, {} successful; tres {}", d.rows.size(), successes(d.rows), d.tres_version));
  outcome_legend(list, text, style, l.left, l.px(50) + l.px(110),
                 margin ? "margin contour (ft), 0 = success boundary" : "clearance contour (ft)", l.right);
  if (!std::isfinite(g.vmin)) return;
  const std::string what =
      margin
          ? "Contours of the margin (docs/model.md §10: the miss distance when clear, else the strike depth, \u2264 0)"
          : "Contours of the clearance (an older sweep without margin_ft: the cockpit's figure, it ranks little)";
  double ty = l.px(50) + l.px(195);
  for (const auto& line : wrap_text(text,
                                    fmt::format("{}: {} to {} ft over the map; cell edges bound the runs' values.",
                                                what, format_number(g.vmin, 1), format_number(g.vmax, 1)),
                                    style.tick_font_px, l.right - l.left)) {
    list.text(text, {l.left, ty}, line,
              {.size_px = style.tick_font_px, .color = rgb(0x505050), .valign = VAlign::kTop});
    ty += 1.3 * style.tick_font_px;
  }
}

/// Panel p's contours of the field over the cell centres, each labelled at its middle segment;
/// the margin's zero (the success boundary) thicker.
void draw_map_contours(DrawList& list, TextEngine& text, const PlotStyle& style, const MapLayout& l, const MapGrid& g,
                       std::size_t p, const Axes& axes) {
  const bool margin = g.field == ContourField::kMargin;
  for (const auto& c : panel_contours(g, p)) {
    const bool zero = margin && c.level_ft == 0.0;
    const double w = (zero ? 3.0 : 1.6) * style.grid_width_px;
    std::vector<std::array<Point, 2>> segs;
    for (const auto& e : c.segments) segs.push_back({axes.to_px(e[0].x(), e[0].y()), axes.to_px(e[1].x(), e[1].y())});
    for (const auto& s : segs) list.segment(s[0], s[1], w, kContour);
    if (segs.empty()) continue;
    const double level = c.level_ft;
    const auto& s = segs[segs.size() / 2];
    const Point mid{0.5 * (s[0].x + s[1].x), 0.5 * (s[0].y + s[1].y)};
    const std::string lab = fmt::format("{} ft", format_number(level, loose_ticks(g.vmin, g.vmax, 6).decimals));
    const TextStyle ts{
        .size_px = style.tick_font_px, .color = kContour, .halign = HAlign::kCenter, .valign = VAlign::kMiddle};
    const Rect box = DrawList::text_box(text, mid, lab, ts);
    list.fill_rect(box.grown(l.px(3)), rgb(0xFFFFFF, 210));
    list.text(text, mid, lab, ts);
  }
}

/// Panel p's boundary, the cell edges between a successful and an unsuccessful cell
/// (majority), and small dots at the values actually run.
void draw_map_boundary(DrawList& list, const PlotStyle& style, const MapLayout& l, const MapGrid& g, std::size_t p,
                       const Axes& axes, const std::vector<double>& xe, const std::vector<double>& ye) {
  const std::size_t nx = g.xs.size(), ny = g.ys.size();
  const auto& pc = g.cells[p];
  auto good = [&](std::size_t a, std::size_t b) {
    const MapGrid::Cell& c = pc[b * nx + a];
    return c.runs > 0 && 2 * c.ok > c.runs;
  };
  const double bw = 2.0 * style.frame_width_px;
  for (std::size_t b = 0; b < ny; ++b)
    for (std::size_t a = 0; a + 1 < nx; ++a)
      if (good(a, b) != good(a + 1, b))
        list.segment(axes.to_px(xe[a + 1], ye[b]), axes.to_px(xe[a + 1], ye[b + 1]), bw, kBoundary);
  for (std::size_t b = 0; b + 1 < ny; ++b)
    for (std::size_t a = 0; a < nx; ++a)
      if (good(a, b) != good(a, b + 1))
        list.segment(axes.to_px(xe[a], ye[b + 1]), axes.to_px(xe[a + 1], ye[b + 1]), bw, kBoundary);
  for (std::size_t b = 0; b < ny; ++b)
    for (std::size_t a = 0; a < nx; ++a)
      if (pc[b * nx + a].runs > 0 && nx * ny <= 900)
        list.dot(axes.to_px(g.xs[a], g.ys[b]), l.px(2.2), rgb(0x404040, 150));
}

/// Panel p: its cells coloured by outcome, the contours, the boundary, the run points, the frame.
void draw_map_panel(DrawList& list, TextEngine& text, const PlotStyle& style, const MapLayout& l, const SweepData& d,
                    const MapGrid& g, std::size_t p, const Ticks& xt, const Ticks& yt) {
  const std::vector<double> xe = edges_of(g.xs), ye = edges_of(g.ys);
  const std::size_t nx = g.xs.size(), ny = g.ys.size();
  const Rect frame = l.frame(p);
  const Axes axes(frame, xe.front(), xe.back(), ye.front(), ye.back());
  const auto variable = [&](int i) -> const SweepVariable& { return d.variables[static_cast<std::size_t>(i)]; };
  const std::string ptitle = g.ip < 0 ? ""
                                      : fmt::format("{} = {}{}", variable(g.ip).name, value_label(g.ps[p]),
                                                    variable(g.ip).unit.empty() ? "" : " " + variable(g.ip).unit);
  const AxisDecor decor{.title = ptitle,
                        .x_label = label_of(variable(g.ix)),
                        .y_label = g.iy < 0 ? "" : label_of(variable(g.iy)),
                        .x_ticks = xt,
                        .y_ticks = yt,
                        .grid = false};
  list.set_clip(frame);
  const auto& pc = g.cells[p];
  for (std::size_t b = 0; b < ny; ++b) {
    for (std::size_t a = 0; a < nx; ++a) {
      const MapGrid::Cell& c = pc[b * nx + a];
      const Point p0 = axes.to_px(xe[a], ye[b]), p1 = axes.to_px(xe[a + 1], ye[b + 1]);
      list.fill_rect({std::min(p0.x, p1.x), std::min(p0.y, p1.y), std::max(p0.x, p1.x), std::max(p0.y, p1.y)},
                     mix(c.ok, c.not_clear, c.not_extracted));
    }
  }
  draw_map_contours(list, text, style, l, g, p, axes);
  draw_map_boundary(list, style, l, g, p, axes, xe, ye);
  list.clear_clip();
  draw_frame(list, text, axes, decor, style);
}

Figure success_map(FigureMaker& maker, const SweepData& d, const SweepPlotOptions& o) {
  TextEngine& text = maker.text();
  const PlotStyle style = PlotStyle::for_dpi(o.dpi);
  const MapGrid g = map_grid(d, o);
  const MapLayout l = map_layout(o.dpi, g.ps.size());

  Figure fig;
  DrawList list;
  draw_map_header(list, text, style, l, d, g);
  const std::vector<double> xe = edges_of(g.xs), ye = edges_of(g.ys);
  const Ticks xt = inner_ticks(xe.front(), xe.back(), 6);
  const Ticks yt = g.iy < 0 ? Ticks{.lo = 0, .hi = 1, .step = 1, .decimals = 0, .values = {}}
                            : inner_ticks(ye.front(), ye.back(), 6);
  for (std::size_t p = 0; p < g.ps.size(); ++p) draw_map_panel(list, text, style, l, d, g, p, xt, yt);
  const int csize = px_round(8.0 * style.px_per_pt);
  double cy = l.height - l.px(130);
  for (const auto& line : wrap_text(
           text,
           "Cells: outcome of the run at the cell's centre values (a blend where several runs share a cell). "
           "Base scenarios are representative reconstructions of the report's flight conditions, not the test data.",
           csize, l.right - l.left)) {
    list.text(text, {0.5 * (l.left + l.right), cy}, line,
              {.size_px = csize, .color = rgb(0x505050), .halign = HAlign::kCenter});
    cy += 1.3 * csize;
  }

  fig.image = maker.draw(list, {.width_px = l.width, .height_px = l.height, .samples = o.samples});
  fig.metadata = {{"Software", fmt::format("tres {}", version())},
                  {"Title", d.title},
                  {"tres_version", d.tres_version},
                  {"sweep_fingerprint", d.fingerprint},
                  {"stack_fingerprint", maker.fingerprint()}};
  return fig;
}

/// The Monte Carlo page's P(success) as the sample grows, with its Wilson band.
void p_success_panel(DrawList& list, TextEngine& text, const PlotStyle& style, const SweepData& d, const Rect& f,
                     double dpi) {
  const std::int64_t n = static_cast<std::int64_t>(d.rows.size());
  (void)dpi;
  const Ticks xt = loose_ticks(0.0, static_cast<double>(std::max<std::int64_t>(n, 1)), 5);
  const Ticks yt = loose_ticks(0.0, 1.0, 5);
  const Axes axes(f, xt.lo, xt.hi, yt.lo, yt.hi);
  const AxisDecor decor{.title = "P(success) with its 95 % Wilson interval",
                        .x_label = "runs",
                        .y_label = "P(success)",
                        .x_ticks = xt,
                        .y_ticks = yt};
  draw_grid(list, axes, decor, style);
  list.set_clip(f);
  std::vector<double> xv, pv;
  std::int64_t kk = 0;
  Interval prev{};
  const std::int64_t stride = std::max<std::int64_t>(1, n / 800);
  for (std::int64_t i = 1; i <= n; ++i) {
    kk += d.rows[static_cast<std::size_t>(i - 1)].success ? 1 : 0;
    const Interval w = wilson_interval(kk, i);
    if (i > 1 && (i % stride == 0 || i == n)) {
      const double x0 = xv.back(), x1 = static_cast<double>(i);
      const Point q[4] = {axes.to_px(x0, prev.lo), axes.to_px(x1, w.lo), axes.to_px(x1, w.hi), axes.to_px(x0, prev.hi)};
      list.fill_convex(q, rgb(0x7FA7D9, 120));
    }
    if (i == 1 || i % stride == 0 || i == n) {
      xv.push_back(static_cast<double>(i));
      pv.push_back(static_cast<double>(kk) / static_cast<double>(i));
      prev = w;
    }
  }
  plot_series(list, axes, xv, pv, {.width_px = 2.0 * style.grid_width_px, .color = rgb(0x1F4E99)});
  list.clear_clip();
  draw_frame(list, text, axes, decor, style);
}

/// The Monte Carlo page's scatter: the first two variables (or the first against the margin), by outcome.
void scatter_panel(DrawList& list, TextEngine& text, const PlotStyle& style, const SweepData& d, const Rect& f,
                   double dpi) {
  auto px = [&](double pt200) { return pt200 * dpi / 200.0; };
  const std::int64_t n = static_cast<std::int64_t>(d.rows.size());
  const bool two = d.variables.size() >= 2;
  auto xval = [&](const SweepRow& r) { return d.variables.empty() ? static_cast<double>(r.run) : r.values[0]; };
  const bool margin = d.has_column("margin_ft");
  auto yval = [&](const SweepRow& r) { return two ? r.values[1] : (margin ? r.margin_ft : r.clearance_ft); };
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& r : d.rows) {
    const double x = xval(r), y = yval(r);
    if (std::isfinite(x)) {
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
    }
    if (std::isfinite(y)) {
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1;
  if (!std::isfinite(y0)) y0 = 0, y1 = 1;
  const Ticks xt = loose_ticks(x0, x1, 5), yt = loose_ticks(y0, y1, 5);
  const Axes axes(f, xt.lo, xt.hi, yt.lo, yt.hi);
  const AxisDecor decor{.title = "Runs by outcome",
                        .x_label = d.variables.empty() ? "run" : label_of(d.variables[0]),
                        .y_label = two ? label_of(d.variables[1]) : (margin ? "margin (ft)" : "clearance (ft)"),
                        .x_ticks = xt,
                        .y_ticks = yt};
  draw_grid(list, axes, decor, style);
  list.set_clip(f);
  const double rad = n > 3000 ? px(2.2) : px(3.5);
  for (const auto& r : d.rows) {
    const double x = xval(r), y = yval(r);
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    const Color c = r.success ? rgb(0x3C9A3A) : r.extracted ? rgb(0xE49B1B) : rgb(0xC8372D);
    list.dot(axes.to_px(x, y), rad, c);
  }
  list.clear_clip();
  draw_frame(list, text, axes, decor, style);
}

/// One of the Monte Carlo page's histograms, split by outcome.
struct Hist {
  std::string title;
  const char* label;
  double SweepRow::*field;
};
void histogram_panel(DrawList& list, TextEngine& text, const PlotStyle& style, const SweepData& d, const Rect& f,
                     const Hist& hist) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& r : d.rows) {
    const double v = r.*hist.field;
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi <= lo) {
    lo -= 0.5;
    hi += 0.5;
  }
  const Ticks xt = loose_ticks(lo, hi, 6);
  // About 24 bins on a nice width.
  const double bin = nice_number((xt.hi - xt.lo) / 24.0, true);
  const double b0 = std::floor(xt.lo / bin) * bin;
  const auto nb = static_cast<std::size_t>(std::max(1.0, std::ceil((xt.hi - b0) / bin)));
  std::vector<int> ok(nb, 0), bad(nb, 0);
  int missing = 0;
  for (const auto& r : d.rows) {
    const double v = r.*hist.field;
    if (!std::isfinite(v)) {
      ++missing;
      continue;
    }
    const auto b = std::min(nb - 1, static_cast<std::size_t>(std::max(0.0, std::floor((v - b0) / bin))));
    (r.success ? ok : bad)[b] += 1;
  }
  int top_count = 1;
  for (std::size_t b = 0; b < nb; ++b) top_count = std::max(top_count, ok[b] + bad[b]);
  const Ticks yt = loose_ticks(0.0, static_cast<double>(top_count), 5);
  const Axes axes(f, std::min(xt.lo, b0), std::max(xt.hi, b0 + bin * static_cast<double>(nb)), yt.lo, yt.hi);
  const Ticks xt2 = inner_ticks(axes.x_lo(), axes.x_hi(), 6);
  const AxisDecor decor{
      .title = missing ? fmt::format("{} ({} runs without a value)", hist.title, missing) : hist.title,
      .x_label = hist.label,
      .y_label = "runs",
      .x_ticks = xt2,
      .y_ticks = yt};
  draw_grid(list, axes, decor, style);
  list.set_clip(f);
  for (std::size_t b = 0; b < nb; ++b) {
    const double xa = b0 + bin * static_cast<double>(b), xb = xa + bin;
    auto bar = [&](double c0, double c1, Color c) {
      if (c1 <= c0) return;
      const Point p0 = axes.to_px(xa, c1), p1 = axes.to_px(xb, c0);
      list.fill_rect({p0.x + 0.5, p0.y, p1.x - 0.5, p1.y}, c);
    };
    bar(0, ok[b], kSuccess);
    bar(ok[b], ok[b] + bad[b], kNotExtracted);
  }
  list.clear_clip();
  draw_frame(list, text, axes, decor, style);
}

/// The Monte Carlo page's last cell: the varied variables and a note on the histograms.
void summary_cell(DrawList& list, TextEngine& text, const PlotStyle& style, const SweepData& d, const Rect& f,
                  bool miss) {
  double y = f.y0;
  const TextStyle ts{.size_px = style.label_font_px, .color = style.text_color, .valign = VAlign::kTop};
  list.text(
      text, {f.x0, y}, "Varied:",
      {.size_px = style.label_font_px, .color = style.text_color, .font = FontStyle::kBold, .valign = VAlign::kTop});
  y += 1.5 * style.label_font_px;
  for (const auto& v : d.variables) {
    list.text(text, {f.x0, y}, label_of(v), ts);
    y += 1.4 * style.label_font_px;
  }
  y += 0.6 * style.label_font_px;
  const std::string note = fmt::format(
      "Histogram bars: successful runs (green) below unsuccessful ones (red). {} Wilson score interval at 95 % (z = "
      "1.96).",
      miss ? "The first histogram is of the miss distance (miss_ft), null where he never left the cockpit's chimney."
           : "This sweep's results.csv has no miss_ft column (written before it existed): the first histogram falls "
             "back "
             "to the clearance (clearance_ft), which ranks little.");
  for (const auto& line : wrap_text(text, note, style.tick_font_px, f.width())) {
    list.text(text, {f.x0, y}, line, {.size_px = style.tick_font_px, .color = rgb(0x505050), .valign = VAlign::kTop});
    y += 1.4 * style.tick_font_px;
  }
}

Figure monte_carlo_page(FigureMaker& maker, const SweepData& d, const SweepPlotOptions& o) {
  TextEngine& text = maker.text();
  const PlotStyle style = PlotStyle::for_dpi(o.dpi);
  auto px = [&](double pt200) { return pt200 * o.dpi / 200.0; };
  const int width = px_round(8.5 * o.dpi), height = px_round(11.0 * o.dpi);
  const std::int64_t n = static_cast<std::int64_t>(d.rows.size());
  const std::int64_t k = successes(d.rows);
  std::int64_t k_ext = 0, k_clear = 0;
  for (const auto& r : d.rows) {
    k_ext += r.extracted ? 1 : 0;
    k_clear += r.clear ? 1 : 0;
  }
  const Interval ci = wilson_interval(k, n);
  DrawList list;
  const double left = px(170), right = width - px(60);
  header(list, text, style, left, px(50), d.title.empty() ? "Monte Carlo" : d.title,
         fmt::format("{} sample of {} runs (seed {}); tres {}",
                     d.sampling == "latin_hypercube" ? "Latin hypercube" : "Monte Carlo", n,
                     d.seed ? std::to_string(*d.seed) : "-", d.tres_version));
  const int big = px_round(11.0 * style.px_per_pt);
  list.text(text, {left, px(200)},
            n == 0 ? std::string("no runs")
                   : fmt::format("P(success) = {:.3f} ({} of {} runs); 95 % Wilson interval {:.3f} to {:.3f}",
                                 static_cast<double>(k) / static_cast<double>(n), k, n, ci.lo, ci.hi),
            {.size_px = big, .color = style.text_color, .font = FontStyle::kBold, .valign = VAlign::kTop});
  const Interval ce = wilson_interval(k_ext, n);
  list.text(text, {left, px(200) + 1.6 * big},
            fmt::format("extracted {} of {} ({:.3f} to {:.3f}); clear {} of {}", k_ext, n, ce.lo, ce.hi, k_clear, n),
            {.size_px = style.label_font_px, .color = rgb(0x404040), .valign = VAlign::kTop});
  outcome_legend(list, text, style, left, px(200) + 3.0 * big, "", right);

  const double top = px(470), gap_x = px(170), gap_y = px(190);
  const double pw = (right - left - gap_x) / 2.0;
  const double ph = (height - px(120) - top - 2 * gap_y) / 3.0;
  auto frame_at = [&](int c, int r) {
    return Rect{left + c * (pw + gap_x), top + r * (ph + gap_y), left + c * (pw + gap_x) + pw,
                top + r * (ph + gap_y) + ph};
  };
  p_success_panel(list, text, style, d, frame_at(0, 0), o.dpi);
  scatter_panel(list, text, style, d, frame_at(1, 0), o.dpi);
  // 3-5. Histograms split by outcome.
  // The miss distance ranks the successes (docs/model.md §10); a sweep written before that column
  // has only the clearance, and the panel's title says so.
  const bool miss = d.has_column("miss_ft");
  const Hist hists[3] = {
      miss ? Hist{"Miss distance", "miss_ft (ft)", &SweepRow::miss_ft}
           : Hist{"Clearance (older sweep: no miss_ft column)", "clearance_ft (ft)", &SweepRow::clearance_ft},
      {"Peak acceleration on the crewman", "peak GEES (g)", &SweepRow::peak_gees},
      {"Dynamic Response Index (foot to head)", "DRI", &SweepRow::dri}};
  histogram_panel(list, text, style, d, frame_at(0, 1), hists[0]);
  histogram_panel(list, text, style, d, frame_at(1, 1), hists[1]);
  histogram_panel(list, text, style, d, frame_at(0, 2), hists[2]);
  summary_cell(list, text, style, d, frame_at(1, 2), miss);
  Figure fig;
  fig.image = maker.draw(list, {.width_px = width, .height_px = height, .samples = o.samples});
  fig.metadata = {{"Software", fmt::format("tres {}", version())},
                  {"Title", d.title},
                  {"tres_version", d.tres_version},
                  {"sweep_fingerprint", d.fingerprint},
                  {"p_success", n ? fmt::format("{}/{}", k, n) : "0/0"},
                  {"stack_fingerprint", maker.fingerprint()}};
  return fig;
}

}  // namespace

SuccessMapContours success_map_contours(const SweepData& data, const SweepPlotOptions& options) {
  const MapGrid g = map_grid(data, options);
  SuccessMapContours out;
  out.field = g.field;
  for (std::size_t p = 0; p < g.ps.size(); ++p)
    for (auto& c : panel_contours(g, p)) out.contours.push_back(std::move(c));
  return out;
}

Figure sweep_figure(FigureMaker& maker, const SweepData& data, const SweepPlotOptions& options) {
  if (data.sampling == "grid") return success_map(maker, data, options);
  if (data.sampling == "one_at_a_time") return tornado_figure(maker, data, options);
  return monte_carlo_page(maker, data, options);
}

Figure sweep_figure(FigureMaker& maker, const fs::path& sweep_dir, const SweepPlotOptions& options) {
  return sweep_figure(maker, read_sweep_results(sweep_dir), options);
}

}  // namespace tres::render
