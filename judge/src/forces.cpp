// docs/model.md §10 item 3: the force figures of a run. Method and test errors: docs/judging-forces.md.
#include "tres/judge/forces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "tres/common/error.hpp"

namespace tres::judge {
namespace {

/// A broken track is a bug upstream (the simulation or a history reader), not a user's input.
void check_samples(std::span<const double> t_s, std::span<const double> g, const char* what) {
  if (t_s.size() != g.size()) {
    throw InternalError(std::string("force judgement: ") + what + ": " + std::to_string(t_s.size()) + " times but " +
                        std::to_string(g.size()) + " values");
  }
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (!std::isfinite(t_s[i]) || !std::isfinite(g[i])) {
      throw InternalError(std::string("force judgement: ") + what + ": non-finite sample at index " +
                          std::to_string(i));
    }
    if (i > 0 && t_s[i] < t_s[i - 1]) {
      throw InternalError(std::string("force judgement: ") + what + ": time decreases at index " + std::to_string(i));
    }
  }
}

/// The damped oscillator of the DRI in the scaled variable y = ω² x / g (so DRI = max |y|):
///   y'' + 2σ y' + ω² y = ω² u(t),  σ = ζω,  u = GMM2 in g.
/// g cancels exactly from the model; y is in g.
struct DriOscillator {
  double omega = kDriOmega_rad_per_s;
  double sigma = kDriZeta * kDriOmega_rad_per_s;
  double omega_d = kDriOmega_rad_per_s * std::sqrt(1.0 - kDriZeta * kDriZeta);  // damped, rad/s
};

struct DriState {
  double y = 0.0;
  double v = 0.0;
};  // y in g, v = dy/dt in g/s

/// One interval with u(τ) = u0 + s τ. The particular solution of the ramp is
///   y_p(τ) = u0 − 2σ s / ω² + s τ   (y_p'' = 0, 2σ s + ω² y_p = ω² u);
/// the rest, e = y − y_p, is the free damped oscillation from (e0, e0'):
///   e(τ)  = exp(−στ) [e0 cos ω_d τ + (e0' + σ e0)/ω_d sin ω_d τ]
///   e'(τ) = exp(−στ) [e0' cos ω_d τ − (ω² e0 + σ e0')/ω_d sin ω_d τ].
/// Evaluated from the interval's start at any τ, so subdividing the interval adds no error.
struct RampInterval {
  DriOscillator osc;
  double offset = 0.0;  // u0 − 2σ s / ω²
  double slope = 0.0;   // s, g/s
  double e0 = 0.0;
  double de0 = 0.0;

  RampInterval(const DriOscillator& o, const DriState& start, double u0, double s)
      : osc(o),
        offset(u0 - 2.0 * o.sigma * s / (o.omega * o.omega)),
        slope(s),
        e0(start.y - offset),
        de0(start.v - s) {}

  [[nodiscard]] DriState at(double tau_s) const {
    const double decay = std::exp(-osc.sigma * tau_s);
    const double c = std::cos(osc.omega_d * tau_s);
    const double sn = std::sin(osc.omega_d * tau_s);
    const double e = decay * (e0 * c + (de0 + osc.sigma * e0) / osc.omega_d * sn);
    const double de = decay * (de0 * c - (osc.omega * osc.omega * e0 + osc.sigma * de0) / osc.omega_d * sn);
    return {offset + slope * tau_s + e, slope + de};
  }
};

/// g at the sample interval (t[i-1], t[i]) that holds τ; the ends clamp.
double value_in(std::span<const double> t_s, std::span<const double> g, double tau_s, std::size_t i) {
  if (i == 0) return g.front();
  if (i == t_s.size()) return g.back();
  const double f = (tau_s - t_s[i - 1]) / (t_s[i] - t_s[i - 1]);
  return g[i - 1] + f * (g[i] - g[i - 1]);
}

/// Linear interpolation of (t, g) at time τ, taking the right limit at a repeated time.
double value_right(std::span<const double> t_s, std::span<const double> g, double tau_s) {
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), tau_s);  // first sample after τ: t[i-1] <= τ < t[i]
  return value_in(t_s, g, tau_s, static_cast<std::size_t>(it - t_s.begin()));
}

