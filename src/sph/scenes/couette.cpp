// The paper's plane Couette flow (section 2): walls x = 0 (wall 0, "left") and x = L (wall 1,
// "right") translating in y with walls.left_velocity / right_velocity, ramped over
// walls.ramp_time; y periodic with period H = domain.length; the lattice of
// particles/couette_lattice.cpp. Its lists keep the shear-fit rebuild bound (verlet_list.hpp).
#include "sph/particles/couette_lattice.hpp"
#include "sph/scenes/scene.hpp"

namespace sph {

namespace {

/// The channel's two walls: x = 0 with normal +x, x = L with normal -x, both moving in y.
Walls channel_walls(const CaseConfig& c, double v_left, double v_right) {
  const double L = c.domain.width, ramp = c.walls.ramp_time;
  return {Wall{"left", {0.0, 0.0}, {1.0, 0.0}, {0.0, ramp}, {v_left, ramp}, WallMotion::translating},
          Wall{"right", {L, 0.0}, {-1.0, 0.0}, {0.0, ramp}, {v_right, ramp}, WallMotion::translating}};
}

}  // namespace

SceneSetup make_couette_scene(const CaseConfig& c) {
  return {make_couette_lattice(c), Box::periodic_in_y(c.domain.length),
          channel_walls(c, c.walls.left_velocity, c.walls.right_velocity), RebuildPolicy::shear_fit};
}

SceneSetup make_poiseuille_scene(const CaseConfig& c) {
  // The same channel with resting walls; the flow is driven by fluid.body_force (eq. 5's g).
  return {make_couette_lattice(c), Box::periodic_in_y(c.domain.length), channel_walls(c, 0.0, 0.0),
          RebuildPolicy::shear_fit};
}

}  // namespace sph
