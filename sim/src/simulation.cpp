// The run, in the report's sequence (docs/model.md §3-§7): the rocket leaves the catapult and pays
// out the line; the line deploys (latches) and the rocket ignites; the line pulls the crewman
// up the rail until his feet clear the structure (emergence); he flies free on the line until
// the tail-off releases it; then he coasts to apogee. Every change of equations is an event
// located on the integrator's dense output, and the integration restarts there; table rows
// and the burn schedule are breakpoints the integrator lands on exactly.
#include "tres/sim/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "escape_system.hpp"
#include "tres/common/error.hpp"
#include "tres/sim/bs23.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/dop853.hpp"
#include "tres/sim/dopri5.hpp"
#include "tres/sim/validate.hpp"

namespace tres::sim {

const char* to_string(EndReason r) {
  switch (r) {
    case EndReason::apogee:
      return "apogee";
    case EndReason::release:
      return "release";
    case EndReason::tmax:
      return "tmax";
    case EndReason::ground:
      return "ground";
    case EndReason::box_exit:
      return "box_exit";
  }
  return "?";
}

namespace {

constexpr double kEventTol_s = 1e-10;  // root bracket width; the issue asks for 1e-9 s
constexpr double kSameInstant_s = 1e-12;

// The event functions. Each is watched only in the phases where it means something, and only
// in one direction: "rising" fires when it goes from <= 0 to > 0, "falling" from >= 0 to < 0.
enum class Ev {
  deploy,
  slack,
  taut,
  slip_up,
  slip_down,
  stop_up,
  stop_down,
  seat,
  emerge,
  box_exit,
  box_enter,
  apogee,
  ground,
  count
};
constexpr int kEvCount = static_cast<int>(Ev::count);
using EventValues = std::array<double, kEvCount>;

struct Watch {
  Ev ev;
  bool rising;
};

template <class Stepper>
class Runner {
 public:
  Runner(const Parameters& p, const AircraftMotion& ac, const RunOptions& opt) : sys_(p, ac), opt_(opt), p_(p) {}
  Runner(const Runner&) = delete;  // last_ and start_ point into the object itself
  Runner& operator=(const Runner&) = delete;

  RunResult run() {
    init();
    while (!done_) advance();
    finish();
    return std::move(res_);
  }

 private:
  EscapeSystem sys_;
  RunOptions opt_;
  const Parameters& p_;
  Phase ph_;
  // The last evaluation and the one at the current step's start. Two buffers and two
  // pointers: at an accepted step the end becomes the next start by swapping the pointers,
  // not the (large) snapshots.
  Snapshot snapshots_[2];
  Snapshot* last_ = &snapshots_[0];
  Snapshot* start_ = &snapshots_[1];
  Stepper rk_;
  RunResult res_;
  double t_ = 0.0, h_ = 1e-4, err_prev_ = 1e-4;
  State y_, k1_;
  std::vector<double> breakpoints_;  // sorted, future instants where the equations change
  long next_output_ = 1;             // index of the next regular output row
  bool apogee_armed_ = false, end_at_box_exit_ = false, done_ = false;
  long n_events_ = 0;

  // ---- derivative and event functions --------------------------------------------------------
  // The right-hand side. It keeps the snapshot of its last evaluation: the integrator's last
  // stage is at the step's end (FSAL), so the event functions there cost nothing extra.
  void f(double t, const State& y, State& dy) {
    sys_.evaluate(t, y, ph_, *last_);
    dy = last_->dy;
  }
  // The state at t inside the step just taken. A stepper whose dense output needs stages of its
  // own (Dop853) forms them on the first call of a step, with a derivative that evaluates into a
  // snapshot of its own: *last_ must stay the step's end, the next step's start.
  State dense(double t) {
    if constexpr (requires(Stepper & s, void (*rhs)(double, const State&, State&)) { s.prepare_dense(rhs); }) {
      rk_.prepare_dense([this](double ts, const State& y, State& dy) {
        Snapshot s;
        sys_.evaluate(ts, y, ph_, s);
        dy = s.dy;
      });
    }
    return rk_.dense(t);
  }
  // k1 at the current (t, y), and the snapshot it came from, after a change of equations.
  void restart() {
    f(t_, y_, k1_);
    *start_ = *last_;
    rk_.count_evaluation();
  }

