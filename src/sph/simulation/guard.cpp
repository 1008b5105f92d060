// The runtime guard: a run that goes unstable stops with a diagnosis (docs/reliability.md)
// instead of writing NaNs.
#include <cmath>
#include <fmt/format.h>

#include "sph/core/error.hpp"
#include "sph/integrators/stability.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph {

namespace {

/// Names the stability limit the chosen dt most exceeds (ratio dt / dt_max), if any.
std::string likely_cause(const Simulation& sim, double max_acceleration) {
  const CaseConfig& c = sim.config();
  const auto limits = stability_limits(sim.h(), std::sqrt(c.fluid.stiffness), c.fluid.viscosity, max_acceleration);
  const StabilityLimit* worst = nullptr;
  for (const auto& l : limits)
    if (!worst || c.time.dt / l.dt_max > c.time.dt / worst->dt_max) worst = &l;
  if (!worst || c.time.dt <= worst->dt_max)
    return fmt::format("time.dt = {} is within all stability limits (most restrictive: {} dt <= {:.4g})", c.time.dt,
                       worst ? worst->name : "none", worst ? worst->dt_max : 0.0);
  return fmt::format("time.dt = {} exceeds the {} limit {} = {:.4g} by a factor {:.3g}", c.time.dt, worst->name,
                     worst->formula, worst->dt_max, c.time.dt / worst->dt_max);
}

}  // namespace

void Simulation::check_state() const {
  const Particles& p = particles_;
  const double L = config_.domain.width;
  double max_a = 0.0;
  for (std::size_t i = 0; i < p.n_fluid; ++i)
    if (std::isfinite(p.ax[i]) && std::isfinite(p.ay[i])) max_a = std::max(max_a, std::hypot(p.ax[i], p.ay[i]));
  auto fail = [&](std::size_t i, const std::string& what) {
    throw InstabilityError(fmt::format(
        "run unstable at step {} (t = {}): fluid particle {} (lattice id {}) {}; probable cause: {}", step_index_,
        time(), i, p.id[i], what, likely_cause(*this, max_a)));
  };
  for (std::size_t i = 0; i < p.n_fluid; ++i) {
    const double values[] = {p.x[i], p.y[i], p.vx[i], p.vy[i], p.ax[i], p.ay[i], p.rho[i]};
    const char* names[] = {"x", "y", "vx", "vy", "ax", "ay", "rho"};
    for (int k = 0; k < 7; ++k)
      if (!std::isfinite(values[k])) fail(i, fmt::format("has a non-finite {} ({})", names[k], values[k]));
    if (!(p.x[i] > 0.0 && p.x[i] < L))
      fail(i, fmt::format("is at x = {:.6g}, inside a wall (fluid must stay within 0 < x < {})", p.x[i], L));
  }
  if (!(max_density_deviation_ <= config_.guard.max_density_deviation)) {
    std::size_t worst = 0;
    for (std::size_t i = 1; i < p.n_fluid; ++i)
      if (std::abs(p.rho[i] - config_.fluid.density) > std::abs(p.rho[worst] - config_.fluid.density)) worst = i;
    fail(worst, fmt::format("has density {:.6g}: |rho - rho0|/rho0 = {:.3g} exceeds guard.max_density_deviation = {}",
                            p.rho[worst], max_density_deviation_, config_.guard.max_density_deviation));
  }
}

}  // namespace sph
