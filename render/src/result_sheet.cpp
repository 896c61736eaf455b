// The five-panel result sheet (the report's Figs. 10-40). Layout, top to bottom: header
// (scenario title, outcome line; changed parameters top right), the three trajectory views
// arranged as an engineering drawing at one common scale (side view, rear view to its right
// sharing the vertical axis, top view below sharing the horizontal axis; the fourth quadrant
// holds the legend and notes; a column at the right holds the event times and the outcome table
// of docs/model.md §10), the force panel, the direction panel, the caption.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/version.hpp"
#include "tres/render/plot.hpp"
#include "tres/render/scene.hpp"
#include "tres/render/sheets.hpp"
#include "tres/render/silhouette.hpp"

namespace tres::render {
namespace {

using C = model::Column;
constexpr std::array<model::Column, 25> kColumns = {
    C::T,   C::THAV, C::THAB, C::THAR, C::AMA1, C::AMA2, C::AMA3, C::ARA1, C::ARA2, C::ARA3, C::QM0,  C::QM1, C::QM2,
    C::QM3, C::QR0,  C::QR1,  C::QR2,  C::QR3,  C::GMM1, C::GMM2, C::GMM3, C::GEES, C::GMMV, C::GMMB, C::CREW};

constexpr Color kCrewColor = rgb(0x1F4FB4);
constexpr Color kRocketColor = rgb(0xC0302A);
constexpr Color kBodyFill = rgb(0xD3D9E1);
constexpr Color kPropFill = rgb(0xE9ECF0);
constexpr Color kOutline = rgb(0x5A626C);
constexpr double kMarkInterval_s = 0.1;  // the report draws the bodies every 0.1 s

constexpr double kFinTipLeadingEdge_ft = -22.5;  // docs/model.md §10, tail clearance: x of the fin tip's leading edge
constexpr double kFigureHeadroom_ft = 3.0;       // above his highest head or feet point in a grown window
constexpr std::string_view kDash = "\u2014";     // a null figure

std::string ft(const std::optional<double>& v, int decimals = 2) {
  return v ? format_number(*v, decimals) : std::string(kDash);
}
std::string with_unit(const std::optional<double>& v, int decimals, std::string_view unit) {
  return v ? fmt::format("{} {}", format_number(*v, decimals), unit) : std::string(kDash);
}
std::string at_s(const std::optional<double>& v) { return v ? format_number(*v, 3) : std::string(); }

/// The aircraft's box when no model is loaded: docs/aircraft.md's overall dimensions.

struct ViewPanel {
  View view;
  Axes axes;
  std::string title, x_label, y_label;
};

/// Where a straight move from a (inside) to b (outside) crosses the window's edge.
Eigen::Vector2d exit_point(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::AlignedBox2d& box) {
  double t_exit = 1.0;
  for (int k = 0; k < 2; ++k) {
    const double d = b[k] - a[k];
    if (d > 0.0 && b[k] > box.max()[k]) t_exit = std::min(t_exit, (box.max()[k] - a[k]) / d);
    if (d < 0.0 && b[k] < box.min()[k]) t_exit = std::min(t_exit, (box.min()[k] - a[k]) / d);
  }
  return a + std::clamp(t_exit, 0.0, 1.0) * (b - a);
}

class SheetPainter {
 public:
  SheetPainter(TextEngine& text, const RunData& run, const assets::Model* aircraft, const SheetOptions& options,
               SilhouetteCache& silhouettes)
      : text_(text),
        run_(run),
        aircraft_(aircraft),
        silhouettes_(silhouettes),
        options_(options),
        style_(PlotStyle::for_dpi(options.dpi)),
        k_(options.dpi / 200.0),
        width_(static_cast<int>(std::lround(8.5 * options.dpi))),
        height_(static_cast<int>(std::lround(11.0 * options.dpi))),
        track_(run.history, BodySizes::from(run.scenario)),
        sizes_(BodySizes::from(run.scenario)) {}

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] const DrawList& list() const { return list_; }
  [[nodiscard]] const ResultSheetLayout& layout() const { return layout_; }

  void paint() {
    const double header_bottom = header();
    const double caption_top = caption();
    layout_and_draw(header_bottom, caption_top);
  }

 private:
  double px(double base_px) const { return base_px * k_; }

