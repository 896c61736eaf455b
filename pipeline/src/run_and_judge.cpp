#include "tres/pipeline/run_and_judge.hpp"

#include <fmt/format.h>

#include "tres/assets/model.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/crewman.hpp"
#include "tres/sim/rotation.hpp"

namespace tres::pipeline {

using sim::History;

Judge::Judge() : Judge(assets::load_aircraft()) {}
Judge::Judge(const assets::Model& aircraft) : surfaces_(std::make_shared<judge::AircraftSurfaces>(aircraft)) {}
Judge::Judge(judge::AircraftSurfaces surfaces)
    : surfaces_(std::make_shared<judge::AircraftSurfaces>(std::move(surfaces))) {}

judge::BodySizes body_sizes(const sim::Parameters& p) {
  judge::BodySizes b;
  static_cast<model::BodySizes&>(b) = sim::body_sizes(p);  // the bodies as the simulation has them
  b.box_margin_ft = p.BOX_MARGIN;
  b.clear_margin_ft = p.CLEAR_MARGIN;
  return b;
}

judge::Rules judge_rules(const sim::Parameters& p) {
  judge::Rules r;
  r.horizon = p.JUDGE_HORIZON == sim::JudgeHorizon::end ? judge::Horizon::end : judge::Horizon::exit;
  r.chimney_height_ft = p.CHIMNEY_HEIGHT;
  r.snatch_window_s = p.SNATCH_WINDOW;
  r.thrust_rise_s = p.TTB;
  return r;
}

judge::Track track_from_history(const History& h, const sim::RunResult& r) {
  using namespace sim;
  judge::Track track;
  track.samples.reserve(h.rows.size());
  for (const auto& row : h.rows) {
    judge::PoseSample s;
    s.t_s = row[T];
    const Quat q_EA(R_EA_from_angles(row[THAB] * kDegToRad, row[THAV] * kDegToRad, row[THAR] * kDegToRad));
    const Quat q_EM(row[QM0], row[QM1], row[QM2], row[QM3]);
    const Quat q_ER(row[QR0], row[QR1], row[QR2], row[QR3]);
    s.p_AM_A = Vec3(row[AMA1], row[AMA2], row[AMA3]);
    s.p_AR_A = Vec3(row[ARA1], row[ARA2], row[ARA3]);
    s.q_AM = (q_EA.conjugate() * q_EM).normalized();
    s.q_AR = (q_EA.conjugate() * q_ER).normalized();
    s.q_EA = q_EA;
    s.v_EM_E = Vec3(row[DPM1], row[DPM2], row[DPM3]);
    s.tension_lbf = row[TENSION];
    s.line_attached = row[LINE] < 1.5;
    s.gmm_g = Vec3(row[GMM1], row[GMM2], row[GMM3]);
    s.gmm2_g = row[GMM2];
    s.gees_g = row[GEES];
    track.samples.push_back(s);
  }
  track.emergence_s = r.events.emergence;
  track.release_s = r.events.release;
  track.deploy_s = r.events.deploy;
  track.ignition_s = r.events.ignition;
  track.burnout_s = r.events.burnout;
  track.box_exit_s = r.events.box_exit;
  track.rail_travel_max_ft = r.rail_travel_max_ft;
  return track;
}

namespace {

using Json = nlohmann::ordered_json;

Json opt(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }
Json peak(const judge::Peak& p, const char* value_key, const char* t_key) {
  return {{value_key, p.value}, {t_key, p.t_s}};
}
Json approach(const std::optional<judge::Approach>& a) {
  if (!a) return nullptr;
  return {{"min_ft", a->at.distance_ft}, {"t_s", a->t_s}};
}
/// Three keys of one minimum: "<prefix>_ft", "<prefix>_t_s", "<prefix>_part".
void put_approach(Json& j, const std::string& prefix, const std::optional<judge::Approach>& a) {
  j[prefix + "_ft"] = a ? Json(a->at.distance_ft) : Json(nullptr);
  j[prefix + "_t_s"] = a ? Json(a->t_s) : Json(nullptr);
  j[prefix + "_part"] = a ? Json(a->at.part) : Json(nullptr);
}
Json thresholds(const double (&s)[3]) {
  Json j;
  for (int k = 0; k < 3; ++k) j[fmt::format("{:g}", judge::kTimeAboveThresholds_g[k])] = s[k];
  return j;
}

/// The sheet's outcome line: each answer with its number (docs/model.md §10), e.g. "Extracted at
/// 0.26 s; egress 0.33 s; miss 8.2 ft (wing_left at 0.36 s); tail +31 ft; snatch 24.7 g, pull
/// 9.1 g; DRI 17.1".
std::string outcome_text(const Outcome& o, const sim::RunResult& r) {
  const auto& c = o.clearance;
  const auto& f = o.forces;
  std::string text;
  if (!o.extracted) {
    text = fmt::format("Not extracted: line released at {:.2f} s with {:.2f} ft of rail travel",
                       r.events.release.value_or(r.events.end_s), r.rail_travel_max_ft);
  } else {
    text = fmt::format("Extracted at {:.2f} s", *r.events.emergence);
    if (!c.clear && c.strike) {
      text +=
          fmt::format("; STRIKE {} {:.1f} ft at {:.2f} s", c.strike->at.part, c.strike->at.distance_ft, c.strike->t_s);
    }
    text += c.egress_s ? fmt::format("; egress {:.2f} s", *c.egress_s) : std::string("; no egress");
    if (c.clear && c.miss)
      text += fmt::format("; miss {:.1f} ft ({} at {:.2f} s)", c.miss->at.distance_ft, c.miss->at.part, c.miss->t_s);
  }
  // The tail clearance speaks for an escape that cleared; after a strike it is only where the
  // tumbling crewman happened to pass the fin's station (summary.json keeps it either way).
  if (c.tail_clearance_ft && o.success) text += fmt::format("; tail {:+.1f} ft", *c.tail_clearance_ft);
  if (c.recontact && c.recontact->late_strike) {
    text += fmt::format("; late strike {} {:.1f} ft at {:.2f} s", c.recontact->least.at.part,
                        c.recontact->least.at.distance_ft, c.recontact->least.t_s);
  }
  if (f.snatch) text += fmt::format("; snatch {:.1f} g", f.snatch->peak_g);
  if (f.tow) text += fmt::format("{} pull {:.1f} g", f.snatch ? "," : ";", f.tow->mean_gmm2_g);
  text += fmt::format("; DRI {:.1f}", f.dri);
  return text;
}

/// summary.json's `outcome`, format 2: the keys of docs/model.md §10 in its order.
Json outcome_json(const Outcome& o, const sim::Scenario& s, const sim::RunResult& r) {
  const auto& c = o.clearance;
  const auto& f = o.forces;
  const bool emerged = r.events.emergence.has_value();
  Json j;
  j["extracted"] = o.extracted;
  j["clear"] = emerged ? Json(o.clear) : Json(nullptr);
  j["success"] = o.success;
  j["emergence_s"] = opt(r.events.emergence);
  j["rail_travel_ft"] = r.rail_travel_max_ft;
  j["horizon"] = c.horizon == judge::Horizon::end ? "end" : "exit";
  j["window_end_s"] = opt(c.window_end_s);
  put_approach(j, "clearance", c.strike);
  j["clear_margin_ft"] = s.params.CLEAR_MARGIN;
  j["egress_s"] = opt(c.egress_s);
  j["egress_clearance_ft"] = opt(c.egress_clearance_ft);
  put_approach(j, "miss", c.miss);
  j["tail_clearance_ft"] = opt(c.tail_clearance_ft);
  Json parts = Json::object();
  for (std::size_t i = 0; i < judge::kJudgedParts.size(); ++i)
    parts[std::string(judge::kJudgedParts[i])] = approach(c.parts[i]);
  j["parts"] = parts;
  j["envelope_ft"] = opt(c.envelope_ft);
  j["envelope_t_s"] = opt(c.envelope_t_s);
  j["inside_envelope"] = c.envelope_ft ? Json(*c.envelope_ft < 0.0) : Json(nullptr);
  j["recontact"] = c.recontact ? Json{{"t_s", c.recontact->t_s},
                                      {"min_ft", c.recontact->least.at.distance_ft},
                                      {"part", c.recontact->least.at.part},
                                      {"late_strike", c.recontact->late_strike}}
                               : Json(nullptr);
  put_approach(j, "rocket_clearance", c.rocket);
  put_approach(j, "line_clearance", c.line);
  j["line_fouled"] = c.line_fouled;
  j["snatch"] = f.snatch ? Json{{"t_s", f.snatch->t_s},
                                {"peak_g", f.snatch->peak_g},
                                {"peak_t_s", f.snatch->peak_t_s},
                                {"peak_tension_lbf", f.snatch->peak_tension_lbf},
                                {"dv_ft_s", f.snatch->dv_ft_s}}
                         : Json(nullptr);
  j["tow"] = f.tow ? Json{{"from_s", f.tow->from_s},
                          {"to_s", f.tow->to_s},
                          {"mean_gmm2_g", f.tow->mean_gmm2_g},
                          {"max_gmm2_g", f.tow->max_gmm2_g},
                          {"max_gees", f.tow->max_gees}}
                   : Json(nullptr);
  Json axes;
  for (int i = 0; i < 3; ++i) {
    const auto& e = f.axes[i];
    axes[fmt::format("gmm{}", i + 1)] = {
        {"max_g", e.max.value}, {"max_t_s", e.max.t_s}, {"min_g", e.min.value}, {"min_t_s", e.min.t_s}};
  }
  j["axes"] = axes;
  j["peak_gees"] = f.gees.value;
  j["peak_gees_t_s"] = f.gees.t_s;
  j["time_above"] = {{"gees", thresholds(f.time_above_gees_s)}, {"gmm2", thresholds(f.time_above_gmm2_s)}};
  Json onset;
  const char* names[4] = {"gees", "gmm1", "gmm2", "gmm3"};
  for (int i = 0; i < 4; ++i) onset[names[i]] = peak(f.onset[i], "g_per_s", "t_s");
  j["onset"] = onset;
  j["onset_window_s"] = f.onset_window_s;
  j["dri"] = f.dri;
  j["dri_t_s"] = f.dri_t_s;
  j["dri_above_18"] = f.dri_above_18;
  j["dri_rail"] = {
      {"dri", f.dri_rail.dri}, {"t_s", f.dri_rail.t_s}, {"above_18", f.dri_rail.dri > judge::kDriIndicator}};
  j["misalignment"] = {{"at_taut_deg", opt(f.misalignment.at_taut_deg)},
                       {"at_emergence_deg", opt(f.misalignment.at_emergence_deg)},
                       {"aircraft_rotation_deg", opt(f.misalignment.aircraft_rotation_deg)}};
  j["text"] = o.text;
  return j;
}

}  // namespace

Outcome judge_run(const Judge& judge, const sim::Scenario& s, const sim::RunResult& r) {
  Outcome o;
  const judge::Track track = track_from_history(r.history, r);
  const judge::BodySizes sizes = pipeline::body_sizes(s.params);
  const judge::Rules rules = judge_rules(s.params);
  o.extracted = r.extracted;
  o.clearance = judge::judge_clearance(judge.surfaces(), track, sizes, rules);
  o.forces = judge::judge_forces(track, sizes, rules);
  o.clear = o.extracted && o.clearance.clear;
  o.success = o.extracted && o.clear;
  o.text = outcome_text(o, r);
  o.json = outcome_json(o, s, r);
  return o;
}

JudgedRun run_and_judge(const Judge& judge, const sim::Scenario& s, sim::RunOptions options) {
  options.aircraft_box_A = judge.box_A();
  options.output_dt_s = s.output_dt_s;
  options.recording = sim::Recording::history;  // the judgement reads the rows
  JudgedRun out;
  out.result = sim::simulate(s.params, s.motion(), options);
  out.outcome = judge_run(judge, s, out.result);
  return out;
}

}  // namespace tres::pipeline