  // Outside distance of the crewman CG from the grown aircraft box, in A axes (ft).
  double box_outside_ft(const Snapshot& s) const {
    const Vec3 p_AM_A = s.aircraft.R_EA.transpose() * (s.p_M_E - s.aircraft.p_EA_E);
    const Vec3 lo = opt_.aircraft_box_A.min().array() - p_.BOX_MARGIN;
    const Vec3 hi = opt_.aircraft_box_A.max().array() + p_.BOX_MARGIN;
    return std::max((lo - p_AM_A).maxCoeff(), (p_AM_A - hi).maxCoeff());
  }

  EventValues values(const Snapshot& s) const {
    EventValues g{};
    g[int(Ev::deploy)] = g[int(Ev::slack)] = g[int(Ev::taut)] = s.line.d_ft - p_.TL;
    g[int(Ev::slip_up)] = s.rail.along_lbf - s.rail.friction_lbf;
    g[int(Ev::slip_down)] = -s.rail.along_lbf - s.rail.friction_lbf;
    g[int(Ev::stop_up)] = g[int(Ev::stop_down)] = s.sdot_ft_s;
    g[int(Ev::seat)] = s.s_ft;
    g[int(Ev::emerge)] = s.s_ft - sys_.emergence_travel();
    g[int(Ev::box_exit)] = g[int(Ev::box_enter)] = box_outside_ft(s);
    g[int(Ev::apogee)] = s.v_M_E.y();
    g[int(Ev::ground)] = std::min(s.p_M_E.y(), s.aircraft.p_EA_E.y());
    return g;
  }

  // At most one line, two crew and the apogee and ground functions are watched at once.
  struct Watched {
    std::array<Watch, 6> items;
    int n = 0;
    void push_back(Watch w) { items[static_cast<std::size_t>(n++)] = w; }
    [[nodiscard]] const Watch* begin() const { return items.data(); }
    [[nodiscard]] const Watch* end() const { return items.data() + n; }
  };

  Watched watched() const {
    Watched w;
    switch (ph_.line) {
      case LineMode::payout:
        w.push_back({Ev::deploy, true});
        break;
      case LineMode::deployed:
        w.push_back(ph_.taut ? Watch{Ev::slack, false} : Watch{Ev::taut, true});
        break;
      case LineMode::released:
        break;
    }
    switch (ph_.crew) {
      case CrewMode::seated:
        w.push_back({Ev::slip_up, true});
        break;
      case CrewMode::rail:
        if (ph_.rail == RailMotion::stopped) {
          w.push_back({Ev::slip_up, true});
          w.push_back({Ev::slip_down, true});
        }
        if (ph_.rail == RailMotion::up) {
          w.push_back({Ev::stop_up, false});
          w.push_back({Ev::emerge, true});
        }
        if (ph_.rail == RailMotion::down) {
          w.push_back({Ev::stop_down, true});
          w.push_back({Ev::seat, false});
        }
        break;
      case CrewMode::free:
        w.push_back(ph_.inside_box ? Watch{Ev::box_exit, true} : Watch{Ev::box_enter, false});
        break;
    }
    if (apogee_armed_) w.push_back({Ev::apogee, false});
    w.push_back({Ev::ground, false});
    return w;
  }

  static bool crossed(const Watch& w, double g0, double g1) {
    return w.rising ? (g0 <= 0.0 && g1 > 0.0) : (g0 >= 0.0 && g1 < 0.0);
  }

  // ---- start, breakpoints --------------------------------------------------------------------
  void init() {
    const auto& table = sys_.aircraft().table;
    for (std::size_t k = 1; k < table.size(); ++k)
      if (table[k].t_s < p_.TMAX) breakpoints_.push_back(table[k].t_s);
    breakpoints_.push_back(p_.TMAX);
    if (p_.ignition == Ignition::timer && p_.TRF) schedule_burn(*p_.TRF);
    y_ = sys_.initial_state();
    res_.events.end_s = p_.TMAX;
    // He may leave the seat at once (negative g: docs/model.md §6.1 has no restraint).
    Snapshot s;
    sys_.evaluate(0.0, y_, ph_, s);
    if (s.rail.along_lbf > s.rail.friction_lbf) start_slide(0.0, RailMotion::up);
    if (ph_.burn && ph_.burn->t_ignition_s <= 0.0) res_.events.ignition = 0.0;
    if (opt_.recording != Recording::none) {
      // The regular rows and a few event rows, so that the rows are not copied as they grow
      // (a tenth of recording them); capped, a long TMAX at a fine dt grows as it must.
      const double regular = std::ceil(p_.TMAX / opt_.output_dt_s);
      res_.history.rows.reserve((regular >= 0.0 && regular < 4096.0 ? static_cast<std::size_t>(regular) : 4096) + 32);
    }
    record(0.0, y_);
    restart();
  }

