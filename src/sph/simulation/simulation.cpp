#include "sph/simulation/simulation.hpp"

#include <cmath>
#include <fmt/format.h>

#include "sph/core/error.hpp"
#include "sph/simulation/pair_terms.hpp"
#include "sph/simulation/pair_terms_factory.hpp"

namespace sph {

namespace {
bool boundary_needs_density(const CaseConfig& config) { return config.walls.pressure == WallPressure::summation; }
}  // namespace

Simulation::Simulation(const CaseConfig& config)
    : config_(config),
      resolution_(resolution_of(config)),
      periodic_{config.domain.length},
      kernel_(make_kernel(config.kernel.type, resolution_.cutoff)),
      eos_{config.fluid.eos, config.fluid.stiffness, config.fluid.density, config.fluid.tait_gamma},
      left_wall_{config.walls.left_velocity, config.walls.ramp_time},
      right_wall_{config.walls.right_velocity, config.walls.ramp_time},
      particles_(make_couette_lattice(config)),
      neighbors_(resolution_.cutoff, config.neighbors.skin * resolution_.cutoff, periodic_,
                 boundary_needs_density(config) ? particles_.size() : particles_.n_fluid) {
  // Track the fluid particle of the column next to the moving wall with the smallest y
  // (the paper's "rightmost particle", Fig. 3 discussion); the left wall if only it moves.
  const bool right_moves = config.walls.right_velocity != 0.0 || config.walls.left_velocity == 0.0;
  std::size_t best = 0;
  for (std::size_t i = 1; i < particles_.n_fluid; ++i) {
    const double xi = particles_.x[i], xb = particles_.x[best];
    const bool closer = right_moves ? xi > xb + 1e-9 : xi < xb - 1e-9;
    if (closer || (std::abs(xi - xb) <= 1e-9 && particles_.y[i] < particles_.y[best])) best = i;
  }
  tracked_id_ = particles_.id[best];
  if (config.time.integrator == IntegratorType::velocity_verlet) {
    vx_half_.resize(particles_.n_fluid);
    vy_half_.resize(particles_.n_fluid);
  }
  place_walls(0.0);
  update_neighbors();
  evaluate_state();
}

double Simulation::h() const {
  return std::visit([](const auto& k) { return k.h(); }, kernel_);
}

std::size_t Simulation::tracked_particle() const {
  for (std::size_t i = 0; i < particles_.n_fluid; ++i)
    if (particles_.id[i] == tracked_id_) return i;
  return 0;
}

void Simulation::place_walls(double t) {
  StageTimers::Scope timer(timers_, Stage::walls);
  const double v_left = left_wall_.velocity(t), v_right = right_wall_.velocity(t);
  const double s_left = left_wall_.displacement(t), s_right = right_wall_.displacement(t);
  Particles& p = particles_;
  for (std::size_t j = p.n_fluid; j < p.size(); ++j) {
    const bool left = p.kind[j] == ParticleKind::left_wall;
    p.y[j] = periodic_.wrap(p.y_wall0[j] + (left ? s_left : s_right));
    p.vx[j] = 0.0;
    p.vy[j] = left ? v_left : v_right;
  }
}

void Simulation::update_neighbors() {
  StageTimers::Scope timer(timers_, Stage::neighbors);
  if (neighbors_.needs_rebuild(particles_)) {
    check_state();  // a NaN or a particle in a wall also lands here: diagnose it first
    neighbors_.rebuild(particles_);
  }
}

void Simulation::rebuild_neighbors() {
  StageTimers::Scope timer(timers_, Stage::neighbors);
  neighbors_.rebuild(particles_);
  evaluate_state();
}

void Simulation::compute_density() {
  StageTimers::Scope timer(timers_, Stage::density);
  std::visit(
      [&](const auto& kernel) {
        Particles& p = particles_;
        const double m = p.mass, w0 = kernel.W(0.0), rc2 = resolution_.cutoff * resolution_.cutoff;
        const std::size_t n = neighbors_.n_centres();
        const double rho0 = config_.fluid.density;
        double max_dev = 0.0;
        // Eq. (4): rho_i = sum_j m_j W_ij, the particle itself included.
#pragma omp parallel for schedule(static) reduction(max : max_dev)
        for (std::size_t i = 0; i < n; ++i) {
          const double xi = p.x[i], yi = p.y[i];
          double sum = w0;
          for (const std::int32_t j : neighbors_.neighbors_of(i)) {
            const double dx = xi - p.x[j];
            const double dy = periodic_.minimum_image(yi - p.y[j]);
            const double r2 = dx * dx + dy * dy;
            if (r2 < rc2) sum += kernel.W(std::sqrt(r2));
          }
          p.rho[i] = m * sum;
          if (i < p.n_fluid) max_dev = std::max(max_dev, std::abs(p.rho[i] - rho0) / rho0);
        }
        max_density_deviation_ = max_dev;
      },
      kernel_);
}

void Simulation::compute_pressure() {
  StageTimers::Scope timer(timers_, Stage::pressure);
  Particles& p = particles_;
  const std::size_t n = neighbors_.n_centres();
  const EquationOfState eos = eos_;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) p.p[i] = eos.pressure(p.rho[i]);
}