/// The same, taking the left limit at a repeated time.
double value_left(std::span<const double> t_s, std::span<const double> g, double tau_s) {
  const auto it = std::lower_bound(t_s.begin(), t_s.end(), tau_s);  // first sample at or after τ: t[i-1] < τ <= t[i]
  return value_in(t_s, g, tau_s, static_cast<std::size_t>(it - t_s.begin()));
}

/// value_right and value_left for a rising sequence of τ: the index of the last query moves
/// forward instead of a binary search per query (the onset scan asks 8 per sample, which made
/// it a sixth of a judged run). The index found is the binary search's, so the values are the
/// same bits; a τ below the last one falls back to the search.
class RisingLookup {
 public:
  RisingLookup(std::span<const double> t_s, std::span<const double> g) : t_s_(t_s), g_(g) {}
  double right(double tau_s) {  // i: first sample after τ
    std::size_t i = right_;
    if (i > 0 && !(t_s_[i - 1] <= tau_s)) {
      i = static_cast<std::size_t>(std::upper_bound(t_s_.begin(), t_s_.end(), tau_s) - t_s_.begin());
    } else {
      while (i < t_s_.size() && t_s_[i] <= tau_s) ++i;
    }
    right_ = i;
    return value_in(t_s_, g_, tau_s, i);
  }
  double left(double tau_s) {  // i: first sample at or after τ
    std::size_t i = left_;
    if (i > 0 && !(t_s_[i - 1] < tau_s)) {
      i = static_cast<std::size_t>(std::lower_bound(t_s_.begin(), t_s_.end(), tau_s) - t_s_.begin());
    } else {
      while (i < t_s_.size() && t_s_[i] < tau_s) ++i;
    }
    left_ = i;
    return value_in(t_s_, g_, tau_s, i);
  }

 private:
  std::span<const double> t_s_, g_;
  std::size_t right_ = 0, left_ = 0;
};

}  // namespace

DriResult dynamic_response_index(std::span<const double> t_s, std::span<const double> gmm2_g) {
  check_samples(t_s, gmm2_g, "GMM2");
  if (t_s.empty()) return {};
  const DriOscillator osc;
  // Candidate extrema are checked on sub-steps of at most an eighth of the damped period, so
  // that dy/dt has at most one sign change per sub-step; each change is then bisected.
  const double max_substep_s = 2.0 * std::numbers::pi / osc.omega_d / 8.0;

  DriState state{gmm2_g[0], 0.0};  // equilibrium with the first sample (docs/model.md §10)
  DriResult best{std::abs(state.y), t_s[0]};
  const auto consider = [&best](double y, double t) {
    if (std::abs(y) > best.dri) best = {std::abs(y), t};
  };

  for (std::size_t i = 1; i < t_s.size(); ++i) {
    const double h_s = t_s[i] - t_s[i - 1];
    if (h_s <= 0.0) continue;  // a discontinuity: the state carries over, the later value drives
    const double slope = (gmm2_g[i] - gmm2_g[i - 1]) / h_s;
    const RampInterval ramp(osc, state, gmm2_g[i - 1], slope);
    const int n_sub = std::max(1, static_cast<int>(std::ceil(h_s / max_substep_s)));
    double tau_a = 0.0;
    DriState a = state;
    for (int k = 1; k <= n_sub; ++k) {
      const double tau_b = (k == n_sub) ? h_s : h_s * k / n_sub;
      const DriState b = ramp.at(tau_b);
      if ((a.v > 0.0 && b.v < 0.0) || (a.v < 0.0 && b.v > 0.0)) {
        // An extremum of y inside: bisect dy/dt = 0 (y is flat there, so its error is quadratic
        // in the time error, far below rounding after 60 halvings of an eighth of a period).
        double lo = tau_a;
        double hi = tau_b;
        const bool rising_at_lo = a.v > 0.0;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          if ((ramp.at(mid).v > 0.0) == rising_at_lo)
            lo = mid;
          else
            hi = mid;
        }
        const double tau_x = 0.5 * (lo + hi);
        consider(ramp.at(tau_x).y, t_s[i - 1] + tau_x);
      }
      consider(b.y, t_s[i - 1] + tau_b);
      tau_a = tau_b;
      a = b;
    }
    state = a;
  }
  return best;
}