  double header() {
    const double left = px(100);
    const double right = width_ - px(100);
    const double top = px(70);
    // Changed parameters, top right, as the report prints them.
    std::vector<std::string> params;
    for (const auto& p : run_.scenario.changed) {
      std::string line = fmt::format("{} = {}{}{}", p.name, p.value, p.unit.empty() ? "" : " ", p.unit);
      if (!p.default_value.empty()) line += fmt::format(" (default {})", p.default_value);
      params.push_back(std::move(line));
    }
    const int psize = style_.tick_font_px;
    double params_w = 0.0;
    const std::string params_head = params.empty() ? "All parameters at their defaults" : "Changed from default:";
    params_w = text_.measure(params_head, psize, FontStyle::kBold);
    for (const auto& p : params) params_w = std::max(params_w, static_cast<double>(text_.measure(p, psize)));
    double y = top;
    list_.text(text_, {right, y}, params_head,
               {.size_px = psize,
                .color = style_.text_color,
                .font = FontStyle::kBold,
                .halign = HAlign::kRight,
                .valign = VAlign::kTop});
    for (const auto& p : params) {
      y += 1.3 * psize;
      list_.text(text_, {right, y}, p,
                 {.size_px = psize, .color = style_.text_color, .halign = HAlign::kRight, .valign = VAlign::kTop});
    }
    const double params_bottom = y + 1.3 * psize;
    // Title and outcome, left, wrapped short of the parameter block.
    const int tsize = static_cast<int>(std::lround(12.0 * style_.px_per_pt));
    const double title_w = right - left - params_w - px(60);
    std::string title = run_.title();
    if (title.empty()) title = "Condition " + run_.condition();
    double ty = top;
    for (const auto& line : wrap_text(text_, title, tsize, title_w, FontStyle::kBold)) {
      list_.text(text_, {left, ty}, line,
                 {.size_px = tsize, .color = style_.text_color, .font = FontStyle::kBold, .valign = VAlign::kTop});
      ty += 1.25 * tsize;
    }
    const int osize = style_.label_font_px;
    if (!run_.summary.outcome_text.empty()) {
      for (const auto& line : wrap_text(text_, run_.summary.outcome_text, osize, title_w)) {
        list_.text(text_, {left, ty + 0.2 * osize}, line,
                   {.size_px = osize, .color = rgb(0x303030), .valign = VAlign::kTop});
        ty += 1.3 * osize;
      }
    }
    return std::max(ty, params_bottom) + px(20);
  }

  double caption() {
    const int size = static_cast<int>(std::lround(10.0 * style_.px_per_pt));
    std::string text =
        "Simulation Results, Three-Dimensional Tractor Rocket Ejection Studies, Condition " + run_.condition();
    if (options_.figure) text = fmt::format("Fig. {} {}", *options_.figure, text);
    const auto lines = wrap_text(text_, text, size, width_ - px(240));
    double y = height_ - px(60) - 1.3 * size * static_cast<double>(lines.size() - 1);
    const double top = y - size;
    for (const auto& line : lines) {
      list_.text(text_, {0.5 * width_, y}, line,
                 {.size_px = size, .color = style_.text_color, .halign = HAlign::kCenter});
      y += 1.3 * size;
    }
    return top - px(20);
  }

  /// The views' window: the aircraft's box grown by BOX_MARGIN (the judge's grown box, docs/model.md
  /// §10) or by --window's margin, then grown upward only, so that the scale stays common, to hold
  /// his figure until he has left that box (events.box_exit) and passed over the tail (his CG
  /// aft of the fin tip's leading edge, where docs/model.md measures the tail clearance), whichever
  /// comes later. kAuto holds both whole tracks instead.
  Eigen::AlignedBox3d window_box() {
    Eigen::AlignedBox3d box = fallback_aircraft_box();
    if (aircraft_ != nullptr && !aircraft_->parts.empty()) box = model_bounds_ft(*aircraft_);
    const double margin =
        options_.window.mode == ViewWindow::Mode::kMargin ? options_.window.margin_ft : box_margin_ft();
    box.min().array() -= margin;
    box.max().array() += margin;
    if (options_.window.mode == ViewWindow::Mode::kAuto) {
      for (std::size_t r = 0; r < run_.history.rows(); ++r) {
        const ScenePose p = track_.at_row(r);
        for (const auto& q : {p.head_A, p.feet_A, p.nose_A, p.tail_A}) {
          if (q.allFinite()) box.extend(q + Eigen::Vector3d::Constant(3.0));
          if (q.allFinite()) box.extend(q - Eigen::Vector3d::Constant(3.0));
        }
      }
      return box;
    }
    const auto& t = run_.history.column(model::Column::T);
    const auto& x = run_.history.column(model::Column::AMA1);
    box_exit_s_ = run_.summary.event("box_exit");
    for (std::size_t r = 0; r < run_.history.rows() && !over_fin_s_; ++r) {
      if (x[r] < kFinTipLeadingEdge_ft) over_fin_s_ = t[r];
    }
    // The top that holds his figure (head and feet, with headroom) from launch to t_end.
    const auto top_until = [&](double t_end) {
      double top = box.max().y();
      for (std::size_t r = 0; r < run_.history.rows() && t[r] <= t_end + 1e-9; ++r) {
        const ScenePose p = track_.at_row(r);
        for (const auto& q : {p.head_A, p.feet_A}) {
          if (q.allFinite()) top = std::max(top, q.y() + kFigureHeadroom_ft);
        }
      }
      return top;
    };
    // At most twice the box's height, so that the aircraft stays readable: a pass over the fin
    // higher than that (a slow escape that falls back aft from far above, long after) is left
    // to the exit arrow, and the box exit is shown as far as the limit allows.
    const double top_limit = box.max().y() + box.sizes().y();
    if (over_fin_s_ && top_until(*over_fin_s_) > top_limit) over_fin_s_.reset();
    if (!box_exit_s_ && !over_fin_s_) return box;
    grown_until_s_ = std::max(box_exit_s_.value_or(0.0), over_fin_s_.value_or(0.0));
    box.max().y() = std::min(top_until(grown_until_s_), top_limit);
    return box;
  }

