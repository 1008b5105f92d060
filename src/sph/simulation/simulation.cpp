#include "sph/simulation/simulation.hpp"

#include <omp.h>

#include <cmath>
#include <optional>

#include "sph/core/error.hpp"
#include "sph/kernels/pair_distance.hpp"

namespace sph {

namespace {

bool boundary_needs_density(const CaseConfig& config) { return config.walls.pressure == WallPressure::summation; }

/// Times the stages of a parallel region. Every thread holds one; thread 0 records. A stage
/// ends at a barrier, so its time is the wall time until the slowest thread finished it.
class TeamStages {
 public:
  explicit TeamStages(StageTimers& timers) : timers_(timers), recording_(omp_get_thread_num() == 0) {}
  void start(Stage stage) {
    if (recording_) scope_.emplace(timers_, stage);
  }
  void stop() {
    if (recording_) scope_.reset();
  }

 private:
  StageTimers& timers_;
  bool recording_;
  std::optional<StageTimers::Scope> scope_;
};

// ---- the pair loops over one owner's half list ----------------------------------------------
// Each walks a list in chunks of kLanes entries; the inner loop over the lanes is what the
// compiler vectorises (#pragma omp simd, gathers and masked scatters): the j of one list are
// distinct, so the updates of particle j do not conflict within a chunk. Lanes past the end of
// the list read valid indices (VerletList::kEntryPadding) and change nothing. Lane l sums
// entries l, l + kLanes, ...; the lanes are added in a fixed tree: each sum has one order,
// set by the list alone (not by the thread count, nor by memory alignment), and no scalar
// remainder loop is needed.

constexpr std::size_t kLanes = 8;

inline double lane_sum(const double (&v)[kLanes]) {
  return ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]));
}

/// Eq. (4) for the pairs [kb, ke) of an owner at (xi, yi): returns sum_j W_ij, adds W_ij to
/// rho_sum[j] for the pairs before scatter_end, stores F_ij = (1/r) dW/dr (0 beyond r_c) for
/// the force pass.
template <class Kernel>
double density_pairs(const Kernel kernel, const PeriodicY periodic, const double rc2, const double xi,
                     const double yi, const double* __restrict x, const double* __restrict y,
                     double* __restrict rho_sum, double* __restrict pair_f, const std::int32_t* __restrict j_of,
                     const std::size_t kb, const std::size_t scatter_end, const std::size_t ke) {
  const double f_at_0 = kernel.dW_dr_over_r(0.0);  // the limit r -> 0 (coincident particles)
  double lane[kLanes] = {};
  for (std::size_t k0 = kb; k0 < ke; k0 += kLanes) {
#pragma omp simd
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::size_t k = k0 + l;
      const std::int32_t j = j_of[k];
      const double dx = xi - x[j];
      const double dy = periodic.minimum_image(yi - y[j]);
      const double r2 = dx * dx + dy * dy;
      const bool listed = k < ke, inside = listed && r2 < rc2;
      const PairDistance d = pair_distance(r2);
      const KernelValues v = kernel.W_and_F(d.r, d.inv_r);
      const double w = inside ? v.W : 0.0;
      const double f = inside ? (d.inv_r > 0.0 ? v.F : f_at_0) : 0.0;
      if (listed) pair_f[k] = f;
      if (k < scatter_end) rho_sum[j] += w;
      lane[l] += w;
    }
  }
  return lane_sum(lane);
}

/// The state one force loop reads, as raw arrays (pointers into Particles and Simulation).
struct ForceArrays {
  const double *x, *y, *vx, *vy, *p_over_rho2, *inv_rho, *pair_f, *wall_plane, *wall_sign, *wall_distance;
  double *ax, *ay;
  const std::int32_t* j_of;
};

struct ForceConstants {
  PeriodicY periodic;
  double mass;      ///< m (all particles)
  double two_mu_m;  ///< m (mu_i + mu_j), the same for every pair (eq. 10: mu = mu0)
  double beta_max;  ///< cap of eq. (8)
  bool neumann;     ///< boundary particles take the fluid particle's rho and P
};