double time_above(std::span<const double> t_s, std::span<const double> g, double threshold_g) {
  check_samples(t_s, g, "time above");
  double total_s = 0.0;
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    const double h_s = t_s[i] - t_s[i - 1];
    if (h_s <= 0.0) continue;
    const bool above0 = g[i - 1] > threshold_g;
    const bool above1 = g[i] > threshold_g;
    if (above0 && above1) {
      total_s += h_s;
    } else if (above0 != above1) {
      // The crossing of the linear segment, as a fraction of the interval.
      const double f = (threshold_g - g[i - 1]) / (g[i] - g[i - 1]);
      total_s += above0 ? f * h_s : (1.0 - f) * h_s;
    }
  }
  return total_s;
}

Peak peak_onset_rate(std::span<const double> t_s, std::span<const double> g, double window_s) {
  check_samples(t_s, g, "onset rate");
  if (!(window_s > 0.0) || !std::isfinite(window_s)) {
    throw InternalError("force judgement: onset window must be positive, got " + std::to_string(window_s));
  }
  if (t_s.size() < 2 || t_s.back() <= t_s.front()) return {0.0, t_s.empty() ? 0.0 : t_s.front()};
  const double span_s = t_s.back() - t_s.front();
  if (span_s <= window_s) {
    // Shorter than one window: the whole span is the window.
    return {std::abs(g.back() - g.front()) / span_s, 0.5 * (t_s.front() + t_s.back())};
  }
  // The secant S(a) = (G(a + W) − G(a)) / W over the window [a, a + W] is piecewise linear in a
  // with breaks (and jumps, at repeated times) only where an end meets a sample. Its supremum is
  // therefore one of the one-sided limits at a window anchored with one end exactly on a sample.
  // Anchoring keeps that end exact, so a jump there is never lost to rounding.
  const double a_min = t_s.front();
  const double a_max = t_s.back() - window_s;
  Peak best{0.0, t_s.front()};
  // Each kind of window has its own lookups for its two ends: each sees a rising sequence.
  struct Ends {
    RisingLookup a, b;
  };
  const auto consider = [&](Ends& e, double a, double b) {
    if (a < a_min || a > a_max) return;
    const double rate_right = std::abs(e.b.right(b) - e.a.right(a)) / window_s;
    const double rate_left = std::abs(e.b.left(b) - e.a.left(a)) / window_s;
    const double rate = std::max(rate_right, rate_left);
    if (rate > best.value) best = {rate, 0.5 * (a + b)};
  };
  Ends starting{{t_s, g}, {t_s, g}}, ending{{t_s, g}, {t_s, g}};
  for (const double ti : t_s) {
    consider(starting, ti, ti + window_s);  // window starting at a sample
    consider(ending, ti - window_s, ti);    // window ending at a sample
  }
  consider(ending, a_max, t_s.back());
  return best;
}