  /// BOX_MARGIN from scenario.resolved.yaml (docs/model.md §9's 10 ft when absent).
  double box_margin_ft() const { return run_.scenario.parameter("BOX_MARGIN", 10.0); }

  void layout_and_draw(double header_bottom, double caption_top) {
    const Eigen::AlignedBox3d box = window_box();
    const Eigen::Vector3d span = box.sizes();
    const double xr = span.x(), yr = span.y(), zr = span.z();
    const double left = px(175), right = width_ - px(70);
    const double gap_x = px(175), gap_y = px(165);
    const double views_top = header_bottom + px(85);
    const double time_min_h = px(300), time_gap = px(135), time_bottom = px(75);
    // The event times and the outcome table take a column at the right (the views are usually
    // limited by the page's height, so it costs them little); the views share what is left.
    const auto rows = table_rows();
    const double table_w = rows.empty() ? 0.0 : table_width(rows);
    const double table_gap = rows.empty() ? 0.0 : px(70);
    const double wa = right - left - gap_x - table_w - table_gap;
    const double ha = caption_top - views_top - gap_y - (2 * time_min_h + time_gap + px(135) + time_bottom);
    const double s = std::min(wa / (xr + zr), ha / (yr + zr));  // px per ft, the same in every view
    const double x0 = left + 0.5 * (wa - s * (xr + zr));
    const Rect side{x0, views_top, x0 + s * xr, views_top + s * yr};
    const Rect rear{side.x1 + gap_x, side.y0, side.x1 + gap_x + s * zr, side.y1};
    const Rect top{side.x0, side.y1 + gap_y, side.x1, side.y1 + gap_y + s * zr};
    const Rect info{rear.x0 - px(40), top.y0, rows.empty() ? right : std::max(rear.x1, right - table_w - table_gap),
                    top.y1};
    layout_ = {box, s, side, rear, top, info, {}, grown_until_s_};
    if (!rows.empty()) layout_.table = draw_table({right - table_w, side.y0 - px(30), right, top.y1 + px(60)}, rows);
    ViewPanel panels[3] = {
        {View::kSide, Axes(side, box.min().x(), box.max().x(), box.min().y(), box.max().y()),
         "Side view (from the right)", "AMA1, ARA1 (ft, forward)", "AMA2, ARA2 (ft, up)"},
        {View::kRear, Axes(rear, box.min().z(), box.max().z(), box.min().y(), box.max().y()),
         "Rear view (looking forward)", "AMA3, ARA3 (ft, right)", "AMA2, ARA2 (ft)"},
        {View::kTop, Axes(top, box.min().x(), box.max().x(), box.min().z(), box.max().z(), true),
         "Top view (from above)", "AMA1, ARA1 (ft, forward)", "AMA3, ARA3 (ft, right)"},
    };
    for (const auto& panel : panels) draw_view(panel, s);
    info_block(info, s);

    const double t_top = top.y1 + px(135);
    const double t_h = (caption_top - time_bottom - t_top - time_gap) / 2.0;
    const Rect force{left, t_top, right, t_top + t_h};
    const Rect direction{left, force.y1 + time_gap, right, force.y1 + time_gap + t_h};
    time_panels(force, direction);
  }