/// Eq. (5) between fluid owner i and its fluid neighbours [kb, ke): adds the force to i's
/// sums and its opposite to each j (the pressure and viscous terms are antisymmetric).
inline void fluid_pairs(const ForceArrays& a, const ForceConstants& c, const std::size_t i, const std::size_t kb,
                        const std::size_t ke, double& ax_i, double& ay_i) {
  const double* __restrict x = a.x;
  const double* __restrict y = a.y;
  const double* __restrict vx = a.vx;
  const double* __restrict vy = a.vy;
  const double* __restrict pr = a.p_over_rho2;
  const double* __restrict ir = a.inv_rho;
  const double* __restrict f = a.pair_f;
  const std::int32_t* __restrict j_of = a.j_of;
  double* __restrict ax = a.ax;
  double* __restrict ay = a.ay;
  const PeriodicY periodic = c.periodic;
  const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], pri = pr[i], vi = c.two_mu_m * ir[i], m = c.mass;
  double sx[kLanes] = {}, sy[kLanes] = {};
  for (std::size_t k0 = kb; k0 < ke; k0 += kLanes) {
#pragma omp simd
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::size_t k = k0 + l;
      const bool listed = k < ke;
      const std::int32_t j = j_of[k];
      const double fk = listed ? f[k] : 0.0;
      const double dx = xi - x[j];
      const double dy = periodic.minimum_image(yi - y[j]);
      // pressure_pair_coefficient (eq. 5) with P/rho^2 precomputed; Morris' term with 1/rho.
      const double pressure = -m * (pri + pr[j]) * fk;
      const double viscous = vi * ir[j] * fk;
      const double fx = pressure * dx + viscous * (vxi - vx[j]);
      const double fy = pressure * dy + viscous * (vyi - vy[j]);
      sx[l] += listed ? fx : 0.0;
      sy[l] += listed ? fy : 0.0;
      if (listed) {
        ax[j] -= fx;
        ay[j] -= fy;
      }
    }
  }
  ax_i += lane_sum(sx);
  ay_i += lane_sum(sy);
}

/// The boundary particle's side of eq. (8): d_i = plane + sign x_i is fluid particle i's
/// distance from the wall plane of boundary particle b, d_b that of b, and v_i - v_b is
/// replaced by beta (v_i - V), beta = min(beta_max, 1 + d_b/d_i), V = v_b the wall velocity.
/// With the Neumann condition b takes i's rho and P. Plain scalars (no struct loads inside the
/// loop) so that the loops calling it vectorise.
struct WallPair {
  double fx, fy;
};
template <bool neumann>
WallPair wall_pair(double m, double two_mu_m, double beta_max, double dx, double dy, double xi,
                          double vxi, double vyi, double pri, double iri, double vxb, double vyb, double prb,
                          double irb, double plane, double sign, double d_b, double f) {
  const double d_i = plane + sign * xi;
  const double beta = std::min(beta_max, 1.0 + d_b / d_i);
  if constexpr (neumann) {
    prb = pri;
    irb = iri;
  }
  const double pressure = -m * (pri + prb) * f;
  const double viscous = two_mu_m * iri * irb * f;
  return {pressure * dx + viscous * (beta * (vxi - vxb)), pressure * dy + viscous * (beta * (vyi - vyb))};
}