void Simulation::compute_forces() {
  StageTimers::Scope timer(timers_, Stage::forces);
  std::visit(
      [&](const auto& kernel) {
        const auto terms = make_pair_terms(*this, kernel, time());
        Particles& p = particles_;
        const double gx = config_.fluid.body_force[0], gy = config_.fluid.body_force[1];
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < p.n_fluid; ++i) {
          double ax = gx, ay = gy;
          terms.for_each_pair(p, i, neighbors_.neighbors_of(i), [&](std::size_t j, const PairGeometry& g) {
            const PairAcceleration a = terms.interact(p, i, j, g);
            ax += a.pressure.x + a.viscous.x;
            ay += a.pressure.y + a.viscous.y;
          });
          p.ax[i] = ax;
          p.ay[i] = ay;
        }
      },
      kernel_);
}

void Simulation::evaluate_state() {
  compute_density();
  compute_pressure();
  compute_forces();
  StageTimers::Scope timer(timers_, Stage::guard);
  // Cheap every-step guard; the full diagnosis (check_state) runs only when it trips, at
  // every neighbour rebuild and before every output.
  const Particles& p = particles_;
  const double L = config_.domain.width;
  bool inside = true;
  for (std::size_t i = 0; i < p.n_fluid; ++i) inside &= (p.x[i] > 0.0) & (p.x[i] < L);
  if (!inside || !(max_density_deviation_ <= config_.guard.max_density_deviation)) check_state();
}

void Simulation::step() {
  Particles& p = particles_;
  const double dt = config_.time.dt;
  const std::size_t n = p.n_fluid;
  const PeriodicY periodic = periodic_;
  {
    StageTimers::Scope timer(timers_, Stage::integrate);
    switch (config_.time.integrator) {
      case IntegratorType::euler:
        // The paper's explicit (forward) Euler: positions move with the velocity at the
        // start of the step, then velocities take the acceleration of that same state.
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
          p.x[i] += dt * p.vx[i];
          p.y[i] = periodic.wrap(p.y[i] + dt * p.vy[i]);
          p.vx[i] += dt * p.ax[i];
          p.vy[i] += dt * p.ay[i];
        }
        break;
      case IntegratorType::symplectic_euler:
        // Kick, then drift with the new velocity.
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
          p.vx[i] += dt * p.ax[i];
          p.vy[i] += dt * p.ay[i];
          p.x[i] += dt * p.vx[i];
          p.y[i] = periodic.wrap(p.y[i] + dt * p.vy[i]);
        }
        break;
      case IntegratorType::velocity_verlet:
        // Half kick and drift; the force at the new positions is evaluated with the
        // predicted velocity v + dt a (the viscous term needs one), then the second half kick.
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
          vx_half_[i] = p.vx[i] + 0.5 * dt * p.ax[i];
          vy_half_[i] = p.vy[i] + 0.5 * dt * p.ay[i];
          p.x[i] += dt * vx_half_[i];
          p.y[i] = periodic.wrap(p.y[i] + dt * vy_half_[i]);
          p.vx[i] = vx_half_[i] + 0.5 * dt * p.ax[i];
          p.vy[i] = vy_half_[i] + 0.5 * dt * p.ay[i];
        }
        break;
    }
  }
  ++step_index_;
  place_walls(time());
  update_neighbors();
  evaluate_state();
  if (config_.time.integrator == IntegratorType::velocity_verlet) {
    StageTimers::Scope timer(timers_, Stage::integrate);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      p.vx[i] = vx_half_[i] + 0.5 * dt * p.ax[i];
      p.vy[i] = vy_half_[i] + 0.5 * dt * p.ay[i];
    }
  }
}

void Simulation::restore(Particles particles, std::int64_t step_index) {
  particles_ = std::move(particles);
  step_index_ = step_index;
  place_walls(time());
  neighbors_.rebuild(particles_);
  evaluate_state();
}

}  // namespace sph