  void draw_view(const ViewPanel& panel, double px_per_ft) {
    const Axes& axes = panel.axes;
    // One step on both axes keeps the grid square (equal aspect): about one line per 100 px.
    const double step = nice_number(px(100) / px_per_ft, true);
    const auto regrid = [step](double lo, double hi) {
      Ticks t;
      t.step = step;
      t.decimals = std::max(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0);
      for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9; v += step)
        t.values.push_back(std::abs(v) < 1e-9 ? 0.0 : v);
      t.lo = lo;
      t.hi = hi;
      return t;
    };
    const Ticks xt = regrid(axes.x_lo(), axes.x_hi());
    const Ticks yt = regrid(axes.y_lo(), axes.y_hi());
    const AxisDecor decor{
        .title = panel.title, .x_label = panel.x_label, .y_label = panel.y_label, .x_ticks = xt, .y_ticks = yt};
    draw_grid(list_, axes, decor, style_);
    list_.set_clip(axes.frame());
    const auto to_px = [&](const Eigen::Vector3d& p_A) {
      const Eigen::Vector2d q = project(panel.view, p_A);
      return axes.to_px(q.x(), q.y());
    };
    if (aircraft_ != nullptr) {
      const auto& parts = silhouettes_.get(*aircraft_, panel.view);
      // Propeller disc first and paler: it is see-through in the report's drawings.
      for (int pass = 0; pass < 2; ++pass) {
        for (const auto& part : parts) {
          const bool prop = part.name.find("propeller") != std::string::npos;
          if (prop != (pass == 0)) continue;
          for (const auto& t : part.triangles) {
            list_.fill_triangle(axes.to_px(t[0].x(), t[0].y()), axes.to_px(t[1].x(), t[1].y()),
                                axes.to_px(t[2].x(), t[2].y()), prop ? kPropFill : kBodyFill);
          }
          for (const auto& e : part.outline) {
            list_.segment(axes.to_px(e[0].x(), e[0].y()), axes.to_px(e[1].x(), e[1].y()), px(1.6), kOutline);
          }
        }
      }
    }
    if (panel.view == View::kSide) {  // the seat-back rail, for orientation
      const Eigen::Vector3d u_A = model::rail_axis_A(sizes_);
      list_.segment(to_px(model::feet_point(Eigen::Vector3d::Zero(), u_A, sizes_)), to_px((4.0) * u_A), px(2.0),
                    rgb(0x7A6A50));
    }
    // Tracks.
    const std::size_t n = run_.history.rows();
    std::vector<Point> crew, rocket;
    crew.reserve(n);
    rocket.reserve(n);
    for (std::size_t r = 0; r < n; ++r) {
      const ScenePose p = track_.at_row(r);
      crew.push_back(to_px(p.p_AM_A));
      rocket.push_back(to_px(p.p_AR_A));
    }
    const Stroke rocket_stroke{.width_px = px(2.6), .color = kRocketColor, .dash = {px(14), px(8)}};
    const Stroke crew_stroke{.width_px = px(3.0), .color = kCrewColor};
    list_.polyline(rocket, rocket_stroke);
    list_.polyline(crew, crew_stroke);
    // Exit marks first, so their labels get the places next to their arrows.
    std::vector<Rect> labels;
    exit_marks(panel, rocket_stroke.color, labels, /*crew=*/false);
    exit_marks(panel, crew_stroke.color, labels, /*crew=*/true);
    // Bodies every 0.1 s, with the time beside the crewman.
    const auto& t = run_.history.column(model::Column::T);
    const TextStyle tstyle{.size_px = std::max(8, style_.tick_font_px - 4), .color = rgb(0x1A2F66)};
    const double t_end = t.back();
    for (int i = 0; i * kMarkInterval_s <= t_end + 1e-9; ++i) {
      const ScenePose p = track_.at_row(track_.row_at(i * kMarkInterval_s));
      // Rocket: an arrow from tail to nose.
      const Point tail = to_px(p.tail_A), nose = to_px(p.nose_A);
      list_.segment(tail, nose, px(2.2), kRocketColor);
      arrow_head(tail, nose, std::max(px(9), 0.55 * px_per_ft), kRocketColor);
      // Crewman: a stick figure head to feet with a chest tick and a head disc.
      const Point head = to_px(p.head_A), feet = to_px(p.feet_A);
      const Point chest = to_px(p.p_AM_A + 0.9 * (p.head_A - p.p_AM_A) / sizes_.head_ft * 1.0);
      const Point chest_fwd = to_px(p.p_AM_A + 0.9 * (p.head_A - p.p_AM_A) / sizes_.head_ft + 1.0 * p.m1_A);
      list_.segment(feet, head, px(2.4), kCrewColor);
      list_.segment(chest, chest_fwd, px(2.0), kCrewColor);
      list_.dot(head, std::max(px(3.5), 0.35 * px_per_ft), kCrewColor);
      // Label: try four spots around the head, keep the first that overlaps nothing.
      const std::string label = format_number(i * kMarkInterval_s, 1);
      const double off = std::max(px(8), 0.5 * px_per_ft);
      const Point spots[4] = {{head.x + off, head.y - off},
                              {head.x - off, head.y - off},
                              {head.x + off, head.y + 2 * off},
                              {head.x - off, head.y + 2 * off}};
      for (int k = 0; k < 4; ++k) {
        TextStyle ts = tstyle;
        ts.halign = (k % 2 == 0) ? HAlign::kLeft : HAlign::kRight;
        const Rect b = DrawList::text_box(text_, spots[k], label, ts).grown(px(2));
        if (!axes.frame().contains({b.x0, b.y0}) || !axes.frame().contains({b.x1, b.y1})) continue;
        if (std::any_of(labels.begin(), labels.end(), [&](const Rect& o) { return o.overlaps(b); })) continue;
        list_.fill_rect(b, rgb(0xFFFFFF, 190));
        list_.text(text_, spots[k], label, ts);
        labels.push_back(b);
        break;
      }
    }
    list_.clear_clip();
    draw_frame(list_, text_, axes, decor, style_);
  }

