#pragma once
// The state of one Couette run and its step pipeline (STYLE 5, 6):
//   place walls -> neighbour upkeep -> density -> pressure -> forces -> integrate -> guard.
// Forces never move particles; the integrator does; the wall ramp is a function of time;
// observation (observation.hpp) reads the state and never changes it.
#include <array>
#include <cstdint>
#include <string>

#include "sph/core/periodic.hpp"
#include "sph/kernels/kernel.hpp"
#include "sph/neighbors/verlet_list.hpp"
#include "sph/particles/couette_lattice.hpp"
#include "sph/particles/particles.hpp"
#include "sph/physics/equation_of_state.hpp"
#include "sph/simulation/case_config.hpp"
#include "sph/simulation/stage_timers.hpp"
#include "sph/simulation/wall_drive.hpp"

namespace sph {

class Simulation {
 public:
  explicit Simulation(const CaseConfig& config);

  /// Advances one time step of size time.dt.
  void step();

  [[nodiscard]] const CaseConfig& config() const { return config_; }
  [[nodiscard]] const Particles& particles() const { return particles_; }
  [[nodiscard]] const AnyKernel& kernel() const { return kernel_; }
  [[nodiscard]] const VerletList& neighbors() const { return neighbors_; }
  [[nodiscard]] const Resolution& resolution() const { return resolution_; }
  [[nodiscard]] const PeriodicY& periodic() const { return periodic_; }
  [[nodiscard]] const EquationOfState& eos() const { return eos_; }
  [[nodiscard]] const WallDrive& left_wall() const { return left_wall_; }
  [[nodiscard]] const WallDrive& right_wall() const { return right_wall_; }
  [[nodiscard]] const StageTimers& timers() const { return timers_; }
  [[nodiscard]] double time() const { return static_cast<double>(step_index_) * config_.time.dt; }
  [[nodiscard]] std::int64_t step_index() const { return step_index_; }
  [[nodiscard]] double h() const;
  [[nodiscard]] double mu0() const { return config_.fluid.density * config_.fluid.viscosity; }
  /// Largest |rho - rho0|/rho0 over fluid particles at the last density evaluation.
  [[nodiscard]] double max_density_deviation() const { return max_density_deviation_; }
  /// Index (in the current order) of the fluid particle tracked next to the moving wall.
  [[nodiscard]] std::size_t tracked_particle() const;
  [[nodiscard]] std::int32_t tracked_particle_id() const { return tracked_id_; }

  /// Restores a saved state (checkpoint): particles sorted as saved, at the given step.
  void restore(Particles particles, std::int64_t step_index);

  /// Re-sorts and rebuilds the neighbour lists now (used before checkpoints so that an
  /// interrupted and an uninterrupted run take identical paths).
  void rebuild_neighbors();

  /// Full diagnosis of the state: throws InstabilityError naming the step, the particle, the
  /// quantity and the stability limit most likely broken.
  void check_state() const;

 private:
  void place_walls(double t);
  void update_neighbors();
  void compute_density();
  void compute_pressure();
  void compute_forces();
  void evaluate_state();  ///< density, pressure, forces at the current positions

  CaseConfig config_;
  Resolution resolution_;
  PeriodicY periodic_;
  AnyKernel kernel_;
  EquationOfState eos_;
  WallDrive left_wall_, right_wall_;
  Particles particles_;
  VerletList neighbors_;
  StageTimers timers_;
  std::vector<double> vx_half_, vy_half_;  ///< velocity Verlet only
  std::int64_t step_index_ = 0;
  std::int32_t tracked_id_ = -1;
  double max_density_deviation_ = 0.0;
};

}  // namespace sph
