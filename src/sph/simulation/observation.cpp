#include "sph/simulation/observation.hpp"

#include <cmath>
#include <vector>

#include "sph/simulation/pair_terms_factory.hpp"

namespace sph {

bool right_wall_drives(const CaseConfig& config) {
  return config.walls.right_velocity != 0.0 || config.walls.left_velocity == 0.0;
}

namespace {

/// Per fluid particle: forces of each wall and the velocity-gradient sums of eq. (16).
struct ParticleSums {
  Vec2 from_left, from_right;
  double sxx = 0.0, syy = 0.0, syx = 0.0, sxy = 0.0;  ///< sum_j m v_ij^a dW/dx^b
};

}  // namespace

Observation observe(const Simulation& sim) {
  sim.check_state();  // never write a NaN: diagnose first
  const Particles& p = sim.particles();
  const CaseConfig& c = sim.config();
  const double t = sim.time();
  std::vector<ParticleSums> sums(p.n_fluid);
  std::visit(
      [&](const auto& kernel) {
        const auto terms = make_pair_terms(sim, kernel, t);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < p.n_fluid; ++i) {
          ParticleSums s;
          terms.for_each_pair(p, i, sim.neighbors().neighbors_of(i), [&](std::size_t j, const PairGeometry& g) {
            const PairAcceleration a = terms.interact(p, i, j, g);
            const Vec2 total = a.pressure + a.viscous;
            if (j >= p.n_fluid) (p.kind[j] == ParticleKind::left_wall ? s.from_left : s.from_right) += p.mass * total;
            const double wx = g.F * g.dx, wy = g.F * g.dy;  // grad_i W_ij
            s.sxx += p.mass * a.v_ij.x * wx;
            s.syy += p.mass * a.v_ij.y * wy;
            s.syx += p.mass * a.v_ij.y * wx;
            s.sxy += p.mass * a.v_ij.x * wy;
          });
          sums[i] = s;
        }
      },
      sim.kernel());

  // Serial reductions in particle order: the same numbers whatever the thread count.
  Observation o;
  o.t = t;
  o.density_deviation = sim.max_density_deviation();
  const double mu0 = sim.mu0();
  for (std::size_t i = 0; i < p.n_fluid; ++i) {
    const ParticleSums& s = sums[i];
    o.left_wall_force += s.from_left;
    o.right_wall_force += s.from_right;
    const double rho = p.rho[i];
    // Eq. (16): local nominal viscous dissipation; eq. (17): summed with volume m/rho.
    const double phi = mu0 / (rho * rho) * (2.0 * s.sxx * s.sxx + 2.0 * s.syy * s.syy + (s.syx + s.sxy) * (s.syx + s.sxy));
    o.dissipation_nominal += p.mass / rho * phi;
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    o.kinetic_energy += 0.5 * p.mass * v2;
    o.momentum += p.mass * Vec2{p.vx[i], p.vy[i]};
    o.max_speed = std::max(o.max_speed, std::sqrt(v2));
  }
  const bool right = right_wall_drives(c);
  o.wall_force = right ? o.right_wall_force : o.left_wall_force;
  const double V_left = sim.left_wall().velocity(t), V_right = sim.right_wall().velocity(t);
  o.tau = o.wall_force.y / c.domain.length;
  const double shear_rate = (V_right - V_left) / c.domain.width;
  if (shear_rate != 0.0) {
    // The driving wall's stress: positive mu when the fluid drags on it (F_y opposes V).
    const double sign = right ? 1.0 : -1.0;
    o.mu_ratio = sign * o.tau / shear_rate / mu0;
  }
  // Eq. (18): the power the walls put into the fluid.
  o.dissipation_total = o.left_wall_force.y * V_left + o.right_wall_force.y * V_right;
  o.dissipation_theoretical = mu0 * shear_rate * shear_rate * c.domain.width * c.domain.length;
  const std::size_t k = sim.tracked_particle();
  o.tracked_boundary_force = sums[k].from_left + sums[k].from_right;
  o.tracked_x = p.x[k];
  o.tracked_vy = p.vy[k];
  return o;
}

OutputFields density_and_pressure_for_output(const Simulation& sim) {
  const Particles& p = sim.particles();
  OutputFields out{p.rho, p.p};
  if (sim.config().walls.pressure != WallPressure::neumann) return out;
  std::vector<double> weight(p.size(), 0.0), rho_sum(p.size(), 0.0), p_sum(p.size(), 0.0);
  std::visit(
      [&](const auto& kernel) {
        const auto terms = make_pair_terms(sim, kernel, sim.time());
        // Serial, in particle order: the same numbers whatever the thread count.
        for (std::size_t i = 0; i < p.n_fluid; ++i)
          terms.for_each_pair(p, i, sim.neighbors().neighbors_of(i), [&](std::size_t j, const PairGeometry& g) {
            if (j < p.n_fluid) return;
            const double w = kernel.W(std::hypot(g.dx, g.dy));
            weight[j] += w;
            rho_sum[j] += w * p.rho[i];
            p_sum[j] += w * p.p[i];
          });
      },
      sim.kernel());
  const double rho0 = sim.config().fluid.density, p0 = sim.eos().pressure(rho0);
  for (std::size_t j = p.n_fluid; j < p.size(); ++j) {
    const bool reached = weight[j] > 0.0;
    out.rho[j] = reached ? rho_sum[j] / weight[j] : rho0;
    out.p[j] = reached ? p_sum[j] / weight[j] : p0;
  }
  return out;
}

}  // namespace sph
