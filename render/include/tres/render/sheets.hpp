#pragma once
// The report's figures drawn from run directories:
//  - the five-panel result sheet (Figs. 10-40): side, rear and top views of the crewman's and
//    rocket's trajectories relative to the aircraft at true, equal scale with the aircraft's
//    silhouettes; the force on the crewman (GEES, GMM1-3) and its direction (GMMV, GMMB) vs time;
//  - the flight-condition sheet (Figs. 2-9): airspeed, altitude, THAV/THAB/THAR unwrapped and
//    WA1-3 vs time for a group of conditions.
// Page 8.5 x 11 in at `dpi` (1700 x 2200 px at 200 dpi).
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tres/assets/model.hpp"
#include "tres/image/image.hpp"
#include "tres/render/renderer.hpp"
#include "tres/render/run_data.hpp"

namespace tres::render {

/// The trajectory views' window. kAircraft: the aircraft's bounding box grown by 10 ft on
/// every side (tracks that leave it are clipped, with an arrow and the time they left).
/// kAuto: that box grown to hold both tracks. kMargin: the aircraft box grown by margin_ft.
struct ViewWindow {
  enum class Mode { kAircraft, kAuto, kMargin } mode = Mode::kAircraft;
  double margin_ft = 10.0;
};
/// Parses --window: "aircraft", "auto", or a length in ft ("40", "40ft"). Throws tres::InputError.
[[nodiscard]] ViewWindow parse_window(std::string_view text);

struct SheetOptions {
  double dpi = 200.0;
  std::optional<int> figure{}; ///< the report's figure number, printed in the caption
  ViewWindow window{};
  int samples = 1;             ///< 1: analytic antialiasing; 4: MSAA (slower, for comparison)
};

struct Figure {
  image::Image image;
  image::Metadata metadata;        ///< tres version, scenario hash, figure, fingerprint, ...
  std::vector<std::string> warnings;
};

/// Owns the GL context and the fonts; make one and draw many figures with it.
class FigureMaker {
 public:
  FigureMaker();
  explicit FigureMaker(std::unique_ptr<Renderer> renderer, std::unique_ptr<TextEngine> text);
  ~FigureMaker();

  /// `aircraft` may be null: the views are drawn without silhouettes and a warning is added.
  [[nodiscard]] Figure result_sheet(const RunData& run, const assets::Model* aircraft, const SheetOptions& options);
  [[nodiscard]] Figure conditions_sheet(std::span<const RunData> runs, const SheetOptions& options);

  /// Draws `lines` in a red band across the top of `fig` (a damaged or unverified run directory,
  /// docs/reliability.md) and records them in its metadata ("warning").
  void stamp_warning(Figure& fig, std::span<const std::string> lines);

  [[nodiscard]] const std::string& fingerprint() const noexcept { return fingerprint_; }
  [[nodiscard]] Renderer& renderer() noexcept { return *renderer_; }
  [[nodiscard]] TextEngine& text() noexcept { return *text_; }

 private:
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<TextEngine> text_;
  std::string fingerprint_;
};

/// Columns each sheet needs (an absent one is an InputError naming history.csv).
[[nodiscard]] std::span<const std::string_view> result_sheet_columns();
[[nodiscard]] std::span<const std::string_view> conditions_sheet_columns();

/// "Nos. 1, 22, and 23", "Nos. 2 through 5", "No. 17", "Nos. 20 and 21".
[[nodiscard]] std::string condition_list(std::span<const std::string> conditions);
/// Breaks `text` into lines no wider than `max_width_px`, at spaces.
[[nodiscard]] std::vector<std::string> wrap_text(TextEngine& text, std::string_view utf8, int size_px,
                                                 double max_width_px, FontStyle style = FontStyle::kRegular);

}  // namespace tres::render