  void arrow_head(Point from, Point to, double size, Color color) {
    const double dx = to.x - from.x, dy = to.y - from.y;
    const double len = std::hypot(dx, dy);
    if (len < 1e-6) return;
    const double ux = dx / len, uy = dy / len;
    const Point base{to.x - ux * size, to.y - uy * size};
    const Point l{base.x - uy * size * 0.45, base.y + ux * size * 0.45};
    const Point r{base.x + uy * size * 0.45, base.y - ux * size * 0.45};
    list_.fill_triangle(to, l, r, color);
    list_.segment(to, l, px(1.2), color);  // antialiased edges on the filled head
    list_.segment(to, r, px(1.2), color);
    list_.segment(l, r, px(1.2), color);
  }

  /// Where a track leaves the window: an arrow on the edge pointing the way it went and the time.
  void exit_marks(const ViewPanel& panel, Color color, std::vector<Rect>& labels, bool crew) {
    const Axes& axes = panel.axes;
    const Eigen::AlignedBox2d win(Eigen::Vector2d(axes.x_lo(), axes.y_lo()), Eigen::Vector2d(axes.x_hi(), axes.y_hi()));
    const auto& t = run_.history.column(model::Column::T);
    double last_exit = -1.0;
    int marks = 0;
    Eigen::Vector2d prev;
    bool prev_in = false;
    for (std::size_t r = 0; r < run_.history.rows(); ++r) {
      const ScenePose p = track_.at_row(r);
      const Eigen::Vector2d q = project(panel.view, crew ? p.p_AM_A : p.p_AR_A);
      if (!q.allFinite()) continue;
      const bool in = win.contains(q);
      if (r > 0 && prev_in && !in && t[r] - last_exit > 0.1 && marks < 4) {
        const Eigen::Vector2d e = exit_point(prev, q, win);
        const Point tip = axes.to_px(e.x(), e.y());
        const Point back = axes.to_px(prev.x(), prev.y());
        const double dx = tip.x - back.x, dy = tip.y - back.y;
        const double len = std::max(std::hypot(dx, dy), 1e-9);
        const double size = px(22);
        const Point tail{tip.x - dx / len * size * 1.8, tip.y - dy / len * size * 1.8};
        list_.segment(tail, tip, px(3), color);
        arrow_head(tail, tip, size, color);
        const std::string label = fmt::format("{} s", format_number(t[r], 2));
        TextStyle ts{.size_px = std::max(8, style_.tick_font_px - 2),
                     .color = color,
                     .font = FontStyle::kBold,
                     .valign = VAlign::kMiddle};
        // Beside the arrow, inside the frame: left or right of a vertical arrow, above or below
        // a horizontal one; the first spot that overlaps no other label.
        const Point mid{0.5 * (tail.x + tip.x), 0.5 * (tail.y + tip.y)};
        const bool vertical = std::abs(dy) > std::abs(dx);
        const double off = px(16);
        std::vector<std::pair<Point, HAlign>> spots;
        for (int row = 0; row < 6; ++row) {
          if (vertical) {
            const double y = mid.y + (dy > 0 ? -1.0 : 1.0) * 1.3 * ts.size_px * row;
            spots.push_back({{mid.x + off, y}, HAlign::kLeft});
            spots.push_back({{mid.x - off, y}, HAlign::kRight});
          } else {
            const HAlign h = dx > 0 ? HAlign::kRight : HAlign::kLeft;
            const double step = (off + 0.3 * ts.size_px) + 1.3 * ts.size_px * row;
            spots.push_back({{tip.x, mid.y - step}, h});
            spots.push_back({{tip.x, mid.y + step}, h});
          }
        }
        Point anchor = spots[0].first;
        ts.halign = spots[0].second;
        Rect b = DrawList::text_box(text_, anchor, label, ts).grown(px(2));
        for (const auto& [spot, align] : spots) {
          TextStyle trial = ts;
          trial.halign = align;
          const Rect tb = DrawList::text_box(text_, spot, label, trial).grown(px(2));
          if (std::none_of(labels.begin(), labels.end(), [&](const Rect& o) { return o.overlaps(tb); })) {
            anchor = spot;
            ts = trial;
            b = tb;
            break;
          }
        }
        list_.fill_rect(b, rgb(0xFFFFFF, 215));
        list_.text(text_, anchor, label, ts);
        labels.push_back(b);
        last_exit = t[r];
        ++marks;
      }
      prev = q;
      prev_in = in;
    }
  }