  void schedule_burn(double t_ign) {
    ph_.burn = burn_schedule(p_, t_ign);
    for (double tb : {ph_.burn->t_ignition_s, ph_.burn->t_burnout_s, ph_.burn->t_release_s})
      if (tb > t_ && tb < p_.TMAX) breakpoints_.push_back(tb);
    std::sort(breakpoints_.begin(), breakpoints_.end());
    breakpoints_.erase(std::unique(breakpoints_.begin(), breakpoints_.end()), breakpoints_.end());
  }

  double next_breakpoint() const {
    for (double b : breakpoints_)
      if (b > t_ + kSameInstant_s) return b;
    return p_.TMAX;
  }

  // Everything that happens at a breakpoint instant t (the state is continuous there).
  void at_breakpoint(double t) {
    const auto& table = sys_.aircraft().table;
    while (ph_.segment + 1 < table.size() && table[ph_.segment + 1].t_s <= t + kSameInstant_s) ++ph_.segment;
    bool event_row = false;
    if (ph_.burn) {
      const Burn& b = *ph_.burn;
      if (std::abs(t - b.t_ignition_s) <= kSameInstant_s) {
        res_.events.ignition = t;
        event_row = true;
      }
      if (std::abs(t - b.t_burnout_s) <= kSameInstant_s) {
        res_.events.burnout = t;
        event_row = true;
      }
      if (std::abs(t - b.t_release_s) <= kSameInstant_s && ph_.line != LineMode::released) {
        // The tail-off has fallen to RELEASE_FRACTION * LJTMAX: the line lets go (docs/model.md §5).
        ph_.line = LineMode::released;
        ph_.taut = false;
        res_.events.release = t;
        event_row = true;
        if (ph_.crew != CrewMode::free) {
          end(t, EndReason::release);  // extraction failed: he never emerged (docs/model.md §6.1)
        } else {
          Snapshot s;
          sys_.evaluate(t, y_, ph_, s);
          apogee_armed_ = s.v_M_E.y() > 0.0;  // already descending: no apogee (docs/model.md §7)
        }
      }
    }
    if (t >= p_.TMAX - kSameInstant_s) end(t, EndReason::tmax);
    if (event_row || done_) record(t, y_);
  }

  void end(double t, EndReason why) {
    if (done_) return;
    done_ = true;
    res_.end_reason = why;
    res_.events.end_s = t;
  }

  // ---- events --------------------------------------------------------------------------------
  void start_slide(double t, RailMotion dir) {
    ph_.crew = CrewMode::rail;
    ph_.rail = dir;
    res_.events.rail.push_back({t, "slip"});
  }

  // While he is stopped (on the seat or on the rail): does he stay or slide? Called after every
  // event and breakpoint, because the forces can jump there (the line's snatch at deployment, a
  // step in the aircraft's rates) past the friction limit without a zero crossing to detect.
  void settle(double t) {
    if (ph_.crew == CrewMode::free || ph_.rail != RailMotion::stopped) return;
    Snapshot s;
    sys_.evaluate(t, y_, ph_, s);
    if (s.rail.along_lbf > s.rail.friction_lbf)
      start_slide(t, RailMotion::up);
    else if (ph_.crew == CrewMode::rail && -s.rail.along_lbf > s.rail.friction_lbf && s.s_ft > 0.0)
      start_slide(t, RailMotion::down);
  }

