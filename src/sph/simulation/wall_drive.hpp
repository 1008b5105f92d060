#pragma once
// How a wall is driven: its y-velocity ramps linearly from 0 to the final value over
// ramp_time (0: applied at once), as in the paper's later cases (section 2.1, ramp 1e4).
// The wall particles are placed from the exact displacement, not accumulated step by step.
// One definition serves the simulation and the series solution (analysis/series_solution.hpp),
// so the SPH walls and the analytic reference cannot disagree about the ramp.
#include "sph/analysis/series_solution.hpp"

namespace sph {

using WallDrive = WallRamp;

}  // namespace sph
