#pragma once
// The report's figures drawn from run directories:
//  - the five-panel result sheet (Figs. 10-40): side, rear and top views of the crewman's and
//    rocket's trajectories relative to the aircraft at true, equal scale with the aircraft's
//    silhouettes; the force on the crewman (GEES, GMM1-3) and its direction (GMMV, GMMB) vs time;
//  - the flight-condition sheet (Figs. 2-9): airspeed, altitude, THAV/THAB/THAR unwrapped and
//    WA1-3 vs time for a group of conditions.
// Page 8.5 x 11 in at `dpi` (1700 x 2200 px at 200 dpi).
#include <exception>
#include <future>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "tres/assets/model.hpp"
#include "tres/image/image.hpp"
#include "tres/render/draw_list.hpp"
#include "tres/render/renderer.hpp"
#include "tres/render/run_data.hpp"
#include "tres/render/silhouette.hpp"

namespace tres::render {

/// The trajectory views' window. kAircraft: the aircraft's bounding box grown by BOX_MARGIN
/// (10 ft) on every side, the judge's grown box (docs/model.md §10), raised at the common scale to
/// hold the crewman's figure until he has left that box (events.box_exit) and passed aft of the
/// fin tip's leading edge, whichever is later, up to twice its height (tracks that leave it are
/// clipped, with an arrow and the time they left). kAuto: that box grown to hold both tracks.
/// kMargin: the aircraft box grown by margin_ft, raised the same way.
struct ViewWindow {
  enum class Mode { kAircraft, kAuto, kMargin } mode = Mode::kAircraft;
  double margin_ft = 10.0;
};
/// Parses --window: "aircraft", "auto", or a length in ft ("40", "40ft"). Throws tres::InputError.
[[nodiscard]] ViewWindow parse_window(std::string_view text);

struct SheetOptions {
  double dpi = 200.0;
  std::optional<int> figure{};  ///< the report's figure number, printed in the caption
  ViewWindow window{};
  int samples = 1;  ///< 1: analytic antialiasing; 4: MSAA (slower, for comparison)
};

/// A row of the result sheet's outcome table: a heading (bold, its value and time cells the
/// column heads) or a figure, its value and its time; "—" where summary.json has null.
struct OutcomeTableRow {
  std::string label, value, time;
  bool heading = false;
  bool alert = false;  ///< drawn in red: a late strike
};
/// The outcome table (docs/model.md §10): the least distance to each of the seven judged parts and
/// the envelope, the misalignment angles, the snatch and the pull, the recontact and its
/// late-strike flag. Empty when the outcome has no format-2 figures (older runs).
[[nodiscard]] std::vector<OutcomeTableRow> outcome_table(const Outcome& outcome);

/// Where the result sheet puts things, and what its trajectory views show.
struct ResultSheetLayout {
  Eigen::AlignedBox3d window_A;  ///< the views' extent, A axes, ft (side: x and y; rear: z and y; top: x and z)
  double px_per_ft = 0.0;        ///< the one scale of the three views
  Rect side, rear, top;          ///< the views' frames, px
  Rect info;                     ///< legend and notes (the fourth quadrant)
  Rect table;                    ///< the right-hand column: event times and the outcome table (zero-sized when empty)
  double grown_until_s = -1.0;   ///< the window's top holds his figure up to this instant (< 0: not grown)
};

struct Figure {
  image::Image image;
  image::Metadata metadata;  ///< tres version, scenario hash, figure, fingerprint, ...
  std::vector<std::string> warnings;
};

/// Owns the GL context and the fonts; make one and draw many figures with it.
///
/// The default constructor loads the fonts at once and starts the GL context on a worker
/// thread: opening OSMesa (and with it LLVM), creating the context and compiling the program
/// take about 100 ms, which a cold `tres plot sheet` spends reading the run and laying the
/// sheet out instead of waiting. The first call that draws (or asks for the renderer or the
/// fingerprint) waits for the worker; it and every later one rethrow what the worker threw (no
/// OSMesa, no context).
/// Not for use from two threads at once. A FigureMaker with static storage (one shared by a
/// test program) must be given its renderer with the two-argument constructor: Mesa registers
/// its exit handlers when the first context is made, and they must be registered before that
/// FigureMaker's destructor is, or the destructor may run after Mesa has torn itself down
/// (g_exiting in figure_maker.cpp covers a worker that finished before exit, not one still
/// running then).
class FigureMaker {
 public:
  FigureMaker();
  explicit FigureMaker(std::unique_ptr<Renderer> renderer, std::unique_ptr<TextEngine> text);
  FigureMaker(const FigureMaker&) = delete;
  FigureMaker& operator=(const FigureMaker&) = delete;
  ~FigureMaker();

  /// `aircraft` may be null: the views are drawn without silhouettes and a warning is added.
  [[nodiscard]] Figure result_sheet(const RunData& run, const assets::Model* aircraft, const SheetOptions& options);
  /// The result sheet's layout without drawing it (for tests and tools).
  [[nodiscard]] ResultSheetLayout result_sheet_layout(const RunData& run, const assets::Model* aircraft,
                                                      const SheetOptions& options);
  [[nodiscard]] Figure conditions_sheet(std::span<const RunData> runs, const SheetOptions& options);

  /// Draws `lines` in a red band across the top of `fig` (a damaged or unverified run directory,
  /// docs/reliability.md) and records them in its metadata ("warning").
  void stamp_warning(Figure& fig, std::span<const std::string> lines);

  /// `list` drawn at the options' size with the fonts' atlas. The image's pages are touched
  /// before waiting for the worker (a 1700 x 2200 page is 15 MB of fresh memory, 10-20 ms of
  /// page faults here), so a cold sheet pays for them while the context is still being made.
  [[nodiscard]] image::Image draw(const DrawList& list, const RenderOptions& options);

  [[nodiscard]] const std::string& fingerprint() const;
  [[nodiscard]] Renderer& renderer() { return started(); }
  [[nodiscard]] TextEngine& text() noexcept { return *text_; }

 private:
  /// The renderer, once the worker has made it (waits for it the first time).
  Renderer& started() const;

  // The worker is started first (members are made in this order), then the fonts are loaded.
  mutable std::future<std::unique_ptr<Renderer>> starting_;  ///< valid until the renderer is taken from it
  mutable std::unique_ptr<Renderer> renderer_;
  mutable std::exception_ptr failed_;  ///< what the worker threw, rethrown by every call that needs the renderer
  std::unique_ptr<TextEngine> text_;
  mutable std::string fingerprint_;  ///< stack_fingerprint, made on first use
  SilhouetteCache silhouettes_;      ///< the aircraft's views, drawn on every result sheet
};

/// Columns each sheet needs (an absent one is an InputError naming history.csv).
[[nodiscard]] std::span<const model::Column> result_sheet_columns();
[[nodiscard]] std::span<const model::Column> conditions_sheet_columns();

/// "Nos. 1, 22, and 23", "Nos. 2 through 5", "No. 17", "Nos. 20 and 21".
[[nodiscard]] std::string condition_list(std::span<const std::string> conditions);
/// Breaks `text` into lines no wider than `max_width_px`, at spaces.
[[nodiscard]] std::vector<std::string> wrap_text(TextEngine& text, std::string_view utf8, int size_px,
                                                 double max_width_px, FontStyle style = FontStyle::kRegular);

}  // namespace tres::render