  void info_block(const Rect& area, double px_per_ft) {
    const LegendEntry entries[3] = {
        {"Crewman CG (AMA); figure head to feet", {.width_px = px(3.0), .color = kCrewColor}},
        {"Rocket CG (ARA); arrow tail to nose", {.width_px = px(2.6), .color = kRocketColor, .dash = {px(14), px(8)}}},
        {"Aircraft (silhouette, A axes)", {.width_px = px(10), .color = kBodyFill}},
    };
    const Rect legend = draw_legend(list_, text_, {area.x1, area.y0}, entries, style_);
    const int size = style_.tick_font_px;
    const TextStyle ts{.size_px = size, .color = style_.text_color, .valign = VAlign::kTop};
    const double x = legend.x0;
    double y = legend.y1 + 0.8 * size;
    const auto line = [&](const std::string& s, FontStyle f = FontStyle::kRegular) {
      TextStyle st = ts;
      st.font = f;
      for (const auto& l : wrap_text(text_, s, size, area.x1 - x, f)) {
        if (y + size > area.y1) return;
        list_.text(text_, {x, y}, l, st);
        y += 1.3 * size;
      }
    };
    line(fmt::format("Bodies every {:.1f} s, labelled in s.", kMarkInterval_s));
    line(fmt::format("Views at one scale: 1 in = {:.1f} ft.", options_.dpi / px_per_ft));
    std::string win = fmt::format("Window: aircraft + {:g} ft", box_margin_ft());
    if (options_.window.mode == ViewWindow::Mode::kMargin)
      win = fmt::format("Window: aircraft + {:g} ft", options_.window.margin_ft);
    if (grown_until_s_ >= 0.0) {
      std::vector<std::string> why;
      if (box_exit_s_)
        why.push_back(
            fmt::format("leaving the aircraft + {:g} ft box ({} s)", box_margin_ft(), format_number(*box_exit_s_, 2)));
      if (over_fin_s_) why.push_back(fmt::format("passing over the fin ({} s)", format_number(*over_fin_s_, 2)));
      win += ", raised to show him " + why[0] + (why.size() > 1 ? " and " + why[1] : "");
    }
    win += ".";
    if (options_.window.mode == ViewWindow::Mode::kAuto) win = "Window: aircraft and both tracks.";
    line(win);
    line("An arrow marks where a track leaves the window, with the time.");
    if (aircraft_ == nullptr) line("No aircraft model: silhouettes not drawn.");
  }

  /// The right-hand column: the event times, then docs/model.md §10's figures.
  std::vector<OutcomeTableRow> table_rows() const {
    std::vector<OutcomeTableRow> rows;
    for (const auto& e : run_.summary.events) {
      if (e.name == "end" || e.name == "launch") continue;
      if (rows.empty()) rows.push_back({"Events", "", "at s", true});
      rows.push_back({e.name, "", format_number(e.t_s, 3)});
    }
    for (auto& r : outcome_table(run_.summary.outcome)) rows.push_back(std::move(r));
    return rows;
  }

  int table_font() const { return std::max(8, style_.tick_font_px - 2); }

  /// Label, value and time columns, each as wide as its widest cell, with a gap between.
  std::array<double, 3> table_columns(const std::vector<OutcomeTableRow>& rows) const {
    std::array<double, 3> w{0.0, 0.0, 0.0};
    const int size = table_font();
    for (const auto& r : rows) {
      const FontStyle f = r.heading ? FontStyle::kBold : FontStyle::kRegular;
      if (!r.heading) w[0] = std::max(w[0], static_cast<double>(text_.measure(r.label, size, f)));
      w[1] = std::max(w[1], static_cast<double>(text_.measure(r.value, size, f)));
      w[2] = std::max(w[2], static_cast<double>(text_.measure(r.time, size, f)));
    }
    // A heading may reach into the value column, short of its own column head.
    for (const auto& r : rows) {
      if (!r.heading) continue;
      const double reach = text_.measure(r.label, size, FontStyle::kBold) + px(16) +
                           text_.measure(r.value, size, FontStyle::kBold) - (px(24) + w[1]);
      w[0] = std::max(w[0], reach);
    }
    return w;
  }
  double table_width(const std::vector<OutcomeTableRow>& rows) const {
    const auto w = table_columns(rows);
    return w[0] + w[1] + w[2] + 2.0 * px(24);
  }

