#pragma once
// Shared by the animation tests and the benchmark: a one-row (or analytic) history built in
// memory, box-built stand-ins for the rocket and the crewman (with the aircraft's from
// tests/render/fixture.hpp) so that the golden frame changes only when the renderer or the
// stack does, not when assets/ regenerates the real models.
#include <cmath>
#include <map>
#include <string>

#include "../render/fixture.hpp"
#include "tres/render/run_data.hpp"
#include "tres/render/scene.hpp"
#include "tres/render/scene_renderer.hpp"

namespace tres::render::test_support {

/// A history holding the animation's columns; `rows` maps column name to its values.
inline History make_history(const std::map<std::string, std::vector<double>>& rows) {
  History h;
  h.file = "memory/history.csv";
  for (const model::Column c : StateTrack::required_columns()) {
    const std::string_view name = model::name(c);
    h.names.emplace_back(name);
    const auto it = rows.find(std::string(name));
    h.columns.push_back(it != rows.end() ? it->second : std::vector<double>{});
  }
  // Columns left out are zeros (the quaternions' scalar parts default to 1).
  std::size_t n = 0;
  for (const auto& c : h.columns) n = std::max(n, c.size());
  for (std::size_t i = 0; i < h.names.size(); ++i) {
    if (h.columns[i].empty()) h.columns[i].assign(n, (h.names[i] == "QM0" || h.names[i] == "QR0") ? 1.0 : 0.0);
  }
  return h;
}

inline assets::Model box_rocket() {
  assets::Model m;
  m.name = "rocket";
  m.parts.push_back(box_part("body", {-1.2, -0.15, -0.15}, {0.8, 0.15, 0.15}));
  m.parts.back().base_color = {0.75F, 0.2F, 0.15F};
  m.parts.push_back(box_part("nose", {0.8, -0.08, -0.08}, {1.16, 0.08, 0.08}));
  m.markers.push_back({"tie_point", "rocket", {-1.2, 0.0, 0.0}});
  return m;
}

inline assets::Model box_crewman() {
  assets::Model m;
  m.name = "crewman";
  m.parts.push_back(box_part("torso", {-0.4, -0.5, -0.7}, {0.4, 2.0, 0.7}));
  m.parts.back().base_color = {0.3F, 0.36F, 0.22F};
  m.parts.push_back(box_part("head", {-0.35, 2.0, -0.3}, {0.35, 2.5, 0.3}));
  m.parts.back().base_color = {0.85F, 0.85F, 0.8F};
  m.parts.push_back(box_part("legs", {-0.3, -3.5, -0.5}, {0.3, -0.5, 0.5}));
  m.parts.back().base_color = {0.3F, 0.36F, 0.22F};
  return m;
}

/// The library and setup of the box models.
struct BoxScene {
  assets::Model aircraft = box_aircraft(), rocket = box_rocket(), crewman = box_crewman();
  MeshLibrary library;
  SceneSetup setup;
  explicit BoxScene(const std::string& camera = "aircraft") {
    for (const assets::Model* m : {&aircraft, &rocket, &crewman}) {
      library.add(*m);
      add_model_parts(setup, *m);
    }
    setup.camera = camera;
    setup.title = "Condition 1: box-model test scene";
    setup.rail_length_ft = 3.0;
  }
};

/// A mid-escape instant: the crewman 6 ft up the rail direction, the rocket 10 ft above him
/// and burning, the aircraft pitched 4 deg and rolled 20 deg.
inline SceneState mid_escape_state() {
  SceneState s;
  s.t_s = 0.25;
  s.q_EA = aircraft_attitude(4.0, 0.0, 20.0);
  s.p_AM_A = {-1.0, 6.0, 0.3};
  s.q_EM = s.q_EA * Eigen::Quaterniond(Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ()));
  s.p_AR_A = {-3.0, 17.0, 0.5};
  s.q_ER = s.q_EA * Eigen::Quaterniond(Eigen::AngleAxisd(1.4, Eigen::Vector3d::UnitZ()));
  s.thrust_lbf = 1800.0;
  s.gees = 9.5;
  s.line = 1;
  s.crew = 2;
  return s;
}

}  // namespace tres::render::test_support
