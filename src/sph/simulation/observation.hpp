#pragma once
// What every scene measures at an output time (the common part of the observers,
// observers/scene_observer.hpp): the force of each wall on the fluid, energy, momentum,
// density fluctuation, the nominal dissipation of eqs. (16)-(17), and per fluid particle the
// SPH velocity gradient's shear rate and the force of the boundary particles. Observers read the
// state; they never change it. Sums are taken serially in particle order: the same numbers
// whatever the thread count.
#include <vector>

#include "sph/core/vec2.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph {

struct FlowObservation {
  double t = 0.0;
  std::vector<Vec2> wall_force;  ///< per wall: force of its particles on the fluid
  double kinetic_energy = 0.0;
  Vec2 momentum;
  double density_deviation = 0.0;    ///< max |rho - rho0| / rho0 over fluid particles
  double dissipation_nominal = 0.0;  ///< eqs. (16)-(17): sum_i (m/rho_i) mu0 gamma_dot_i^2
  double max_speed = 0.0;
  /// Per fluid particle and wall (index i * n_walls + w): the force of that wall's particles.
  std::vector<Vec2> particle_wall_force;
  /// Per fluid particle: the local shear rate sqrt(2 D:D) of the SPH velocity gradient
  /// grad v_i = -(1/rho_i) sum_j m v_ij (x) grad_i W_ij (boundary j with its eq. 8 velocity);
  /// for a simple shear v_y = G x it is |G|.
  std::vector<double> shear_rate;

  /// Force of all boundary particles on fluid particle i (walls summed in their order).
  [[nodiscard]] Vec2 boundary_force_on(std::size_t i) const;
};

FlowObservation observe_flow(const Simulation& sim);

/// The paper's number nu0 gamma_dot / K (eq. 11) at a local shear rate.
inline double local_ratio(double nu0, double shear_rate, double K) { return nu0 * shear_rate / K; }

/// Fraction of fluid particles whose local ratio is at or below the paper's threshold 3e-3:
/// where its criterion says the flow is elastic.
double elastic_fraction(const Simulation& sim, const FlowObservation& o);

/// Density and pressure of every particle, as fields for the snapshots. Fluid particles and,
/// under walls.pressure = "summation", boundary particles: their own values. Under the Neumann
/// condition a boundary particle has no value of its own (each pair gives it the fluid
/// partner's rho and P), so it shows the kernel-weighted mean of the fluid values within r_c,
/// sum_i W_ib q_i / sum_i W_ib: the value the condition mirrors into the wall. A boundary
/// particle within r_c of no fluid particle interacts with nothing; it shows rho0 and P(rho0).
struct OutputFields {
  std::vector<double> rho, p;
};
OutputFields density_and_pressure_for_output(const Simulation& sim);

}  // namespace sph