  /// The outcome table in `area` from its top; values and times right-aligned in their columns,
  /// a rule under each heading. Returns the box it took.
  Rect draw_table(const Rect& area, const std::vector<OutcomeTableRow>& rows) {
    const int size = table_font();
    const auto w = table_columns(rows);
    const double x_value = area.x0 + w[0] + px(24) + w[1], x_time = area.x1;
    const double line_h = 1.3 * size;
    double y = area.y0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      if (r.heading && i > 0) y += 0.45 * size;
      if (y + line_h > area.y1) break;
      TextStyle ts{.size_px = size,
                   .color = style_.text_color,
                   .font = r.heading ? FontStyle::kBold : FontStyle::kRegular,
                   .valign = VAlign::kTop};
      if (r.alert) ts.color = rgb(0xB01E1E);
      list_.text(text_, {area.x0, y}, r.label, ts);
      TextStyle right_aligned = ts;
      right_aligned.halign = HAlign::kRight;
      list_.text(text_, {x_value, y}, r.value, right_aligned);
      list_.text(text_, {x_time, y}, r.time, right_aligned);
      y += line_h;
      if (r.heading) list_.segment({area.x0, y - 0.1 * size}, {area.x1, y - 0.1 * size}, px(1.2), rgb(0x909090));
    }
    if (run_.summary.outcome.is_v2()) {  // how to read the distances
      y += 0.4 * size;
      const TextStyle note{.size_px = std::max(8, size - 2), .color = rgb(0x505050), .valign = VAlign::kTop};
      for (const auto& l : wrap_text(text_,
                                     "Distances signed, negative for penetration; \u2014: null (no egress, or the "
                                     "instant never came).",
                                     note.size_px, area.width())) {
        if (y + line_h > area.y1) break;
        list_.text(text_, {area.x0, y}, l, note);
        y += 1.3 * note.size_px;
      }
    }
    return {area.x0, area.y0, area.x1, y};
  }

  void time_panels(const Rect& force, const Rect& direction) {
    const auto& t = run_.history.column(model::Column::T);
    const Ticks xt = loose_ticks(t.front(), t.back(), 8);
    std::vector<std::pair<std::string, double>> events;
    for (const char* name : {"deploy", "ignition", "emergence", "burnout", "release"}) {
      if (const auto te = run_.summary.event(name)) events.emplace_back(name, *te);
    }
    // Force.
    {
      double lo = 0.0, hi = 1.0;
      for (const char* c : {"GEES", "GMM1", "GMM2", "GMM3"}) {
        for (const double v : run_.history.column(c)) {
          if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
          }
        }
      }
      const Ticks yt = loose_ticks(lo, hi, 6);
      const Axes axes(force, xt.lo, xt.hi, yt.lo, yt.hi);
      const AxisDecor decor{
          .title = "Specific force on the crewman, crewman axes", .y_label = "g", .x_ticks = xt, .y_ticks = yt};
      draw_grid(list_, axes, decor, style_);
      draw_event_markers(list_, text_, axes, events, style_);
      const std::array<LegendEntry, 4> series = {
          LegendEntry{"GEES (magnitude)", {.width_px = px(3.2), .color = rgb(0x111111)}},
          LegendEntry{"GMM1 (chest)", {.width_px = px(2.2), .color = rgb(0x1F77B4), .dash = {px(12), px(6)}}},
          LegendEntry{"GMM2 (foot to head)", {.width_px = px(2.2), .color = rgb(0xD62728)}},
          LegendEntry{"GMM3 (right)", {.width_px = px(2.2), .color = rgb(0x2CA02C), .dash = {px(4), px(5)}}},
      };
      const char* cols[4] = {"GEES", "GMM1", "GMM2", "GMM3"};
      for (int i = 3; i >= 0; --i)
        plot_series(list_, axes, t, run_.history.column(cols[i]), series[static_cast<std::size_t>(i)].stroke);
      std::array<LegendAvoid, 4> ys{};
      for (std::size_t i = 0; i < ys.size(); ++i) ys[i].y = run_.history.column(cols[i]);
      draw_legend(list_, text_, legend_place(axes, legend_size(text_, series, style_), px(10), t, ys), series, style_);
      draw_frame(list_, text_, axes, decor, style_);
    }
    // Direction.
    {
      double lo = -180.0, hi = 180.0;
      for (const char* c : {"GMMV", "GMMB"}) {
        for (const double v : run_.history.column(c)) {
          if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
          }
        }
      }
      Ticks yt;
      if (lo >= -180.0 && hi <= 180.0) {
        yt.lo = -180.0;
        yt.hi = 180.0;
        yt.step = 60.0;
        yt.decimals = 0;
        yt.values = {-180, -120, -60, 0, 60, 120, 180};
      } else {
        yt = loose_ticks(lo, hi, 6);
      }
      const Axes axes(direction, xt.lo, xt.hi, yt.lo, yt.hi);
      const AxisDecor decor{.title = "Direction of the force",
                            .x_label = "T (s after launch)",
                            .y_label = "deg",
                            .x_ticks = xt,
                            .y_ticks = yt};
      draw_grid(list_, axes, decor, style_);
      draw_event_markers(list_, text_, axes, events, style_);
      const std::array<LegendEntry, 2> series = {
          LegendEntry{"GMMV (from the foot-to-head axis)", {.width_px = px(3.0), .color = rgb(0x111111)}},
          LegendEntry{"GMMB (in the chest-right plane, from chest)",
                      {.width_px = px(2.2), .color = rgb(0x9467BD), .dash = {px(12), px(6)}}},
      };
      plot_series(list_, axes, t, run_.history.column(model::Column::GMMB), series[1].stroke, 180.0);
      plot_series(list_, axes, t, run_.history.column(model::Column::GMMV), series[0].stroke);
      const std::array<LegendAvoid, 2> ys = {LegendAvoid{run_.history.column(model::Column::GMMV)},
                                             LegendAvoid{run_.history.column(model::Column::GMMB), 180.0}};
      draw_legend(list_, text_, legend_place(axes, legend_size(text_, series, style_), px(10), t, ys), series, style_);
      draw_frame(list_, text_, axes, decor, style_);
    }
  }

  TextEngine& text_;
  const RunData& run_;
  const assets::Model* aircraft_;
  SilhouetteCache& silhouettes_;
  const SheetOptions& options_;
  PlotStyle style_;
  double k_;
  int width_, height_;
  SceneTrack track_;
  BodySizes sizes_;
  DrawList list_;
  double grown_until_s_ = -1.0;
  std::optional<double> box_exit_s_, over_fin_s_;  ///< what the window was raised for
  ResultSheetLayout layout_{};
};

}  // namespace