  void apply(Ev ev, double t) {
    if (++n_events_ > opt_.max_events)
      throw InternalError(
          fmt::format("more than {} events by t = {} s (chattering between phases)", opt_.max_events, t));
    switch (ev) {
      case Ev::deploy:
        // The whole line is out: it latches and becomes the Kelvin-Voigt line (docs/model.md §5).
        ph_.line = LineMode::deployed;
        ph_.taut = true;
        res_.events.deploy = t;
        res_.events.line.push_back({t, "taut"});
        if (p_.ignition == Ignition::deploy) {
          schedule_burn(t + p_.TDB);
          if (p_.TDB == 0.0) res_.events.ignition = t;
        }
        break;
      case Ev::slack:
        ph_.taut = false;
        res_.events.line.push_back({t, "slack"});
        break;
      case Ev::taut:
        ph_.taut = true;
        res_.events.line.push_back({t, "taut"});
        break;
      case Ev::slip_up:
        start_slide(t, RailMotion::up);
        break;
      case Ev::slip_down:
        start_slide(t, RailMotion::down);
        break;
      case Ev::stop_up:
      case Ev::stop_down:
        y_(kCrew + 1) = 0.0;
        ph_.rail = RailMotion::stopped;
        res_.events.rail.push_back({t, "stick"});
        break;
      case Ev::seat:
        // Back down on the seat: he stops there, no bounce (docs/model.md §6.1).
        y_(kCrew) = 0.0;
        y_(kCrew + 1) = 0.0;
        ph_.crew = CrewMode::seated;
        ph_.rail = RailMotion::stopped;
        res_.events.rail.push_back({t, "seat"});
        break;
      case Ev::emerge: {
        y_ = sys_.emerge(t, y_, ph_);
        res_.rail_travel_max_ft = std::max(res_.rail_travel_max_ft, sys_.emergence_travel());
        ph_.crew = CrewMode::free;
        ph_.rail = RailMotion::stopped;
        res_.events.emergence = t;
        res_.extracted = true;
        Snapshot s;
        sys_.evaluate(t, y_, ph_, s);
        ph_.inside_box = box_outside_ft(s) <= 0.0;
        if (!ph_.inside_box && !res_.events.box_exit) res_.events.box_exit = t;
        break;
      }
      case Ev::box_exit:
        ph_.inside_box = false;
        if (!res_.events.box_exit) res_.events.box_exit = t;
        if (end_at_box_exit_) end(t, EndReason::box_exit);
        break;
      case Ev::box_enter:
        ph_.inside_box = true;
        break;
      case Ev::apogee:
        res_.events.apogee = t;
        apogee_armed_ = false;
        // Not while he is still near the aircraft: the clearance judgement must see him leave.
        if (ph_.inside_box)
          end_at_box_exit_ = true;
        else
          end(t, EndReason::apogee);
        break;
      case Ev::ground:
        res_.events.ground = t;
        end(t, EndReason::ground);
        break;
      case Ev::count:
        break;
    }
  }

  // ---- one step ------------------------------------------------------------------------------
  void advance() {
    const double t_break = next_breakpoint();
    double h = std::min(h_, t_break - t_);
    const bool to_break = h >= t_break - t_ - kSameInstant_s;
    if (to_break) h = t_break - t_;
    const double err =
        rk_.step([this](double t, const State& y, State& dy) { f(t, y, dy); }, t_, y_, k1_, h, {opt_.rtol, opt_.atol});
    if (err > 1.0) {
      ++res_.steps_rejected;
      h_ = Stepper::next_h(h, std::max(err, 1.0));
      if (h_ < 1e-14) {
        // A non-finite state makes every error estimate infinite: name what went bad first.
        check_finite(rk_.y1(), t_);  // the last good instant
        throw InternalError(fmt::format("step size underflow at t = {} s", t_));
      }
      return;
    }
    if (++res_.steps_accepted > opt_.max_steps)
      throw InternalError(fmt::format("more than {} integration steps by t = {} s", opt_.max_steps, t_));
    const double t1 = to_break ? t_break : t_ + h;
    State y1 = rk_.y1();
    check_finite(y1, t1);

    // Events inside the step: the earliest crossing wins. The end snapshot is the last stage's.
    const EventValues g0 = values(*start_), g1 = values(*last_);
    double t_event = std::numeric_limits<double>::infinity();
    Ev first = Ev::count;
    for (const Watch& w : watched()) {
      const int i = static_cast<int>(w.ev);
      if (!crossed(w, g0[i], g1[i])) continue;
      const double te = locate_root(
          [&](double t) {
            Snapshot s;
            sys_.evaluate(t, dense(t), ph_, s);
            rk_.count_evaluation();
            return values(s)[i];
          },
          t_, t1, g0[i], g1[i], kEventTol_s);
      if (te < t_event) {
        t_event = te;
        first = w.ev;
      }
    }

    if (first != Ev::count) {
      emit_outputs_before(t_event);
      y_ = dense(t_event);
      normalize(y_, t_event);
      t_ = t_event;
      apply(first, t_event);
      if (!done_) settle(t_event);
      track_rail();
      record(t_event, y_);
      restart();  // the equations changed: no FSAL
      return;
    }

    emit_outputs_before(t1);
    t_ = t1;
    y_ = y1;
    normalize(y_, t1);
    track_rail();
    h_ = Stepper::next_h_accepted(h, err, err_prev_);
    err_prev_ = err;
    if (to_break) {
      at_breakpoint(t1);
      if (!done_) settle(t1);
      restart();
    } else {
      k1_ = rk_.k7();
      std::swap(start_, last_);  // the step's end is the next step's start (pointers)
    }
    emit_output_at(t1);
  }

