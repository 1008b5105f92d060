#pragma once
// Shared by the integration tests that check thread-count independence.
#include <omp.h>

#include "sph/simulation/simulation.hpp"

namespace threads_test {

/// The state after `steps` steps of the case with `threads` OpenMP threads.
inline sph::Particles run_with_threads(const sph::CaseConfig& c, int threads, int steps) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  sph::Simulation sim(c);
  for (int s = 0; s < steps; ++s) sim.step();
  omp_set_num_threads(before);
  return sim.particles();
}

}  // namespace threads_test
