#pragma once
// Everything one fluid-particle pair interaction needs, resolved once per step, and the
// interaction itself: eq. (5) between fluid particles, with eq. (8) when j is a boundary
// particle. Used by the hot force loop and by the observers, so both see the same physics.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include "sph/boundary/fictitious_velocity.hpp"
#include "sph/core/periodic.hpp"
#include "sph/core/vec2.hpp"
#include "sph/kernels/kernel.hpp"
#include "sph/particles/particles.hpp"
#include "sph/physics/momentum_terms.hpp"

namespace sph {

/// The pair quantities, computed once per pair and handed to every term (STYLE 2).
struct PairGeometry {
  double dx, dy;  ///< x_ij = x_i - x_j (minimum image in y)
  double F;       ///< (1/r) dW/dr at r_ij
};

/// The parts of dv_i/dt due to particle j, kept apart for the observers.
struct PairAcceleration {
  Vec2 pressure;  ///< -m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij
  Vec2 viscous;   ///< m_j (mu_i+mu_j) v_ij F_ij / (rho_i rho_j)
  Vec2 v_ij;      ///< v_i - v_j, with j's fictitious velocity if it is a boundary particle
};

template <SmoothingKernel Kernel>
struct PairTerms {
  Kernel kernel;
  double cutoff2;
  PeriodicY periodic;
  double mass;
  double mu;         ///< dynamic viscosity, the same for every particle (eq. 10: mu_i = mu0)
  double beta_max;   ///< cap of eq. (8)
  bool neumann;      ///< boundary particles take the fluid particle's rho and P
  double width;      ///< L: the right wall plane is x = L, the left one x = 0
  double left_wall_velocity, right_wall_velocity;

  /// The interaction of fluid particle i with particle j of `particles`, for a pair inside
  /// the cut-off with geometry g.
  [[nodiscard]] PairAcceleration interact(const Particles& particles, std::size_t i, std::size_t j,
                                          const PairGeometry& g) const {
    const double rho_i = particles.rho[i], p_i = particles.p[i];
    double rho_j = particles.rho[j], p_j = particles.p[j];
    Vec2 v_ij{particles.vx[i] - particles.vx[j], particles.vy[i] - particles.vy[j]};
    if (j >= particles.n_fluid) {
      // Boundary particle: fictitious velocity of eq. (8), v_i - v_j = beta (v_i - V).
      const bool left = particles.kind[j] == ParticleKind::left_wall;
      const double d_i = left ? particles.x[i] : width - particles.x[i];
      const double V = left ? left_wall_velocity : right_wall_velocity;
      const double beta = no_slip_factor(d_i, particles.wall_distance[j], beta_max);
      v_ij = {beta * particles.vx[i], beta * (particles.vy[i] - V)};
      if (neumann) { rho_j = rho_i; p_j = p_i; }
    }
    const double pressure = pressure_pair_coefficient(mass, p_i, rho_i, p_j, rho_j) * g.F;
    const double viscous = morris_viscous_coefficient(mass, mu, mu, rho_i, rho_j, g.F);
    return {{pressure * g.dx, pressure * g.dy}, {viscous * v_ij.x, viscous * v_ij.y}, v_ij};
  }

  /// Calls f(j, geometry) for every neighbour j of i within the cut-off.
  template <class F>
  void for_each_pair(const Particles& particles, std::size_t i, std::span<const std::int32_t> neighbors,
                     F&& f) const {
    const double xi = particles.x[i], yi = particles.y[i];
    for (const std::int32_t j : neighbors) {
      const double dx = xi - particles.x[j];
      const double dy = periodic.minimum_image(yi - particles.y[j]);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= cutoff2) continue;
      f(static_cast<std::size_t>(j), PairGeometry{dx, dy, kernel.dW_dr_over_r(std::sqrt(r2))});
    }
  }
};

}  // namespace sph
