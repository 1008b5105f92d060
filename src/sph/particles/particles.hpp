#pragma once
// Particle data as plain arrays (structure of arrays), fluid particles first, boundary
// particles after. All particles have the same mass (the paper's lattice of equal masses),
// stored once.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sph {

enum class ParticleKind : std::uint8_t { fluid = 0, left_wall = 1, right_wall = 2 };

struct Particles {
  std::size_t n_fluid = 0;  ///< particles [0, n_fluid) are fluid, the rest boundary
  double mass = 1.0;

  std::vector<double> x, y;     ///< position; y in [0, H)
  std::vector<double> vx, vy;   ///< velocity (boundary: the wall's velocity)
  std::vector<double> ax, ay;   ///< acceleration from the last force evaluation
  std::vector<double> rho, p;   ///< density (eq. 4) and pressure (eq. 6)
  std::vector<double> y_wall0;  ///< boundary: y at t = 0, so the wall moves exactly (fluid: unused)
  std::vector<double> wall_distance;  ///< boundary: normal distance d_j to its wall plane (eq. 8)
  std::vector<ParticleKind> kind;
  std::vector<std::int32_t> id;  ///< index in the initial lattice, stable under re-sorting

  [[nodiscard]] std::size_t size() const { return x.size(); }
  [[nodiscard]] std::size_t n_boundary() const { return size() - n_fluid; }

  void resize(std::size_t n) {
    for (auto* v : {&x, &y, &vx, &vy, &ax, &ay, &rho, &p, &y_wall0, &wall_distance}) v->assign(n, 0.0);
    kind.assign(n, ParticleKind::fluid);
    id.assign(n, 0);
  }
};

/// Applies a permutation (new index k holds old particle order[k]) to every array.
void permute_particles(Particles& particles, const std::vector<std::int32_t>& order);

}  // namespace sph
