#include "sph/integrators/stability.hpp"

#include <cmath>
#include <limits>

namespace sph {

double cfl_limit(double h, double sound_speed) {
  return sound_speed > 0.0 ? 0.25 * h / sound_speed : std::numeric_limits<double>::infinity();
}

double viscous_limit(double h, double nu) {
  return nu > 0.0 ? 0.125 * h * h / nu : std::numeric_limits<double>::infinity();
}

double force_limit(double h, double max_acceleration) {
  return max_acceleration > 0.0 ? 0.25 * std::sqrt(h / max_acceleration) : std::numeric_limits<double>::infinity();
}

std::vector<StabilityLimit> stability_limits(double h, double sound_speed, double nu, double max_acceleration) {
  return {{"cfl", cfl_limit(h, sound_speed), "0.25 h / c"},
          {"viscous", viscous_limit(h, nu), "0.125 h^2 / nu"},
          {"force", force_limit(h, max_acceleration), "0.25 sqrt(h / |a|max)"}};
}

}  // namespace sph