  void track_rail() {
    if (ph_.crew != CrewMode::free) res_.rail_travel_max_ft = std::max(res_.rail_travel_max_ft, y_(kCrew));
  }

  void check_finite(const State& y, double t) const {
    static constexpr std::array<std::pair<int, const char*>, 7> parts{{{kAircraft, "aircraft position"},
                                                                       {kAircraft + 3, "aircraft velocity"},
                                                                       {kRocket, "rocket position"},
                                                                       {kRocket + 3, "rocket velocity"},
                                                                       {kRocket + 10, "rocket angular velocity"},
                                                                       {kCrew, "crewman position"},
                                                                       {kCrew + 3, "crewman velocity"}}};
    if (y.allFinite()) return;
    for (const auto& [i, what] : parts)
      if (!y.segment<3>(i).allFinite()) throw InternalError(fmt::format("NaN in the {} at t = {} s", what, t));
    throw InternalError(fmt::format("NaN in the state at t = {} s", t));
  }

  void normalize(State& y, double t) const {
    auto fix = [&](int i, const char* body) {
      const double n = y.segment<4>(i).norm();
      // Drift of order rtol per step is the integrator's; more than that is a bug upstream.
      if (std::abs(n - 1.0) > std::max(1e-6, 10.0 * opt_.rtol))
        throw InternalError(
            fmt::format("{}: attitude quaternion norm {} at t = {} s (not a unit quaternion)", body, n, t));
      y.segment<4>(i) /= n;
    };
    fix(kAircraft + 6, "aircraft");
    fix(kRocket + 6, "rocket");
    if (ph_.crew == CrewMode::free) fix(kCrew + 6, "crewman");
  }

  // ---- output rows ---------------------------------------------------------------------------
  double output_time(long k) const {
    // k * dt rounded to the nanosecond, so that the T column reads 0.015, not 0.015000000000000001.
    return std::round(static_cast<double>(k) * opt_.output_dt_s * 1e9) / 1e9;
  }

  void emit_outputs_before(double t_end) {
    if (opt_.recording == Recording::none) return;
    for (;;) {
      const double to = output_time(next_output_);
      if (to >= t_end - kSameInstant_s) break;
      record(to, dense(to));  // advances next_output_
    }
  }
  void emit_output_at(double t) {
    if (opt_.recording == Recording::none) return;
    const double to = output_time(next_output_);
    if (std::abs(to - t) <= kSameInstant_s) {
      if (done_) {
        ++next_output_;
        return;
      }               // the end row is already there
      record(t, y_);  // advances next_output_
    }
  }

  void record(double t, const State& y) {
    if (opt_.recording == Recording::none) return;
    Snapshot s;
    sys_.evaluate(t, y, ph_, s);
    const HistoryRow row = make_row(t, s);
    auto& rows = res_.history.rows;
    if (!rows.empty() && std::abs(rows.back()[T] - t) <= kSameInstant_s)
      rows.back() = row;  // right limit wins
    else
      rows.push_back(row);
    // Output rows at the same instant as an event row would duplicate it: skip ahead.
    while (std::abs(output_time(next_output_) - t) <= kSameInstant_s) ++next_output_;
  }

