// The scenes (issue 11) end to end: walls of any orientation and a periodic x (the paper's
// channel turned by 90 degrees), the Poiseuille scene against its analytic series, the
// Taylor-Green decay, the cavity against Ghia et al. (1982).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "sph/analysis/poiseuille_series.hpp"
#include "sph/analysis/velocity_profile.hpp"
#include "sph/scenes/scene.hpp"
#include "sph/simulation/observation.hpp"
#include "sph/simulation/simulation.hpp"

namespace {

/// The Couette channel with x and y exchanged: walls y = 0 and y = L moving in x, periodic in x.
/// A reflection of the plane, under which eqs. (4)-(8) are invariant.
sph::SceneSetup swapped_channel(const sph::CaseConfig& c) {
  sph::SceneSetup s = sph::make_couette_scene(c);
  sph::Particles& p = s.particles;
  std::swap(p.x, p.y);
  std::swap(p.x0, p.y0);
  std::swap(p.vx, p.vy);
  for (sph::Wall& w : s.walls) {
    std::swap(w.point.x, w.point.y);
    std::swap(w.normal.x, w.normal.y);
    std::swap(w.velocity_x, w.velocity_y);
  }
  s.box = sph::Box::periodic_in_x(c.domain.length);
  s.rebuild = sph::RebuildPolicy::max_displacement;
  return s;
}

TEST(RotatedChannel, WallsNormalToYWithPeriodicXGiveTheSameFlow) {
  sph::CaseConfig c;  // the paper's Fig. 3 case, V0 = 0.2 at once
  sph::Simulation plain(c, sph::make_couette_scene(c));
  sph::Simulation turned(c, swapped_channel(c));
  for (int s = 0; s < 400; ++s) {
    plain.step();
    turned.step();
  }
  // Particle by particle (by lattice id): the same state with x and y exchanged. The two runs
  // sort and sum in other orders (the cell rows run along the channel in one, across it in the
  // other), so they agree to round-off, not bit for bit: 1e-12 of the wall speed (velocities)
  // and of the spacing (positions) after 400 steps of a stable laminar flow leaves a margin of
  // 1e3 over the ~1e-15 per-step differences.
  const sph::Particles &a = plain.particles(), &b = turned.particles();
  std::vector<std::size_t> at(a.size());
  for (std::size_t i = 0; i < b.size(); ++i) at[static_cast<std::size_t>(b.id[i])] = i;
  double dv = 0.0, dx = 0.0;
  for (std::size_t i = 0; i < a.n_fluid; ++i) {
    const std::size_t k = at[static_cast<std::size_t>(a.id[i])];
    dv = std::max({dv, std::abs(a.vy[i] - b.vx[k]), std::abs(a.vx[i] - b.vy[k])});
    dx = std::max({dx, std::abs(a.x[i] - b.y[k]), std::abs(plain.box().minimum_image_y(a.y[i] - b.x[k]))});
  }
  EXPECT_LT(dv, 1e-12 * 0.2);
  EXPECT_LT(dx, 1e-12 * 0.3);
  EXPECT_GT(turned.neighbors().builds(), 1);  // the lists were rebuilt across the x seam
}

}  // namespace