/// Eq. (5) with eq. (8) between fluid owner i and its boundary neighbours [kb, ke): adds the
/// force to i's sums (boundary particles need none).
template <bool neumann>
void wall_pairs_of_fluid(const ForceArrays& a, const ForceConstants& c, const std::size_t i,
                                const std::size_t kb, const std::size_t ke, double& ax_i, double& ay_i) {
  const double* __restrict x = a.x;
  const double* __restrict y = a.y;
  const double* __restrict vx = a.vx;
  const double* __restrict vy = a.vy;
  const double* __restrict pr = a.p_over_rho2;
  const double* __restrict ir = a.inv_rho;
  const double* __restrict f = a.pair_f;
  const double* __restrict plane = a.wall_plane;
  const double* __restrict sign = a.wall_sign;
  const double* __restrict dist = a.wall_distance;
  const std::int32_t* __restrict j_of = a.j_of;
  const PeriodicY periodic = c.periodic;
  const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], pri = pr[i], iri = ir[i];
  const double m = c.mass, two_mu_m = c.two_mu_m, beta_max = c.beta_max;
  double sx[kLanes] = {}, sy[kLanes] = {};
  for (std::size_t k0 = kb; k0 < ke; k0 += kLanes) {
#pragma omp simd
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::size_t k = k0 + l;
      const std::int32_t j = j_of[k];
      const bool listed = k < ke;
      const double fk = listed ? f[k] : 0.0;
      const double dx = xi - x[j];
      const double dy = periodic.minimum_image(yi - y[j]);
      const WallPair w =
          wall_pair<neumann>(m, two_mu_m, beta_max, dx, dy, xi, vxi, vyi, pri, iri, vx[j], vy[j], pr[j], ir[j],
                             listed ? plane[j] : 1.0, sign[j], dist[j], fk);
      // A lane past the end may hold a fluid j (plane = sign = 0, so d_i = 0): its plane is
      // replaced so that d_i != 0, and with fk = 0 its force is exactly 0. (Selecting the sum
      // instead would make GCC keep the division in a branch and not vectorise.)
      sx[l] += w.fx;
      sy[l] += w.fy;
    }
  }
  ax_i += lane_sum(sx);
  ay_i += lane_sum(sy);
}

