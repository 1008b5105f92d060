// Body force (eq. 5's g): at rest between resting walls every fluid particle first
// accelerates with g exactly, and the flow then develops into plane Poiseuille flow,
// v = g x (L - x) / (2 nu) (Morris et al. 1997's second benchmark).
#include <gtest/gtest.h>

#include <cmath>

#include "sph/analysis/velocity_profile.hpp"
#include "sph/simulation/observation.hpp"

namespace {

sph::CaseConfig poiseuille_case() {
  sph::CaseConfig c;
  c.walls.right_velocity = 0.0;
  c.fluid.body_force = {0.0, 1e-3};
  // K = 0.05 keeps nu0*gamma_dot/K >= 0.1 over most of the channel. With K = 1.625 the
  // low-shear centre is in the paper's elastic regime (ratio -> 0 where gamma_dot -> 0) and
  // the profile flattens there by 10%: the elastic effect itself, not a wall error.
  // Ma = 0.0125/sqrt(0.05) = 0.056, so compressibility stays below 0.3%.
  c.fluid.stiffness = 0.05;
  return c;
}

TEST(BodyForce, AcceleratesEveryParticleByGAtRest) {
  // On the perfect lattice at rest the y-forces of all pairs cancel by symmetry (pressure)
  // or vanish (no velocity differences), so a_y = g_y to round-off.
  const sph::Simulation sim(poiseuille_case());
  for (std::size_t i = 0; i < sim.particles().n_fluid; ++i) EXPECT_NEAR(sim.particles().ay[i], 1e-3, 1e-12);
}

TEST(BodyForce, DrivesPlanePoiseuilleFlow) {
  sph::Simulation sim(poiseuille_case());
  // Slowest mode decays as exp(-pi^2 nu t / L^2): by t = 150, e^-14.8 ~ 4e-7 of it remains.
  while (sim.time() < 150.0 - 1e-9) sim.step();
  const auto edges = sph::column_bin_edges(std::span<const double>(sim.particles().x.data(), 760), 10.0, 0.05);
  const double v_max = 1e-3 * 100.0 / 8.0;  // g L^2 / (8 nu) = 0.0125 at the centre
  double worst = 0.0;
  for (const auto& b : sph::velocity_profile(sim.particles(), edges))
    worst = std::max(worst, std::abs(b.v_mean - 1e-3 * b.x * (10.0 - b.x) / 2.0));
  // Measured: 0.46% of the centre velocity (Morris et al. 1997 report ~0.5% for this
  // benchmark); 1% leaves room for round-off-level scheme changes.
  EXPECT_LT(worst / v_max, 0.01);
}

}  // namespace
