#include "sph/scenes/scene_defaults.hpp"

namespace sph {

namespace {

/// A square box of side L with a square lattice and no moving walls of the channel's kind,
/// with the paper's fluid otherwise; m = rho0 a^2 gives the square lattice the density rho0.
CaseConfig square_box(SceneType type, double side) {
  CaseConfig c;
  c.scene.type = type;
  c.scene.lattice = LatticeType::square;
  c.domain.width = side;
  c.domain.length = side;
  c.fluid.particle_mass = c.fluid.density * c.domain.spacing * c.domain.spacing;
  c.walls.left_velocity = 0.0;
  c.walls.right_velocity = 0.0;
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
      // The paper's fluid in a box of side 9 (30 x 30 particles), U = 0.2 as the Couette V0:
      // nu0 gamma_dot / K = 0.086 (Newtonian by the paper's criterion), Re = 1.8. The kinetic
      // energy decays as exp(-16 pi^2 nu0 t / L^2) = exp(-1.95 t): t = 2 leaves 2% of it.
      // The paper's resolution and fluid (a = 0.3, r_c = 1, rho0 = 12.78, nu0 = 1, K = 1.625,
      // dt = 0.02); m = rho0 a^2 = 1.1502 (the paper's m = 1 belongs to its hexagonal lattice).
      CaseConfig c = square_box(type, 9.0);
      c.scene.velocity = 0.2;
      c.time.end = 2.0;
      c.output.every = 0.02;
      c.output.profiles_every = 0.0;
      c.output.snapshots_every = 0.5;
      c.output.checkpoint_every = 1.0;
      return c;
    }
    case SceneType::cavity: {
      // Ghia et al.'s cavity at Re = U L / nu0 = 100 in the field's unit box: L = 1, U = 1,
      // nu0 = 0.01, rho0 = 1, 50 x 50 particles, h = dx with the quintic kernel (r_c = 3 dx),
      // m = rho0 dx^2. The field's c0 = 10 U (K = 100) stops unstable at t < 2 in plain SPH
      // (docs/flows/README.md); c0 = 5 U (K = 25, Ma = 0.2) with dt = 0.25 h / c0 / 4 runs.
      CaseConfig c = square_box(type, 1.0);
      c.scene.velocity = 1.0;
      c.domain.spacing = 0.02;
      c.domain.reference_spacing = 0.02;
      c.kernel.cutoff = 0.06;
      c.fluid.density = 1.0;
      c.fluid.particle_mass = 0.02 * 0.02;
      c.fluid.viscosity = 0.01;
      c.fluid.stiffness = 25.0;
      c.time.dt = 2.5e-4;
      c.time.end = 15.0;
      c.neighbors.skin = 0.1;
      c.output.every = 0.1;
      c.output.profiles_every = 0.0;
      c.output.snapshots_every = 5.0;
      c.output.checkpoint_every = 5.0;
      return c;
    }
  }
  return CaseConfig{};
}

}  // namespace sph