namespace {

/// A pose of the track at time t, the right limit at a repeated time: positions and velocities
/// linear between samples, attitudes by slerp.
struct PoseAt {
  Eigen::Vector3d p_AM_A, p_AR_A, v_EM_E;
  Eigen::Quaterniond q_AM, q_AR, q_EA;
};
PoseAt pose_right(const std::vector<PoseSample>& s, double t) {
  const auto it = std::upper_bound(s.begin(), s.end(), t, [](double v, const PoseSample& p) { return v < p.t_s; });
  const std::size_t i = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
  const std::size_t j = std::min(i + 1, s.size() - 1);
  const double h = s[j].t_s - s[i].t_s;
  const double f = (j == i || h <= 0.0) ? 0.0 : std::clamp((t - s[i].t_s) / h, 0.0, 1.0);
  const auto lerp = [f](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return Eigen::Vector3d(a + f * (b - a));
  };
  return {lerp(s[i].p_AM_A, s[j].p_AM_A),
          lerp(s[i].p_AR_A, s[j].p_AR_A),
          lerp(s[i].v_EM_E, s[j].v_EM_E),
          s[i].q_AM.normalized().slerp(f, s[j].q_AM.normalized()),
          s[i].q_AR.normalized().slerp(f, s[j].q_AR.normalized()),
          s[i].q_EA.normalized().slerp(f, s[j].q_EA.normalized())};
}

/// The line from the harness to the rocket's tie point, A axes.
Eigen::Vector3d harness_to_tie_A(const PoseAt& p, const BodySizes& sizes) {
  return tie_point_A(p.p_AR_A, p.q_AR, sizes) - harness_point_A(p.p_AM_A, p.q_AM, sizes);
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

/// The largest value of the piecewise-linear signal over [a, b], with its time: at a sample
/// inside or at an end (right limits at the ends).
Peak max_over(std::span<const double> t_s, std::span<const double> g, double a, double b) {
  Peak best{value_right(t_s, g, a), a};
  const double vb = value_left(t_s, g, b);
  if (vb > best.value) best = {vb, b};
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (t_s[i] >= a && t_s[i] <= b && g[i] > best.value) best = {g[i], t_s[i]};
  }
  return best;
}

/// The integral of the piecewise-linear signal over [a, b] (a discontinuity adds nothing).
double integral_over(std::span<const double> t_s, std::span<const double> g, double a, double b) {
  double sum = 0.0;
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    const double lo = std::max(a, t_s[i - 1]);
    const double hi = std::min(b, t_s[i]);
    if (hi <= lo) continue;
    const double h = t_s[i] - t_s[i - 1];
    const auto at = [&](double t) { return g[i - 1] + (t - t_s[i - 1]) / h * (g[i] - g[i - 1]); };
    sum += 0.5 * (at(lo) + at(hi)) * (hi - lo);
  }
  return sum;
}

}  // namespace

