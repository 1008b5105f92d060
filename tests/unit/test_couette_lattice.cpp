// The paper's initial lattice (SPEC 2): particle counts, wall layers, distances to the walls,
// and the summation density of the perfect lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sph/particles/couette_lattice.hpp"
#include "sph/simulation/simulation.hpp"

namespace {

sph::CaseConfig at_spacing(double a) {
  sph::CaseConfig c;
  c.domain.spacing = a;
  return c;
}

TEST(CouetteLattice, GivesThePapersFourParticleCounts) {
  EXPECT_EQ(sph::couette_fluid_count(at_spacing(0.3)), 760u);
  EXPECT_EQ(sph::couette_fluid_count(at_spacing(0.2)), 1710u);
  EXPECT_EQ(sph::couette_fluid_count(at_spacing(0.15)), 3080u);
  EXPECT_EQ(sph::couette_fluid_count(at_spacing(0.12)), 4800u);
}

TEST(CouetteLattice, PlacesColumnsAsTheSpecSays) {
  const sph::Particles p = sph::make_couette_lattice(at_spacing(0.3));
  ASSERT_EQ(p.n_fluid, 760u);
  EXPECT_EQ(p.n_boundary(), 2u * 4u * 20u);  // four boundary columns of 20 per wall
  double x_min = 1e9, x_max = -1e9;
  for (std::size_t i = 0; i < p.n_fluid; ++i) {
    x_min = std::min(x_min, p.x[i]);
    x_max = std::max(x_max, p.x[i]);
  }
  // SPEC 2: first fluid column 0.189 from the left wall, last 0.198 from the right one.
  EXPECT_NEAR(x_min, 0.189, 5e-4);
  EXPECT_NEAR(10.0 - x_max, 0.198, 5e-4);
  for (std::size_t j = p.n_fluid; j < p.size(); ++j) {
    EXPECT_GT(p.wall_distance[j], 0.0);
    EXPECT_LT(p.wall_distance[j], 1.0);
  }
}

TEST(CouetteLattice, CentredPlacementIsSymmetric) {
  sph::CaseConfig c = at_spacing(0.3);
  c.domain.lattice = sph::LatticePlacement::centred;
  const sph::Particles p = sph::make_couette_lattice(c);
  ASSERT_EQ(p.n_fluid, 760u);
  const double x_min = *std::min_element(p.x.begin(), p.x.begin() + 760);
  const double x_max = *std::max_element(p.x.begin(), p.x.begin() + 760);
  EXPECT_NEAR(x_min, 0.1936, 5e-4);  // SPEC 2
  EXPECT_NEAR(10.0 - x_max, x_min, 1e-12);
}

TEST(CouetteLattice, ScalesMassAndCutoffWithResolution) {
  const sph::Resolution r = sph::resolution_of(at_spacing(0.15));
  EXPECT_DOUBLE_EQ(r.cutoff, 0.5);
  EXPECT_DOUBLE_EQ(r.mass, 0.25);
}

TEST(CouetteLattice, SummationDensityOfThePerfectLatticeIs12_83) {
  // SPEC 2: the summation density of the lattice is 12.83 (mass per lattice cell area
  // 1/(0.3^2 sqrt(3)/2) = 12.830; the quintic sum on the lattice reproduces it to ~1e-4).
  // Interior particles (at least one cut-off from both walls) have full support.
  for (double a : {0.3, 0.2, 0.12}) {
    const sph::Simulation sim(at_spacing(a));
    const sph::Particles& p = sim.particles();
    for (std::size_t i = 0; i < p.n_fluid; ++i) {
      if (p.x[i] < 1.0 || p.x[i] > 9.0) continue;
      EXPECT_NEAR(p.rho[i], 12.83, 2e-3) << "a = " << a << ", x = " << p.x[i];
    }
  }
}

TEST(CouetteLattice, PerturbationIsSeededAndBounded) {
  sph::CaseConfig c = at_spacing(0.3);
  c.initial.perturbation = 0.1;
  c.initial.seed = 42;
  const sph::Particles a = sph::make_couette_lattice(c), b = sph::make_couette_lattice(c);
  const sph::Particles flat = sph::make_couette_lattice(at_spacing(0.3));
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  double max_dx = 0.0;
  for (std::size_t i = 0; i < a.n_fluid; ++i) max_dx = std::max(max_dx, std::abs(a.x[i] - flat.x[i]));
  EXPECT_GT(max_dx, 0.0);
  EXPECT_LE(max_dx, 0.1 * 0.3);
  c.initial.seed = 43;
  EXPECT_NE(sph::make_couette_lattice(c).x, a.x);
}

}  // namespace
