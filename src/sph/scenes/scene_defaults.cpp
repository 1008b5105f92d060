#include "sph/scenes/scene_defaults.hpp"

namespace sph {

namespace {

/// The field's unit-box benchmark (Adami, Hu & Adams 2013; PySPH's examples): L = 1, U = 1,
/// Re = U L / nu0 = 100, rho0 = 1, c0 = 10 U (K = c0^2 = 100), 50 x 50 particles on a square
/// lattice, h = dx with the quintic kernel (support r_c = 3 h), m = rho0 dx^2, and the CFL limit
/// 0.25 h / c0 as the time step.
CaseConfig unit_box_benchmark(SceneType type) {
  CaseConfig c;
  c.scene.type = type;
  c.scene.velocity = 1.0;
  c.scene.lattice = LatticeType::square;
  c.domain.width = 1.0;
  c.domain.length = 1.0;
  c.domain.spacing = 0.02;
  c.domain.reference_spacing = 0.02;
  c.domain.lattice = LatticePlacement::centred;
  c.kernel.cutoff = 0.06;
  c.fluid.density = 1.0;
  c.fluid.particle_mass = 1.0 * 0.02 * 0.02;
  c.fluid.viscosity = 0.01;
  c.fluid.stiffness = 100.0;
  c.walls.left_velocity = 0.0;
  c.walls.right_velocity = 0.0;
  c.time.dt = 5e-4;
  c.neighbors.skin = 0.1;
  return c;
}

}  // namespace

CaseConfig scene_defaults(SceneType type) {
  switch (type) {
    case SceneType::couette: return CaseConfig{};
    case SceneType::poiseuille: {
      // The paper's channel and fluid with resting walls and g along y chosen so that the
      // steady centreline velocity g L^2 / (8 nu0) is 0.2, the Couette default's V0.
      CaseConfig c;
      c.scene.type = type;
      c.walls.right_velocity = 0.0;
      c.fluid.body_force = {0.0, 8.0 * 0.2 * c.fluid.viscosity / (c.domain.width * c.domain.width)};
      return c;
    }
    case SceneType::taylor_green: {
      CaseConfig c = unit_box_benchmark(type);
      c.time.end = 2.0;
      c.output.every = 0.01;
      c.output.profiles_every = 0.0;
      c.output.snapshots_every = 0.5;
      c.output.checkpoint_every = 1.0;
      return c;
    }
    case SceneType::cavity: {
      CaseConfig c = unit_box_benchmark(type);
      c.time.end = 30.0;
      c.output.every = 0.1;
      c.output.profiles_every = 0.0;
      c.output.snapshots_every = 5.0;
      c.output.checkpoint_every = 10.0;
      return c;
    }
  }
  return CaseConfig{};
}

}  // namespace sph
