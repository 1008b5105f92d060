#pragma once
// Scenes: the geometry of a flow as data (issue 11). A scene turns the case's keys into what
// the solver runs: particles (fluid first, with their initial velocities; boundary particles
// with their wall, initial position and distance behind the wall plane), the box
// (periodicity), the walls (planes and motions) and the neighbour lists' rebuild policy.
// Simulation takes this setup and knows no geometry; the observers of each scene
// (analysis/scene_observer.hpp) know what to measure in it. One file per scene:
//   couette.cpp       the paper's plane Couette flow (walls x = 0 and x = L moving in y)
//   poiseuille.cpp    body force along y between resting walls at x = 0 and x = L
//   taylor_green.cpp  doubly periodic decaying vortex, no walls
//   cavity.cpp        lid-driven square cavity, lid y = L moving in +x, three resting walls
#include <string_view>

#include "sph/boundary/wall.hpp"
#include "sph/core/box.hpp"
#include "sph/neighbors/verlet_list.hpp"
#include "sph/particles/particles.hpp"
#include "sph/scenes/scene_defaults.hpp"
#include "sph/simulation/case_config.hpp"

namespace sph {

struct SceneSetup {
  Particles particles;
  Box box;
  Walls walls;
  RebuildPolicy rebuild = RebuildPolicy::max_displacement;
};

/// The case's scene at t = 0 (walls placed at t = 0 by the solver).
SceneSetup make_scene(const CaseConfig& config);

SceneSetup make_couette_scene(const CaseConfig& config);
SceneSetup make_poiseuille_scene(const CaseConfig& config);
SceneSetup make_taylor_green_scene(const CaseConfig& config);
SceneSetup make_cavity_scene(const CaseConfig& config);

std::string_view scene_name(SceneType type);
/// In words, for the run header: "plane Couette flow", ...
std::string_view scene_description(SceneType type);

/// The Taylor-Green initial field u = -U cos(kx) sin(ky), v = U sin(kx) cos(ky), k = 2 pi/L.
Vec2 taylor_green_velocity(double x, double y, double U, double L);

/// The characteristic scales that enter the paper's number nu0 gamma_dot / K (eq. 11) and
/// Re, per scene (docs/flows/README.md):
///   couette       gamma_dot = |V_right - V_left| / L, U = max |V|,     Re = U L / nu0
///   poiseuille    gamma_dot = g L / (2 nu0) (wall), U = g L^2/(8 nu0),  Re = U L / nu0
///   taylor_green  gamma_dot = 2 pi U / L (at t = 0), U,                 Re = U L / nu0
///   cavity        gamma_dot = U / L,                 U = lid speed,     Re = U L / nu0
struct FlowScales {
  double shear_rate;
  double velocity;
  double length;
  const char* shear_rate_definition;
  const char* velocity_definition;
};
FlowScales flow_scales(const CaseConfig& config);

}  // namespace sph
