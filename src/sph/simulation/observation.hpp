#pragma once
// What a run measures at an output time (SPEC 3): wall forces, the shear stress and the
// effective viscosity it implies, dissipation (eqs. 15-18), energy, momentum, density
// fluctuation and the force of the walls on the tracked near-wall particle. Observers read
// the state; they never change it.
#include <optional>
#include <vector>

#include "sph/core/vec2.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph {

struct Observation {
  double t = 0.0;
  Vec2 wall_force;        ///< force of the moving wall's particles on the fluid
  Vec2 left_wall_force;   ///< force of the wall at x = 0 on the fluid
  Vec2 right_wall_force;  ///< force of the wall at x = L on the fluid
  double tau = 0.0;       ///< shear stress of the moving wall, F_y / H
  std::optional<double> mu_ratio;  ///< (tau / gamma_dot) / mu0; empty while the wall is at rest
  double kinetic_energy = 0.0;
  Vec2 momentum;
  double density_deviation = 0.0;    ///< max |rho - rho0| / rho0 over fluid particles
  double dissipation_nominal = 0.0;  ///< eqs. (16)-(17)
  double dissipation_total = 0.0;    ///< eq. (18), F . V summed over both walls
  double dissipation_theoretical = 0.0;  ///< mu0 gamma_dot^2 L H at the current wall velocity
  Vec2 tracked_boundary_force;  ///< force of all boundary particles on the tracked particle
  double tracked_x = 0.0, tracked_vy = 0.0;
  double max_speed = 0.0;
};

/// True when the right wall is the moving (driving) wall; otherwise the left one.
bool right_wall_drives(const CaseConfig& config);

Observation observe(const Simulation& sim);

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
