#pragma once
// The pipeline: one scenario from file to judged result: simulate, turn the history into the
// judgement's track, judge (docs/model.md §10), and build the summary's `outcome`. Its own module,
// below the report, the sweeps and the command line, which all use it, so all three judge alike
// and none depends on another for it.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "tres/judge/clearance.hpp"
#include "tres/judge/forces.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

namespace tres::pipeline {

/// What judging needs that is the same for every run: the aircraft's surfaces (built once).
class Judge {
 public:
  /// Loads the committed aircraft model (assets/models/aircraft.gltf).
  Judge();
  explicit Judge(const assets::Model& aircraft);
  /// Surfaces built before (or read from the model's copy, cli/model_cache.cpp).
  explicit Judge(judge::AircraftSurfaces surfaces);
  [[nodiscard]] const judge::AircraftSurfaces& surfaces() const noexcept { return *surfaces_; }
  [[nodiscard]] Eigen::AlignedBox3d box_A() const { return surfaces_->bounds_ft(); }

 private:
  std::shared_ptr<const judge::AircraftSurfaces> surfaces_;
};

struct Outcome {
  bool extracted = false, clear = false, success = false;
  judge::ClearanceResult clearance;
  judge::ForceResult forces;
  nlohmann::ordered_json json;  ///< summary.json's `outcome`
  std::string text;             ///< the sheet's outcome line
};

/// The judgement's view of a history: poses relative to the aircraft, A axes.
[[nodiscard]] judge::Track track_from_history(const sim::History& h, const sim::RunResult& r);
[[nodiscard]] judge::BodySizes body_sizes(const sim::Parameters& p);
[[nodiscard]] judge::Rules judge_rules(const sim::Parameters& p);

[[nodiscard]] Outcome judge_run(const Judge& judge, const sim::Scenario& s, const sim::RunResult& r);

struct JudgedRun {
  sim::RunResult result;
  Outcome outcome;
};
/// Simulates with the aircraft's bounding box from the judge's model, then judges.
[[nodiscard]] JudgedRun run_and_judge(const Judge& judge, const sim::Scenario& s, sim::RunOptions options);

}  // namespace tres::pipeline
