#pragma once
// Builds the PairTerms of a simulation at time t (wall velocities of that time).
#include "sph/simulation/pair_terms.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph {

template <SmoothingKernel Kernel>
PairTerms<Kernel> make_pair_terms(const Simulation& sim, const Kernel& kernel, double t) {
  const CaseConfig& c = sim.config();
  const double rc = sim.resolution().cutoff;
  return PairTerms<Kernel>{kernel,
                           rc * rc,
                           sim.periodic(),
                           sim.particles().mass,
                           sim.mu0(),
                           c.walls.beta_max,
                           c.walls.pressure == WallPressure::neumann,
                           c.domain.width,
                           sim.left_wall().velocity(t),
                           sim.right_wall().velocity(t)};
}

}  // namespace sph
