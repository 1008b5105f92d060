#pragma once
// How a wall is driven: its y-velocity ramps linearly from 0 to the final value over
// ramp_time (0: applied at once), as in the paper's later cases (section 2.1, ramp 1e4).
#include <algorithm>

namespace sph {

struct WallDrive {
  double final_velocity = 0.0;
  double ramp_time = 0.0;

  [[nodiscard]] double velocity(double t) const {
    if (t <= 0.0 && ramp_time > 0.0) return 0.0;
    return ramp_time > 0.0 ? final_velocity * std::min(1.0, t / ramp_time) : final_velocity;
  }

  /// The distance the wall has moved by time t (integral of velocity), so that wall
  /// particles are placed exactly rather than accumulated step by step.
  [[nodiscard]] double displacement(double t) const {
    if (t <= 0.0) return 0.0;
    if (ramp_time <= 0.0) return final_velocity * t;
    if (t < ramp_time) return 0.5 * final_velocity * t * t / ramp_time;
    return final_velocity * (t - 0.5 * ramp_time);
  }
};

}  // namespace sph
