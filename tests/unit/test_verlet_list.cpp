// Neighbour lists against a brute-force N^2 search (Cabana's rule), periodic wrap included,
// and the skin logic.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "sph/neighbors/verlet_list.hpp"

namespace {

sph::Particles random_particles(std::size_t n, double width, double H, std::uint64_t seed) {
  sph::Particles p;
  p.resize(n);
  p.n_fluid = n;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, width), uy(0.0, H);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = ux(rng);
    p.y[i] = uy(rng);
    p.id[i] = static_cast<std::int32_t>(i);
  }
  return p;
}

/// Pairs (by id) within radius, brute force with the minimum image in y.
std::set<std::pair<int, int>> brute_force(const sph::Particles& p, double radius, const sph::PeriodicY& py) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (i == j) continue;
      const double dx = p.x[i] - p.x[j], dy = py.minimum_image(p.y[i] - p.y[j]);
      if (dx * dx + dy * dy < radius * radius) pairs.insert({p.id[i], p.id[j]});
    }
  return pairs;
}

std::set<std::pair<int, int>> from_list(const sph::Particles& p, const sph::VerletList& list, double radius) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < list.n_centres(); ++i)
    for (const auto j : list.neighbors_of(i)) {
      const double dx = p.x[i] - p.x[j], dy = list.periodic().minimum_image(p.y[i] - p.y[j]);
      if (dx * dx + dy * dy < radius * radius) pairs.insert({p.id[i], p.id[j]});
    }
  return pairs;
}

TEST(VerletList, FindsExactlyTheBruteForcePairsWithPeriodicWrap) {
  const sph::PeriodicY py{6.0};
  sph::Particles p = random_particles(600, 4.0, py.length, 7);
  sph::VerletList list(1.0, 0.2, py, p.size());
  list.rebuild(p);
  // Within r_c + skin the list holds every pair; filtered to r_c it equals brute force.
  EXPECT_EQ(from_list(p, list, 1.2), brute_force(p, 1.2, py));
  EXPECT_EQ(from_list(p, list, 1.0), brute_force(p, 1.0, py));
  // Some pairs really cross the periodic boundary, so the wrap is exercised.
  int wrapped = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const auto j : list.neighbors_of(i)) wrapped += std::abs(p.y[i] - p.y[j]) > 3.0;
  EXPECT_GT(wrapped, 0);
}

TEST(VerletList, ListsAreSortedAndKeepPairsWithinCutoffWhileParticlesMoveLessThanHalfTheSkin) {
  const sph::PeriodicY py{6.0};
  sph::Particles p = random_particles(500, 5.0, py.length, 11);
  sph::VerletList list(1.0, 0.2, py, p.size());
  list.rebuild(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto n = list.neighbors_of(i);
    EXPECT_TRUE(std::is_sorted(n.begin(), n.end()));
  }
  // Move every particle by just under skin/2 in a random direction: no rebuild needed, and
  // the stale list still contains every pair now within r_c.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double a = angle(rng);
    p.x[i] += 0.099 * std::cos(a);
    p.y[i] = py.wrap(p.y[i] + 0.099 * std::sin(a));
  }
  EXPECT_FALSE(list.needs_rebuild(p));
  EXPECT_EQ(from_list(p, list, 1.0), brute_force(p, 1.0, py));
  p.x[17] += 0.02;  // now beyond skin/2 from where it was at the build
  EXPECT_TRUE(list.needs_rebuild(p));
}

TEST(VerletList, NaNPositionForcesARebuild) {
  const sph::PeriodicY py{6.0};
  sph::Particles p = random_particles(50, 3.0, py.length, 5);
  sph::VerletList list(1.0, 0.2, py, p.size());
  list.rebuild(p);
  p.x[3] = std::nan("");
  EXPECT_TRUE(list.needs_rebuild(p));
}

TEST(VerletList, ResortKeepsFluidFirstAndIdsStable) {
  const sph::PeriodicY py{6.0};
  sph::Particles p = random_particles(300, 4.0, py.length, 9);
  p.n_fluid = 200;
  for (std::size_t i = 200; i < 300; ++i) p.kind[i] = sph::ParticleKind::right_wall;
  const auto before = p;
  sph::VerletList list(1.0, 0.1, py, p.size());
  list.rebuild(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto k = static_cast<std::size_t>(p.id[i]);
    EXPECT_EQ(p.x[i], before.x[k]);
    EXPECT_EQ(i < 200, k < 200) << "fluid particles must stay first";
  }
}

}  // namespace