ForceResult judge_forces(const Track& track, const BodySizes& sizes, const Rules& rules, double window_s) {
  ForceResult result;
  result.onset_window_s = window_s;
  if (track.samples.empty()) return result;

  const std::size_t n = track.samples.size();
  std::vector<double> t_s(n), gees_g(n), gmm_g[3], neg_gmm2_g(n), tension_lbf(n);
  for (auto& v : gmm_g) v.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const PoseSample& s = track.samples[i];
    t_s[i] = s.t_s;
    gees_g[i] = s.gees_g;
    for (int c = 0; c < 3; ++c) gmm_g[c][i] = s.gmm_g[c];
    neg_gmm2_g[i] = -s.gmm_g[1];
    tension_lbf[i] = s.tension_lbf;
    if (!s.gmm_g.allFinite() || !std::isfinite(s.tension_lbf)) {
      throw InternalError("force judgement: non-finite GMM or TENSION at index " + std::to_string(i));
    }
  }
  check_samples(t_s, gees_g, "GEES");

  // Peaks: the signals are linear between samples, so their extremes are at samples. The first
  // occurrence wins a tie.
  result.gees = {gees_g[0], t_s[0]};
  for (int c = 0; c < 3; ++c) result.axes[c] = {{gmm_g[c][0], t_s[0]}, {gmm_g[c][0], t_s[0]}};
  for (std::size_t i = 1; i < n; ++i) {
    if (gees_g[i] > result.gees.value) result.gees = {gees_g[i], t_s[i]};
    for (int c = 0; c < 3; ++c) {
      if (gmm_g[c][i] > result.axes[c].max.value) result.axes[c].max = {gmm_g[c][i], t_s[i]};
      if (gmm_g[c][i] < result.axes[c].min.value) result.axes[c].min = {gmm_g[c][i], t_s[i]};
    }
  }
  for (int k = 0; k < 3; ++k) {
    result.time_above_gees_s[k] = time_above(t_s, gees_g, kTimeAboveThresholds_g[k]);
    // |GMM2| > X is GMM2 > X or -GMM2 > X, each exact on the linear signal.
    result.time_above_gmm2_s[k] =
        time_above(t_s, gmm_g[1], kTimeAboveThresholds_g[k]) + time_above(t_s, neg_gmm2_g, kTimeAboveThresholds_g[k]);
  }

  result.onset[0] = peak_onset_rate(t_s, gees_g, window_s);
  for (int c = 0; c < 3; ++c) result.onset[c + 1] = peak_onset_rate(t_s, gmm_g[c], window_s);

  const DriResult whole = dynamic_response_index(t_s, gmm_g[1]);
  result.dri = whole.dri;
  result.dri_t_s = whole.t_s;
  result.dri_above_18 = whole.dri > kDriIndicator;
  // On the rail: the samples up to and including emergence.
  std::size_t n_rail = n;
  if (track.emergence_s) {
    n_rail = static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), *track.emergence_s) - t_s.begin());
  }
  result.dri_rail = dynamic_response_index(std::span(t_s).first(n_rail), std::span(gmm_g[1]).first(n_rail));

  const double t_end = t_s.back();
  if (track.deploy_s && *track.deploy_s <= t_end) {
    Snatch sn;
    sn.t_s = *track.deploy_s;
    const double b = std::min(t_end, sn.t_s + rules.snatch_window_s);
    const Peak g = max_over(t_s, gees_g, sn.t_s, b);
    sn.peak_g = g.value;
    sn.peak_t_s = g.t_s;
    sn.peak_tension_lbf = max_over(t_s, tension_lbf, sn.t_s, b).value;
    const PoseAt at_taut = pose_right(track.samples, sn.t_s);
    const Eigen::Vector3d n_E = (at_taut.q_EA * harness_to_tie_A(at_taut, sizes)).normalized();
    sn.dv_ft_s = (pose_right(track.samples, b).v_EM_E - at_taut.v_EM_E).dot(n_E);
    result.snatch = sn;
  }
  if (track.ignition_s) {
    const double from = *track.ignition_s + 3.0 * rules.thrust_rise_s;
    const double to = std::min(track.burnout_s.value_or(t_end), t_end);
    if (to > from) {
      Tow tow;
      tow.from_s = from;
      tow.to_s = to;
      tow.mean_gmm2_g = integral_over(t_s, gmm_g[1], from, to) / (to - from);
      tow.max_gmm2_g = max_over(t_s, gmm_g[1], from, to).value;
      tow.max_gees = max_over(t_s, gees_g, from, to).value;
      result.tow = tow;
    }
  }

  // Misalignment: the line against the rail's upward axis u_A (docs/model.md §6.1), and how far the
  // aircraft turned between launch and emergence.
  const Eigen::Vector3d u_A(-std::sin(sizes.rail_aft_rad), std::cos(sizes.rail_aft_rad), 0.0);
  if (track.deploy_s && *track.deploy_s <= t_end) {
    result.misalignment.at_taut_deg =
        angle_deg(harness_to_tie_A(pose_right(track.samples, *track.deploy_s), sizes), u_A);
  }
  if (track.emergence_s && *track.emergence_s <= t_end) {
    const PoseAt at_em = pose_right(track.samples, *track.emergence_s);
    result.misalignment.at_emergence_deg = angle_deg(harness_to_tie_A(at_em, sizes), u_A);
    const Eigen::Quaterniond turn = at_em.q_EA * track.samples.front().q_EA.normalized().conjugate();
    result.misalignment.aircraft_rotation_deg =
        2.0 * std::atan2(turn.vec().norm(), std::abs(turn.w())) * 180.0 / std::numbers::pi;
  }
  return result;
}

}  // namespace tres::judge