/// The same pairs owned by boundary particle b, its fluid neighbours [kb, ke): each fluid j
/// takes its force.
template <bool neumann>
void wall_pairs_of_boundary(const ForceArrays& a, const ForceConstants& c, const std::size_t b,
                                   const std::size_t kb, const std::size_t ke) {
  const double* __restrict x = a.x;
  const double* __restrict y = a.y;
  const double* __restrict vx = a.vx;
  const double* __restrict vy = a.vy;
  const double* __restrict pr = a.p_over_rho2;
  const double* __restrict ir = a.inv_rho;
  const double* __restrict f = a.pair_f;
  const std::int32_t* __restrict j_of = a.j_of;
  double* __restrict ax = a.ax;
  double* __restrict ay = a.ay;
  const PeriodicY periodic = c.periodic;
  const double xb = x[b], yb = y[b], vxb = vx[b], vyb = vy[b], prb = pr[b], irb = ir[b];
  const double plane = a.wall_plane[b], sign = a.wall_sign[b], d_b = a.wall_distance[b];
  const double m = c.mass, two_mu_m = c.two_mu_m, beta_max = c.beta_max;
  for (std::size_t k0 = kb; k0 < ke; k0 += kLanes) {
#pragma omp simd
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::size_t k = k0 + l;
      const std::int32_t j = j_of[k];
      const double fk = k < ke ? f[k] : 0.0;
      const double dx = x[j] - xb;
      const double dy = periodic.minimum_image(y[j] - yb);
      const WallPair w = wall_pair<neumann>(m, two_mu_m, beta_max, dx, dy, x[j], vx[j], vy[j], pr[j], ir[j], vxb,
                                   vyb, prb, irb, plane, sign, d_b, fk);
      if (k < ke) {
        ax[j] += w.fx;
        ay[j] += w.fy;
      }
    }
  }
}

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
                 boundary_needs_density(config) ? particles_.size() : particles_.n_fluid),
      boundary_density_(boundary_needs_density(config)) {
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
  const std::size_t n = particles_.size();
  p_over_rho2_.assign(n, 0.0);
  inv_rho_.assign(n, 0.0);
  wall_plane_.assign(n, 0.0);
  wall_sign_.assign(n, 0.0);
  place_walls_in_team(0.0);
  rebuild_now();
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

// ---- integrate, walls ------------------------------------------------------------------------

void Simulation::integrate_in_team() {
  Particles& p = particles_;
  const double dt = config_.time.dt;
  const std::size_t n = p.n_fluid;
  const PeriodicY periodic = periodic_;
  switch (config_.time.integrator) {
    case IntegratorType::euler:
      // The paper's explicit (forward) Euler: positions move with the velocity at the
      // start of the step, then velocities take the acceleration of that same state.
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        p.x[i] += dt * p.vx[i];
        p.y[i] = periodic.wrap(p.y[i] + dt * p.vy[i]);
        p.vx[i] += dt * p.ax[i];
        p.vy[i] += dt * p.ay[i];
      }
      break;
    case IntegratorType::symplectic_euler:
      // Kick, then drift with the new velocity.
#pragma omp for schedule(static)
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
#pragma omp for schedule(static)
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

void Simulation::finish_velocity_verlet_in_team() {
  Particles& p = particles_;
  const double dt = config_.time.dt;
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < p.n_fluid; ++i) {
    p.vx[i] = vx_half_[i] + 0.5 * dt * p.ax[i];
    p.vy[i] = vy_half_[i] + 0.5 * dt * p.ay[i];
  }
}

void Simulation::place_walls_in_team(double t) {
  const double v_left = left_wall_.velocity(t), v_right = right_wall_.velocity(t);
  const double s_left = left_wall_.displacement(t), s_right = right_wall_.displacement(t);
  Particles& p = particles_;
  const PeriodicY periodic = periodic_;
#pragma omp for schedule(static)
  for (std::size_t j = p.n_fluid; j < p.size(); ++j) {
    const bool left = p.kind[j] == ParticleKind::left_wall;
    p.y[j] = periodic.wrap(p.y_wall0[j] + (left ? s_left : s_right));
    p.vx[j] = 0.0;
    p.vy[j] = left ? v_left : v_right;
  }
}

// ---- neighbour upkeep ------------------------------------------------------------------------

void Simulation::rebuild_now() {
  StageTimers::Scope timer(timers_, Stage::neighbors);
  check_state();  // a NaN or a particle in a wall also lands here: diagnose it first
  rebuild_lists();
}

void Simulation::rebuild_lists() {
  neighbors_.rebuild(particles_);
  // What depends on the particle order or the list layout.
  pair_f_.resize(neighbors_.total_entries() + VerletList::kEntryPadding);
  const Particles& p = particles_;
  for (std::size_t j = p.n_fluid; j < p.size(); ++j) {
    const bool left = p.kind[j] == ParticleKind::left_wall;
    wall_plane_[j] = left ? 0.0 : config_.domain.width;  // d_i = x_i (left), L - x_i (right)
    wall_sign_[j] = left ? 1.0 : -1.0;
  }
  row_guard_.resize(neighbors_.n_rows());
}

void Simulation::rebuild_neighbors() {
  {
    StageTimers::Scope timer(timers_, Stage::neighbors);
    rebuild_lists();
  }
  evaluate_state();
}

// ---- density, pressure, forces ---------------------------------------------------------------
// Rows of one parity never share a pair (verlet_list.hpp), so each phase runs its rows in
// parallel; phase 0 also initialises the sums of its rows and of the row after each (which only
// it touches in that phase), phase 1 finishes both (all their contributions are then in).

void Simulation::derive_row(std::size_t r) {
  Particles& p = particles_;
  const VerletList::Row& row = neighbors_.row(r);
  const double m = p.mass, rho0 = config_.fluid.density, L = config_.domain.width;
  const EquationOfState eos = eos_;
  double max_dev = 0.0;
  bool inside = true;
  auto derive = [&](std::size_t i) {
    const double rho = m * p.rho[i];  // eq. (4): rho_i = m sum_j W_ij
    p.rho[i] = rho;
    p.p[i] = eos.pressure(rho);  // eq. (6)
    p_over_rho2_[i] = p.p[i] / (rho * rho);
    inv_rho_[i] = 1.0 / rho;
  };
  for (std::size_t i = row.fluid_begin; i < row.fluid_end; ++i) {
    derive(i);
    max_dev = std::max(max_dev, std::abs(p.rho[i] - rho0) / rho0);
    inside &= (p.x[i] > 0.0) & (p.x[i] < L);
  }
  if (boundary_density_)
    for (std::size_t i = row.boundary_begin; i < row.boundary_end; ++i) derive(i);
  row_guard_[r] = {max_dev, inside};
}

template <class Kernel>
void Simulation::density_in_team(const Kernel& kernel_ref) {
  const Kernel kernel = kernel_ref;
  Particles& p = particles_;
  const VerletList& nl = neighbors_;
  const PeriodicY periodic = periodic_;
  const double rc2 = resolution_.cutoff * resolution_.cutoff, w0 = kernel.W(0.0);
  const bool bd = boundary_density_;
  const double* x = p.x.data();
  const double* y = p.y.data();
  double* rho = p.rho.data();  // holds sum_j W_ij until derive_row
  double* pf = pair_f_.data();
  const std::int32_t* j_of = nl.entries();
  const std::size_t n_rows = nl.n_rows();

  auto init_row = [&](std::size_t r) {
    const VerletList::Row& row = nl.row(r);
    for (std::size_t i = row.fluid_begin; i < row.fluid_end; ++i) rho[i] = w0;  // the particle itself
    if (bd)
      for (std::size_t i = row.boundary_begin; i < row.boundary_end; ++i) rho[i] = w0;
  };
  auto do_row = [&](std::size_t r) {
    const VerletList::Row& row = nl.row(r);
    for (std::size_t i = row.fluid_begin; i < row.fluid_end; ++i)
      rho[i] += density_pairs(kernel, periodic, rc2, x[i], y[i], x, y, rho, pf, j_of, nl.begin(i),
                              bd ? nl.end(i) : nl.fluid_end(i), nl.end(i));
    for (std::size_t i = row.boundary_begin; i < row.boundary_end; ++i) {
      const double sum =
          density_pairs(kernel, periodic, rc2, x[i], y[i], x, y, rho, pf, j_of, nl.begin(i), nl.end(i), nl.end(i));
      if (bd) rho[i] += sum;
    }
  };
  if (n_rows == 1) {
#pragma omp single
    {
      init_row(0);
      do_row(0);
      derive_row(0);
    }
    return;
  }
  const std::size_t half = n_rows / 2;
#pragma omp for schedule(static)
  for (std::size_t q = 0; q < half; ++q) {
    init_row(2 * q);
    init_row(2 * q + 1);
    do_row(2 * q);
  }
#pragma omp for schedule(static)
  for (std::size_t q = 0; q < half; ++q) {
    do_row(2 * q + 1);
    derive_row(2 * q + 1);
    derive_row((2 * q + 2) % n_rows);
  }
}

void Simulation::forces_in_team() {
  Particles& p = particles_;
  const VerletList& nl = neighbors_;
  const ForceArrays a{p.x.data(),         p.y.data(),        p.vx.data(),         p.vy.data(),
                      p_over_rho2_.data(), inv_rho_.data(),   pair_f_.data(),      wall_plane_.data(),
                      wall_sign_.data(),   p.wall_distance.data(), p.ax.data(),   p.ay.data(),
                      nl.entries()};
  const double mu = mu0();  // eq. (10): mu_i = mu_j = mu0
  const ForceConstants c{periodic_, p.mass, p.mass * (mu + mu), config_.walls.beta_max,
                         config_.walls.pressure == WallPressure::neumann};
  const double gx = config_.fluid.body_force[0], gy = config_.fluid.body_force[1];
  const std::size_t n_rows = nl.n_rows();

  auto init_row = [&](std::size_t r) {
    const VerletList::Row& row = nl.row(r);
    for (std::size_t i = row.fluid_begin; i < row.fluid_end; ++i) {
      p.ax[i] = gx;
      p.ay[i] = gy;
    }
  };
  auto do_row = [&](std::size_t r) {
    const VerletList::Row& row = nl.row(r);
    for (std::size_t i = row.fluid_begin; i < row.fluid_end; ++i) {
      double ax = 0.0, ay = 0.0;
      fluid_pairs(a, c, i, nl.begin(i), nl.fluid_end(i), ax, ay);
      if (c.neumann)
        wall_pairs_of_fluid<true>(a, c, i, nl.fluid_end(i), nl.end(i), ax, ay);
      else
        wall_pairs_of_fluid<false>(a, c, i, nl.fluid_end(i), nl.end(i), ax, ay);
      p.ax[i] += ax;
      p.ay[i] += ay;
    }
    for (std::size_t b = row.boundary_begin; b < row.boundary_end; ++b) {
      if (c.neumann)
        wall_pairs_of_boundary<true>(a, c, b, nl.begin(b), nl.fluid_end(b));
      else
        wall_pairs_of_boundary<false>(a, c, b, nl.begin(b), nl.fluid_end(b));
    }
  };
  if (n_rows == 1) {
#pragma omp single
    {
      init_row(0);
      do_row(0);
    }
    return;
  }
  const std::size_t half = n_rows / 2;
#pragma omp for schedule(static)
  for (std::size_t q = 0; q < half; ++q) {
    init_row(2 * q);
    init_row(2 * q + 1);
    do_row(2 * q);
  }
#pragma omp for schedule(static)
  for (std::size_t q = 0; q < half; ++q) do_row(2 * q + 1);
}

void Simulation::evaluate_state_in_team() {
  TeamStages stages(timers_);
  std::visit(
      [&](const auto& kernel) {
        stages.start(Stage::density);
        density_in_team(kernel);
      },
      kernel_);
  stages.start(Stage::forces);
  forces_in_team();
  stages.stop();
}

void Simulation::guard() {
  StageTimers::Scope timer(timers_, Stage::guard);
  // Cheap every-step guard; the full diagnosis (check_state) runs only when it trips, at
  // every neighbour rebuild and before every output.
  double max_dev = 0.0;
  bool inside = true;
  for (const RowGuard& g : row_guard_) {
    max_dev = std::max(max_dev, g.max_density_deviation);
    inside = inside && g.inside;
  }
  max_density_deviation_ = max_dev;
  if (!inside || !(max_density_deviation_ <= config_.guard.max_density_deviation)) check_state();
}

void Simulation::evaluate_state() {
#pragma omp parallel
  evaluate_state_in_team();
  guard();
}

// ---- the step --------------------------------------------------------------------------------

void Simulation::step() {
  ++step_index_;
  const double t = time();
  const bool verlet = config_.time.integrator == IntegratorType::velocity_verlet;
  bool rebuild = false;
  // One parallel region: integrate, walls, the displacement check and, unless the lists must
  // be rebuilt (a serial decision with a diagnosis first), the forces at the new state.
#pragma omp parallel
  {
    TeamStages stages(timers_);
    stages.start(Stage::integrate);
    integrate_in_team();
    stages.start(Stage::walls);
    place_walls_in_team(t);
    stages.start(Stage::neighbors);
    const double bound = neighbors_.displacement_bound_in_team(particles_);
    const bool again = neighbors_.needs_rebuild_for(particles_, bound);
    stages.stop();
    if (!again) {
      evaluate_state_in_team();
      if (verlet) finish_velocity_verlet_in_team();
    }
#pragma omp master
    rebuild = again;
  }
  if (rebuild) {
    rebuild_now();
#pragma omp parallel
    {
      evaluate_state_in_team();
      if (verlet) finish_velocity_verlet_in_team();
    }
  }
  guard();
}

void Simulation::restore(Particles particles, std::int64_t step_index) {
  particles_ = std::move(particles);
  step_index_ = step_index;
  place_walls_in_team(time());
  rebuild_neighbors();
}

}  // namespace sph