std::vector<OutcomeTableRow> outcome_table(const Outcome& o) {
  std::vector<OutcomeTableRow> rows;
  if (!o.is_v2()) return rows;
  rows.push_back({"Least distance, by part", "ft", "at s", true});
  for (const auto& p : o.parts) rows.push_back({p.part, ft(p.min_ft), at_s(p.t_s)});
  rows.push_back({"envelope (CG to hull)", ft(o.envelope_ft), at_s(o.envelope_t_s)});
  rows.push_back({"Misalignment", "deg", "at s", true});
  rows.push_back({"line to rail, taut", ft(o.misalignment.at_taut_deg, 1),
                  o.misalignment.at_taut_deg && o.snatch ? at_s(o.snatch->t_s) : ""});
  rows.push_back({"line to rail, emergence", ft(o.misalignment.at_emergence_deg, 1),
                  o.misalignment.at_emergence_deg ? at_s(o.emergence_s) : ""});
  rows.push_back({"aircraft rotation", ft(o.misalignment.aircraft_rotation_deg, 1), ""});
  rows.push_back({"Snatch and pull", "", "at s", true});
  const Outcome::Snatch sn = o.snatch.value_or(Outcome::Snatch{});
  rows.push_back({"snatch peak GEES", with_unit(sn.peak_g, 1, "g"), at_s(sn.peak_t_s)});
  rows.push_back({"snatch tension", with_unit(sn.peak_tension_lbf, 0, "lbf"), ""});
  rows.push_back({"snatch \u0394v to rocket", with_unit(sn.dv_ft_s, 1, "ft/s"), ""});
  const Outcome::Tow tow = o.tow.value_or(Outcome::Tow{});
  rows.push_back({"pull, mean GMM2", with_unit(tow.mean_gmm2_g, 1, "g"),
                  tow.from_s && tow.to_s
                      ? fmt::format("{}\u2013{}", format_number(*tow.from_s, 2), format_number(*tow.to_s, 2))
                      : ""});
  rows.push_back({"Recontact after box exit", "", "at s", true});
  if (o.recontact) {
    const auto& rc = *o.recontact;
    rows.push_back({"late strike", rc.late_strike ? (*rc.late_strike ? "YES" : "no") : std::string(kDash), at_s(rc.t_s),
                    false, rc.late_strike.value_or(false)});
    rows.push_back(
        {"least" + (rc.part.empty() ? std::string() : " (" + rc.part + ")"), with_unit(rc.min_ft, 2, "ft"), ""});
  } else {
    rows.push_back({"late strike", o.has("recontact") ? "no (none)" : std::string(kDash), ""});
  }
  return rows;
}

std::span<const model::Column> result_sheet_columns() { return kColumns; }

ResultSheetLayout FigureMaker::result_sheet_layout(const RunData& run, const assets::Model* aircraft,
                                                   const SheetOptions& options) {
  run.history.require(kColumns, "the result sheet");
  SheetPainter painter(*text_, run, aircraft, options, silhouettes_);
  painter.paint();
  return painter.layout();
}

Figure FigureMaker::result_sheet(const RunData& run, const assets::Model* aircraft, const SheetOptions& options) {
  if (!(options.dpi >= 50.0 && options.dpi <= 600.0)) {
    throw InputError("", "dpi", fmt::format("{} is out of range (50 to 600)", options.dpi));
  }
  run.history.require(kColumns, "the result sheet");
  Figure fig;
  fig.warnings = run.warnings;
  if (aircraft == nullptr) fig.warnings.push_back("no aircraft model: the views have no silhouettes");
  SheetPainter painter(*text_, run, aircraft, options, silhouettes_);
  painter.paint();
  fig.image =
      draw(painter.list(), {.width_px = painter.width(), .height_px = painter.height(), .samples = options.samples});
  fig.metadata = {
      {"Software", fmt::format("tres {}", version())},
      {"Title", fmt::format("Simulation Results, Condition {}", run.condition())},
      {"tres_version", run.summary.tres_version.empty() ? std::string(version()) : run.summary.tres_version},
      {"scenario_hash", run.summary.scenario_hash},
      {"condition", run.condition()},
      {"figure", options.figure ? std::to_string(*options.figure) : ""},
      {"stack_fingerprint", fingerprint()},
  };
  return fig;
}

}  // namespace tres::render
