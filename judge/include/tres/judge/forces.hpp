#pragma once
// The force figures of docs/model.md §10 item 3: the snatch, the steady pull, peaks by axis and
// sign, time above thresholds, onset rates, the DRI (whole run and on the rail), misalignment.
//
// Conventions (docs/judging-forces.md gives the method and the test errors):
//  - Samples are ordered by time and need not be uniformly spaced (event rows are inserted).
//    Two samples may share a time: that is a discontinuity, and the later one is the value
//    just after it (the right limit, docs/model.md §8).
//  - Between samples every signal is taken as linear in time.
//  - Onset rate: the peak of d/dt of the centred moving average of GEES over a window of
//    onset_window_s (default 10 ms), taken on time, not on sample index. That derivative is
//    the secant (GEES(t + W/2) − GEES(t − W/2)) / W, so a step of ΔG (the line snatch at
//    deployment) shows as ΔG / W wherever the samples fall: it is reported, not hidden.
//    Rises and falls count alike (the largest |rate|). A track shorter than W uses its whole span.
#include <optional>
#include <span>

#include <Eigen/Core>

#include "tres/judge/track.hpp"

namespace tres::judge {

/// DRI model constants, docs/model.md §10 item 3.
inline constexpr double kDriOmega_rad_per_s = 52.9;
inline constexpr double kDriZeta = 0.224;
inline constexpr double kDriIndicator = 18.0;         ///< flag threshold, an indicator only
inline constexpr double kGravity_ft_per_s2 = 32.174;  ///< docs/model.md §1
/// Thresholds of ForceResult::time_above_gees_s and time_above_gmm2_s, g.
inline constexpr double kTimeAboveThresholds_g[3] = {10.0, 15.0, 20.0};
/// Default smoothing window of the onset rate, s.
inline constexpr double kOnsetWindowDefault_s = 0.010;

struct Peak {
  double value = 0.0;  ///< g (or g/s for an onset rate)
  double t_s = 0.0;
};

struct DriResult {
  double dri = 0.0;
  double t_s = 0.0;
};

/// The largest and the least value of a signal, with their times.
struct Extremes {
  Peak max, min;
};

/// The line's snatch: over [t_s, t_s + SNATCH_WINDOW] after its first taut instant t_s.
struct Snatch {
  double t_s = 0.0;
  double peak_g = 0.0, peak_t_s = 0.0;  ///< peak GEES
  double peak_tension_lbf = 0.0;
  double dv_ft_s = 0.0;  ///< his velocity change along the line (toward the rocket) over the window
};

/// The steady pull, over [t_ign + 3 TTB, min(burnout, end)].
struct Tow {
  double from_s = 0.0, to_s = 0.0;
  double mean_gmm2_g = 0.0;  ///< time average of GMM2
  double max_gmm2_g = 0.0, max_gees = 0.0;
};

/// The angles of the report's second failure mechanism, deg.
struct Misalignment {
  std::optional<double> at_taut_deg;            ///< line vs the rail's upward axis at the first taut instant
  std::optional<double> at_emergence_deg;       ///< the same at emergence
  std::optional<double> aircraft_rotation_deg;  ///< angle of R_EA(t_em) R_EA(0)^T
};

struct ForceResult {
  Peak gees;                                      ///< peak GEES
  Extremes axes[3];                               ///< GMM1..3, largest and least with their times
  double time_above_gees_s[3] = {0, 0, 0};        ///< time with GEES above 10, 15, 20 g (linear between samples)
  double time_above_gmm2_s[3] = {0, 0, 0};        ///< time with |GMM2| above 10, 15, 20 g
  Peak onset[4];                                  ///< largest |d/dt| of the smoothed GEES, GMM1, GMM2, GMM3, g/s
  double onset_window_s = kOnsetWindowDefault_s;  ///< smoothing: centred moving average over this window
  double dri = 0.0;                               ///< Dynamic Response Index, foot-to-head axis, whole run
  double dri_t_s = 0.0;                           ///< when max |x| occurred
  bool dri_above_18 = false;                      ///< indicator only, never a verdict
  DriResult dri_rail;                             ///< over [0, emergence] (the whole run when he never emerged)
  std::optional<Snatch> snatch;
  std::optional<Tow> tow;
  Misalignment misalignment;
};

/// DRI model of docs/model.md §10: x'' + 2ζω x' + ω² x = g·GMM2(t), ω = 52.9 rad/s, ζ = 0.224,
/// equilibrium start, GMM2 linear between samples, integrated exactly over each interval.
/// Returns DRI = ω² max|x| / g and the time of that maximum.
[[nodiscard]] DriResult dynamic_response_index(std::span<const double> t_s, std::span<const double> gmm2_g);

/// Time during which the piecewise-linear signal is strictly above threshold_g, s.
[[nodiscard]] double time_above(std::span<const double> t_s, std::span<const double> g, double threshold_g);

/// Largest |rate of change| (g/s, rises and falls alike) of the centred moving average of width
/// window_s of the piecewise-linear signal, and the centre time of that window (see the top of
/// this file).
[[nodiscard]] Peak peak_onset_rate(std::span<const double> t_s, std::span<const double> g, double window_s);

/// All of item 3 for a run. GEES from PoseSample::gees_g, the components from gmm_g, the DRI
/// from gmm2_g; the snatch, the pull and the misalignment from the track's events. An empty
/// track gives a zero result. Throws InternalError when times decrease or a value is not finite.
[[nodiscard]] ForceResult judge_forces(const Track& track, const BodySizes& sizes = {}, const Rules& rules = {},
                                       double window_s = kOnsetWindowDefault_s);

}  // namespace tres::judge
