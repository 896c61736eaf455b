// What both sheets share: the FigureMaker, text wrapping, condition lists, --window.
#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/huge_page_heap.hpp"
#include "tres/render/sheets.hpp"

namespace tres::render {

namespace {

/// Set at exit before Mesa tears itself down. Mesa registers its exit handlers when the first
/// context is made, which for a FigureMaker with static storage (a test's shared one) is now
/// after that FigureMaker's destructor was registered, so the destructor would run after them
/// and reach a torn-down Mesa (it crashed in OSMesaMakeCurrent). The handler setting this is
/// registered after the first context, so it runs before Mesa's; a FigureMaker destroyed after
/// it leaves its context to the operating system, kept reachable by leave_at_exit() so that a
/// leak checker does not count it. (This assumes Mesa registers its handlers by the time the
/// first context and program are made; the 3-D program, compiled later, registers none.)
std::atomic<bool> g_exiting{false};

/// Renderers left to the operating system at exit (see g_exiting): never destroyed.
void leave_at_exit(std::unique_ptr<Renderer> renderer) {
  static std::mutex mutex;
  static auto* const left = new std::vector<std::unique_ptr<Renderer>>();  // NOLINT: deliberately never freed
  const std::lock_guard lock(mutex);
  left->push_back(std::move(renderer));
}

/// FigureMaker's worker: the renderer made on this thread and released from it.
std::unique_ptr<Renderer> start_renderer() {
  // Mesa allocates 6.6 MB while making the context and program: on huge pages, not 1,700 faults.
  prepare_heap_for(std::size_t{12} << 20);
  auto renderer = std::make_unique<Renderer>();
  static const int registered = std::atexit([] { g_exiting = true; });
  (void)registered;
  renderer->release_context();  // bound again by whichever thread draws
  return renderer;
}

}  // namespace

FigureMaker::FigureMaker()
    : starting_(std::async(std::launch::async, start_renderer)), text_(std::make_unique<TextEngine>()) {}

FigureMaker::FigureMaker(std::unique_ptr<Renderer> renderer, std::unique_ptr<TextEngine> text)
    : renderer_(std::move(renderer)), text_(std::move(text)) {
  if (!renderer_) throw InternalError("FigureMaker: no renderer");
}

FigureMaker::~FigureMaker() {
  try {
    (void)started();  // the worker is joined either way; the context goes with renderer_
  } catch (...) {     // NOLINT(bugprone-empty-catch): nothing was drawn, so nothing was lost
  }
  if (g_exiting && renderer_) leave_at_exit(std::move(renderer_));
}

Renderer& FigureMaker::started() const {
  if (starting_.valid()) {
    try {
      renderer_ = starting_.get();
    } catch (...) {
      failed_ = std::current_exception();  // a future gives its exception once; every later call gets it too
    }
  }
  if (failed_) std::rethrow_exception(failed_);
  return *renderer_;
}

image::Image FigureMaker::draw(const DrawList& list, const RenderOptions& options) {
  image::Image out;
  if (options.width_px > 0 && options.height_px > 0) {
    out.width = options.width_px;
    out.height = options.height_px;
    image::resize_for_overwrite(
        out.rgba, 4 * static_cast<std::size_t>(options.width_px) * static_cast<std::size_t>(options.height_px));
  }
  started().render_into(out, {}, {}, list, text_->atlas(), options);
  return out;
}

const std::string& FigureMaker::fingerprint() const {
  if (fingerprint_.empty()) fingerprint_ = stack_fingerprint(started(), *text_);
  return fingerprint_;
}

void FigureMaker::stamp_warning(Figure& fig, std::span<const std::string> lines) {
  if (lines.empty() || fig.image.empty()) return;
  const int size_px = std::max(12, fig.image.width / 70);
  std::vector<std::string> wrapped;
  for (const auto& l : lines) {
    for (auto& w : wrap_text(*text_, l, size_px, 0.96 * fig.image.width, FontStyle::kBold))
      wrapped.push_back(std::move(w));
  }
  const double line_px = 1.4 * size_px;
  const int band =
      std::min(fig.image.height, static_cast<int>(std::ceil(line_px * (static_cast<double>(wrapped.size()) + 0.6))));
  DrawList list;
  list.fill_rect({0.0, 0.0, static_cast<double>(fig.image.width), static_cast<double>(band)}, rgb(0xB00000));
  for (std::size_t i = 0; i < wrapped.size(); ++i) {
    list.text(*text_, {0.02 * fig.image.width, line_px * (static_cast<double>(i) + 1.0)}, wrapped[i],
              {.size_px = size_px, .color = rgb(0xFFFFFF), .font = FontStyle::kBold});
  }
  const image::Image strip = draw(list, {.width_px = fig.image.width, .height_px = band});
  std::copy(strip.rgba.begin(), strip.rgba.end(), fig.image.rgba.begin());  // the top `band` rows
  std::string all;
  for (const auto& l : lines) all += (all.empty() ? "" : "\n") + l;
  fig.metadata["warning"] = all;
}

ViewWindow parse_window(std::string_view text) {
  if (text == "aircraft") return {};
  if (text == "auto") return {ViewWindow::Mode::kAuto, 10.0};
  std::string_view number = text;
  if (number.ends_with("ft")) number.remove_suffix(2);
  double ft = 0.0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), ft);
  if (ec != std::errc() || end != number.data() + number.size() || !(ft >= 0.0) || ft > 100000.0) {
    throw InputError("", "window", fmt::format("'{}' is not auto, aircraft or a length in ft (e.g. 40 or 40ft)", text));
  }
  return {ViewWindow::Mode::kMargin, ft};
}

std::string condition_list(std::span<const std::string> conditions) {
  if (conditions.empty()) return "";
  if (conditions.size() == 1) return "No. " + conditions[0];
  // Whole numbers in a run of three or more: "2 through 5" as the report writes it.
  bool consecutive = conditions.size() >= 3;
  for (std::size_t i = 0; consecutive && i < conditions.size(); ++i) {
    int n = 0;
    const auto& c = conditions[i];
    const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), n);
    int prev = 0;
    if (i > 0) std::from_chars(conditions[i - 1].data(), conditions[i - 1].data() + conditions[i - 1].size(), prev);
    consecutive = ec == std::errc() && end == c.data() + c.size() && (i == 0 || n == prev + 1);
  }
  if (consecutive) return fmt::format("Nos. {} through {}", conditions.front(), conditions.back());
  if (conditions.size() == 2) return fmt::format("Nos. {} and {}", conditions[0], conditions[1]);
  std::string out = "Nos. ";
  for (std::size_t i = 0; i + 1 < conditions.size(); ++i) out += conditions[i] + ", ";
  return out + "and " + conditions.back();
}

std::vector<std::string> wrap_text(TextEngine& text, std::string_view utf8, int size_px, double max_width_px,
                                   FontStyle style) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t pos = 0;
  while (pos <= utf8.size()) {
    const std::size_t space = utf8.find(' ', pos);
    const std::string_view word =
        utf8.substr(pos, space == std::string_view::npos ? std::string_view::npos : space - pos);
    const std::string candidate = line.empty() ? std::string(word) : line + " " + std::string(word);
    if (!line.empty() && text.measure(candidate, size_px, style) > max_width_px) {
      lines.push_back(line);
      line = std::string(word);
    } else {
      line = candidate;
    }
    if (space == std::string_view::npos) break;
    pos = space + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace tres::render
