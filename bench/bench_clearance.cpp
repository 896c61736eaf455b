// judge_clearance on a typical synthetic run: 701 samples at 0.005 s (3.5 s), up the rail to
// emergence at 0.4 s, then drifting aft over the tail while tumbling, inside the aircraft's grown
// box for about 1 s; the rocket pulling 10 ft ahead on the line until release at 0.9 s. The
// aircraft's surfaces (the tree) are built once outside the timed loop, as a sweep does.
// Figure recorded in docs/performance.md, "Clearance".
#include <benchmark/benchmark.h>

#include <cmath>

#include "tres/assets/model.hpp"
#include "tres/judge/clearance.hpp"

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

tres::judge::Track typical_track() {
  constexpr double kGamm = 7.0 * M_PI / 180.0;
  const Vector3d u_A(-std::sin(kGamm), std::cos(kGamm), 0.0);
  const double t_e = 0.4;
  const double a = 2.0 * 4.0 / (t_e * t_e);  // 4 ft of rail
  tres::judge::Track track;
  for (int k = 0; k <= 700; ++k) {
    const double t = 0.005 * k;
    tres::judge::PoseSample s;
    s.t_s = t;
    double pitch = kGamm;
    if (t <= t_e) {
      s.p_AM_A = 0.5 * a * t * t * u_A;
    } else {
      const double tau = t - t_e;
      // Relative to the aircraft: drag carries him aft, gravity down, a little sideslip.
      s.p_AM_A = 4.0 * u_A + a * t_e * tau * u_A + 0.5 * Vector3d(-60.0, -25.0, 3.0) * tau * tau;
      pitch = kGamm - 1.2 * tau;
    }
    s.q_AM = Quaterniond(Eigen::AngleAxisd(pitch, Vector3d::UnitZ()));
    const Vector3d pull = Vector3d(-0.3, 0.95, 0.05).normalized();
    s.q_AR = Quaterniond::FromTwoVectors(Vector3d::UnitX(), pull);
    s.p_AR_A = s.p_AM_A + s.q_AM * Vector3d(0.0, 1.5, 0.0) + (10.0 + 1.2) * pull;
    s.line_attached = t < 0.9;
    track.samples.push_back(s);
  }
  track.emergence_s = t_e;
  track.release_s = 0.9;
  track.deploy_s = 0.09;
  return track;
}

void BM_JudgeClearanceTypicalRun(benchmark::State& state) {
  const tres::judge::AircraftSurfaces surfaces(tres::assets::load_aircraft());
  const tres::judge::Track track = typical_track();
  const tres::judge::BodySizes sizes;
  for (auto _ : state) {
    auto r = tres::judge::judge_clearance(surfaces, track, sizes);
    benchmark::DoNotOptimize(r);
  }
  const auto r = tres::judge::judge_clearance(surfaces, track, sizes);
  state.counters["crew_min_ft"] = r.strike ? r.strike->at.distance_ft : 0.0;
  state.counters["crew_t_s"] = r.strike ? r.strike->t_s : 0.0;
  state.counters["miss_ft"] = r.miss ? r.miss->at.distance_ft : 0.0;
}
BENCHMARK(BM_JudgeClearanceTypicalRun)->Unit(benchmark::kMicrosecond);

void BM_CapsuleQuery(benchmark::State& state) {
  // One crewman capsule just above the cockpit: the query every substep makes.
  const tres::judge::AircraftSurfaces surfaces(tres::assets::load_aircraft());
  for (auto _ : state) {
    auto p = surfaces.capsule({-0.5, 1.0, 0.1}, {-0.9, 7.0, 0.1}, 0.75);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_CapsuleQuery)->Unit(benchmark::kMicrosecond);

void BM_BuildSurfaces(benchmark::State& state) {
  const tres::assets::Model model = tres::assets::load_aircraft();
  for (auto _ : state) {
    tres::judge::AircraftSurfaces s(model);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_BuildSurfaces)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