  HistoryRow make_row(double t, const Snapshot& s) const {
    HistoryRow r{};
    const AircraftState& A = s.aircraft;
    const Mat3 R_AE = A.R_EA.transpose();
    const AttitudeAngles ang = angles_from_R_EA(A.R_EA);
    const Vec3 w_R_E = s.R_ER * s.w_R_B;
    const Vec3 specific_M = s.R_EM.transpose() * (s.a_M_E - Vec3(0.0, -kG0_ft_s2, 0.0)) / kG0_ft_s2;
    auto put3 = [&](Column c, const Vec3& v, double scale = 1.0) {
      for (int i = 0; i < 3; ++i) r[static_cast<std::size_t>(c + i)] = v(i) * scale;
    };
    r[T] = t;
    put3(PA1, A.p_EA_E);
    put3(DPA1, A.v_EA_E);
    r[THAV] = ang.pitch_rad * kRadToDeg;
    r[THAB] = ang.heading_rad * kRadToDeg;
    r[THAR] = ang.bank_rad * kRadToDeg;
    put3(WA1, A.w_EA_A, kRadToDeg);
    r[TL] = s.line.d_ft;
    put3(PR1, s.p_R_E);
    put3(DPR1, s.v_R_E);
    r[THRV] = elevation_rad(s.R_ER.col(0)) * kRadToDeg;
    r[THRB] = heading_rad(s.R_ER.col(0)) * kRadToDeg;
    put3(WR1, w_R_E, kRadToDeg);
    put3(PM1, s.p_M_E);
    put3(DPM1, s.v_M_E);
    put3(WM1, s.w_M_E, kRadToDeg);
    put3(AMA1, R_AE * (s.p_M_E - A.p_EA_E));
    put3(GMM1, specific_M);
    const double gees = specific_M.norm();
    r[GEES] = gees;
    r[GMMV] = gees > 0.0 ? std::acos(std::clamp(specific_M.y() / gees, -1.0, 1.0)) * kRadToDeg : 0.0;
    r[GMMB] = (specific_M.x() != 0.0 || specific_M.z() != 0.0)
                  ? wrap_pi(std::atan2(specific_M.z(), specific_M.x())) * kRadToDeg
                  : 0.0;
    put3(ARA1, R_AE * (s.p_R_E - A.p_EA_E));
    r[TENSION] = s.tension_lbf;
    r[THRUST] = s.thrust_lbf;
    r[S] = ph_.crew == CrewMode::free ? std::numeric_limits<double>::quiet_NaN() : s.s_ft;
    r[LINE] = static_cast<double>(static_cast<int>(ph_.line));
    r[CREW] = static_cast<double>(static_cast<int>(ph_.crew));
    r[QR0] = s.q_ER.w();
    r[QR1] = s.q_ER.x();
    r[QR2] = s.q_ER.y();
    r[QR3] = s.q_ER.z();
    r[QM0] = s.q_EM.w();
    r[QM1] = s.q_EM.x();
    r[QM2] = s.q_EM.y();
    r[QM3] = s.q_EM.z();
    return r;
  }

  void finish() {
    // The last instant always has its row (it may already be there as an event row).
    if (opt_.recording != Recording::none &&
        (res_.history.rows.empty() || std::abs(res_.history.rows.back()[T] - t_) > kSameInstant_s))
      record(t_, y_);
    for (const auto& row : res_.history.rows)
      if (row[GEES] > res_.peak_gees) {
        res_.peak_gees = row[GEES];
        res_.peak_gees_t_s = row[T];
      }
    res_.derivative_evaluations = rk_.evaluations();
  }
};

}  // namespace

RunResult simulate(const Parameters& params, const AircraftMotion& aircraft, const RunOptions& options) {
  // The caller's mistake, named field by field, rather than a NaN met later and reported as a bug.
  if (std::vector<Problem> problems = validate(params, aircraft); !problems.empty())
    throw InputError("", std::move(problems));
  // The rows' interval: a scenario file's is checked when read ([1e-4, 1] s); one set in code
  // that is not a positive number would never reach the next row.
  if (options.recording != Recording::none && !(options.output_dt_s > 0.0 && std::isfinite(options.output_dt_s)))
    throw InputError("", "output_dt_s",
                     fmt::format("must be a positive number of seconds, got {}", options.output_dt_s));
  if (options.integrator == Integrator::bs23) {
    Runner<Bs23<kStateSize>> runner(params, aircraft, options);
    return runner.run();
  }
  if (options.integrator == Integrator::dop853) {
    Runner<Dop853<kStateSize>> runner(params, aircraft, options);
    return runner.run();
  }
  Runner<Dopri5<kStateSize>> runner(params, aircraft, options);
  return runner.run();
}

}  // namespace tres::sim
