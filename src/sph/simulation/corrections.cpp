// The corrections of traditional SPH inside the step (docs/corrections/README.md): thin loops
// over the half lists, on the same two-phase row schedule as the paper's passes (so that the
// results stay independent of the thread count), around the pure functions of
// physics/corrections.hpp. None of this runs unless its key switches it on; the paper's passes
// (simulation.cpp, pair_terms.hpp) are untouched by it.
//
// Where they sit in the step (simulation.hpp):
//   integrate (+ shift, XSPH, v~ = v + dt a_b, rho += dt drho/dt)  -> walls -> lists
//   -> density: eq. (4), or F_ij and drho/dt (continuity)  -> correction sums: B, delta r, a_b
//   -> forces: eq. (5), (8)  -> correction forces: (B - I) in the pressure term, div A
//   -> guard  -> every N steps: remesh, rebuild, evaluate.
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "sph/neighbors/cell_grid.hpp"
#include "sph/physics/corrections.hpp"
#include "sph/physics/momentum_terms.hpp"
#include "sph/scenes/scene.hpp"
#include "sph/simulation/row_schedule.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph {

namespace {

/// Calls pair(i, j, k) for every fluid-fluid pair row r owns (entry k of owner i; i < j's row
/// order as the half list has it) and wall(i, b, k) for every fluid-boundary pair it owns,
/// whichever of the two is the owner (i fluid, b boundary).
template <class FluidPair, class WallPair>
void for_pairs_of_row(const VerletList& nl, std::size_t r, FluidPair&& pair, WallPair&& wall) {
  const VerletList::Row& row = nl.row(r);
  const std::int32_t* j_of = nl.entries();
  for (std::size_t i = row.fluid_begin; i < row.fluid_end; ++i) {
    for (std::size_t k = nl.begin(i); k < nl.fluid_end(i); ++k) pair(i, static_cast<std::size_t>(j_of[k]), k);
    for (std::size_t k = nl.fluid_end(i); k < nl.end(i); ++k) wall(i, static_cast<std::size_t>(j_of[k]), k);
  }
  for (std::size_t b = row.boundary_begin; b < row.boundary_end; ++b)
    for (std::size_t k = nl.begin(b); k < nl.fluid_end(b); ++k) wall(static_cast<std::size_t>(j_of[k]), b, k);
}

Vec2 velocity_of(const Particles& p, std::size_t i) { return {p.vx[i], p.vy[i]}; }

}  // namespace

double Simulation::shifting_coefficient() const {
  const CorrectionsConfig& c = config_.corrections;
  if (c.shifting == ShiftingType::none) return 0.0;
  if (c.shifting_coefficient > 0.0) return c.shifting_coefficient;
  return c.shifting == ShiftingType::lind ? 0.5 : 1.0;  // Lind et al. 2012; Sun et al. 2017
}

void Simulation::prepare_corrections() {
  const CorrectionsConfig& c = config_.corrections;
  const Particles& p = particles_;
  const std::size_t n = p.n_fluid;
  const double h_kernel = h();
  if (c.kernel_gradient) {
    fields_.renormalisation.assign(n, SymmetricTensor{1.0, 0.0, 1.0});
    L_sum_.assign(n, SymmetricTensor{});
  }
  if (c.shifting != ShiftingType::none) {
    for (auto* v : {&fields_.shift_x, &fields_.shift_y, &fields_.shift_dvx, &fields_.shift_dvy}) v->assign(n, 0.0);
    grad_C_sum_.assign(n, Vec2{});
    grad_v_sum_.assign(n, VelocityGradient{});
    const double A = shifting_coefficient();
    shifting_diffusivity_ = c.shifting == ShiftingType::lind
                                ? lind_diffusivity(A, h_kernel)
                                : sun_diffusivity(A, h_kernel, flow_scales(config_).velocity, config_.time.dt);
    shift_w_spacing_ = std::visit([&](const auto& k) { return k.W(config_.domain.spacing); }, kernel_);
  }
  if (c.xsph != 0.0) {
    fields_.xsph_vx.assign(n, 0.0);
    fields_.xsph_vy.assign(n, 0.0);
  }
  if (c.transport_velocity) {
    fields_.background_ax.assign(n, 0.0);
    fields_.background_ay.assign(n, 0.0);
    // P = K rho holds K rho0 at rest: that is the background the particles feel (issue 14).
    background_pressure_ =
        c.background_pressure > 0.0 ? c.background_pressure : config_.fluid.stiffness * config_.fluid.density;
  }
  if (continuity_density_) {
    fields_.drho_dt.assign(n, 0.0);
    delta_h_c0_ = c.delta * h_kernel * std::sqrt(config_.fluid.stiffness);
    // The continuity equation starts from the summation density of the initial lattice (eq. 4).
    continuity_density_ = false;
    compute_density();
    continuity_density_ = true;
  }
  if (c.remesh_every != 0) {
    std::int32_t max_id = 0;
    for (std::size_t i = 0; i < n; ++i) max_id = std::max(max_id, p.id[i]);
    lattice_x_.assign(static_cast<std::size_t>(max_id) + 1, 0.0);
    lattice_y_.assign(static_cast<std::size_t>(max_id) + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      lattice_x_[static_cast<std::size_t>(p.id[i])] = p.x[i];
      lattice_y_[static_cast<std::size_t>(p.id[i])] = p.y[i];
    }
  }
}

// ---- continuity density with delta-SPH diffusion --------------------------------------------

void Simulation::continuity_in_team() {
  std::visit(
      [&](const auto& kernel, const auto box) {
        Particles& p = particles_;
        const VerletList& nl = neighbors_;
        const double rc2 = resolution_.cutoff * resolution_.cutoff, m = p.mass, dhc = delta_h_c0_;
        const double* x = p.x.data();
        const double* y = p.y.data();
        const double* rho = p.rho.data();
        double* pf = pair_f_.data();
        double* drho = fields_.drho_dt.data();
        const std::int32_t* j_of = nl.entries();
        auto pair_F = [&](std::size_t i, std::size_t j, double& dx, double& dy) {
          dx = box.minimum_image_x(x[i] - x[j]);
          dy = box.minimum_image_y(y[i] - y[j]);
          const double r2 = dx * dx + dy * dy;
          return r2 < rc2 ? kernel.dW_dr_over_r(std::sqrt(r2)) : 0.0;
        };
        auto init_row = [&](std::size_t r) {
          const VerletList::Row& row = nl.row(r);
          for (std::size_t i = row.fluid_begin; i < row.fluid_end; ++i) drho[i] = 0.0;
        };
        auto do_row = [&](std::size_t r) {
          for_pairs_of_row(
              nl, r,
              [&](std::size_t i, std::size_t j, std::size_t k) {
                double dx, dy;
                const double F = pf[k] = pair_F(i, j, dx, dy);
                const double vdx = (p.vx[i] - p.vx[j]) * dx + (p.vy[i] - p.vy[j]) * dy;
                const double c = continuity_term(m, vdx, F);
                drho[i] += c + delta_sph_term(dhc, rho[i], rho[j], m / rho[j], F);
                drho[j] += c + delta_sph_term(dhc, rho[j], rho[i], m / rho[i], F);
              },
              [&](std::size_t i, std::size_t b, std::size_t k) {
                // The boundary particle moves with its wall and, by the Neumann condition, has i's
                // density: no delta-SPH term.
                double dx, dy;
                const double F = pf[k] = pair_F(i, b, dx, dy);
                drho[i] += continuity_term(m, (p.vx[i] - p.vx[b]) * dx + (p.vy[i] - p.vy[b]) * dy, F);
              });
          // Pairs of boundary particles among themselves are listed only with a summation
          // density of the walls, which the continuity density refuses (case_loader.cpp).
          const VerletList::Row& row = nl.row(r);
          for (std::size_t b = row.boundary_begin; b < row.boundary_end; ++b)
            for (std::size_t k = nl.fluid_end(b); k < nl.end(b); ++k) {
              double dx, dy;
              pf[k] = pair_F(b, static_cast<std::size_t>(j_of[k]), dx, dy);
            }
        };
        for_rows_by_parity(nl.n_rows(), init_row, do_row, [this](std::size_t r) { derive_row(r); });
      },
      kernel_, typed_box_);
}

// ---- the sums after the density: B, shift, XSPH, background pressure ------------------------

void Simulation::correction_sums_in_team() {
  std::visit(
      [&](const auto& kernel) {
        const CorrectionsConfig& c = config_.corrections;
        const bool kgc = c.kernel_gradient, shift = c.shifting != ShiftingType::none, tvf = c.transport_velocity;
        const double eps = c.xsph, pb = background_pressure_, w_dx = shift_w_spacing_, D = shifting_diffusivity_;
        const bool xsph = eps != 0.0, need_w = xsph || shift;
        const bool neumann = config_.walls.pressure == WallPressure::neumann;
        const Particles& p = particles_;
        const VerletList& nl = neighbors_;
        const Box box = box_;
        const double m = p.mass;
        const double* pf = pair_f_.data();
        const double* ir = inv_rho_.data();

        auto init_row = [&](std::size_t r) {
          const VerletList::Row& row = nl.row(r);
          for (std::size_t i = row.fluid_begin; i < row.fluid_end; ++i) {
            if (kgc) L_sum_[i] = {};
            if (shift) {
              grad_C_sum_[i] = {};
              grad_v_sum_[i] = {};
            }
            if (xsph) fields_.xsph_vx[i] = fields_.xsph_vy[i] = 0.0;
            if (tvf) fields_.background_ax[i] = fields_.background_ay[i] = 0.0;
          }
        };
        // Adds pair (i, j)'s terms to fluid particle i: j at x_ij = (dx, dy) with volume V_j,
        // density rho_j, velocity v_j; s = +1, or -1 when i is the second particle of the pair
        // (x_ij and grad W change sign, the tensors do not).
        auto add_to = [&](std::size_t i, double dx, double dy, double F, double W, double V_j, double rho_j,
                          Vec2 v_j) {
          const double V_i = m * ir[i];
          if (kgc) {
            const SymmetricTensor t = renormalisation_term(V_j, dx, dy, F);
            L_sum_[i].xx += t.xx;
            L_sum_[i].xy += t.xy;
            L_sum_[i].yy += t.yy;
          }
          const Vec2 v_ji{v_j.x - p.vx[i], v_j.y - p.vy[i]};
          if (shift) {
            const double g = V_j * shifting_pair_weight(W, w_dx) * F;
            grad_C_sum_[i].x += g * dx;
            grad_C_sum_[i].y += g * dy;
            // grad v_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij
            VelocityGradient& gv = grad_v_sum_[i];
            gv.xx += V_j * v_ji.x * dx * F;
            gv.xy += V_j * v_ji.x * dy * F;
            gv.yx += V_j * v_ji.y * dx * F;
            gv.yy += V_j * v_ji.y * dy * F;
          }
          if (xsph) {
            const Vec2 dv = xsph_term(eps, m, p.rho[i], rho_j, v_ji, W);
            fields_.xsph_vx[i] += dv.x;
            fields_.xsph_vy[i] += dv.y;
          }
          if (tvf) {
            const double a = background_pressure_term(pb, m, V_i, V_j, F);
            fields_.background_ax[i] += a * dx;
            fields_.background_ay[i] += a * dy;
          }
        };
        auto geometry = [&](std::size_t i, std::size_t j, double& dx, double& dy) {
          dx = box.minimum_image_x(p.x[i] - p.x[j]);
          dy = box.minimum_image_y(p.y[i] - p.y[j]);
        };
        auto do_row = [&](std::size_t r) {
          for_pairs_of_row(
              nl, r,
              [&](std::size_t i, std::size_t j, std::size_t k) {
                const double F = pf[k];
                if (F == 0.0) return;  // beyond r_c
                double dx, dy;
                geometry(i, j, dx, dy);
                const double W = need_w ? kernel.W(std::sqrt(dx * dx + dy * dy)) : 0.0;
                add_to(i, dx, dy, F, W, m * ir[j], p.rho[j], velocity_of(p, j));
                add_to(j, -dx, -dy, F, W, m * ir[i], p.rho[i], velocity_of(p, i));
              },
              [&](std::size_t i, std::size_t b, std::size_t k) {
                const double F = pf[k];
                if (F == 0.0) return;
                double dx, dy;
                geometry(i, b, dx, dy);
                const double W = need_w ? kernel.W(std::sqrt(dx * dx + dy * dy)) : 0.0;
                // A boundary particle has i's density under the Neumann condition.
                const double V_b = neumann ? m * ir[i] : m * ir[b], rho_b = neumann ? p.rho[i] : p.rho[b];
                add_to(i, dx, dy, F, W, V_b, rho_b, velocity_of(p, b));
              });
        };
        auto finish_row = [&](std::size_t r) {
          const VerletList::Row& row = nl.row(r);
          for (std::size_t i = row.fluid_begin; i < row.fluid_end; ++i) {
            if (kgc) fields_.renormalisation[i] = renormalisation_inverse(L_sum_[i]);
            if (shift) {
              const Vec2 dr = shifting_displacement(D, grad_C_sum_[i]);
              const Vec2 dv = shifted_velocity_change(grad_v_sum_[i], dr);
              fields_.shift_x[i] = dr.x;
              fields_.shift_y[i] = dr.y;
              fields_.shift_dvx[i] = dv.x;
              fields_.shift_dvy[i] = dv.y;
            }
          }
        };
        for_rows_by_parity(nl.n_rows(), init_row, do_row, finish_row);
      },
      kernel_);
}

// ---- the pair forces the corrections add -----------------------------------------------------

namespace {

/// The transport-velocity stress A = rho v (x) dt a_b of fluid particle i (zero without it).
Tensor2 stress_of(const Particles& p, const Simulation::CorrectionFields& f, bool tvf, double dt, std::size_t i) {
  if (!tvf) return {};
  return transport_stress(p.rho[i], {p.vx[i], p.vy[i]}, {dt * f.background_ax[i], dt * f.background_ay[i]});
}

}  // namespace

Vec2 Simulation::correction_wall_acceleration(std::size_t i, std::size_t j, double dx, double dy, double F) const {
  const CorrectionsConfig& c = config_.corrections;
  if (!correction_forces_ || F == 0.0) return {};
  const Particles& p = particles_;
  const bool neumann = config_.walls.pressure == WallPressure::neumann;
  const Vec2 plain{dx * F, dy * F};
  Vec2 grad = plain, a{};
  if (c.kernel_gradient) {
    const SymmetricTensor& B_i = fields_.renormalisation[i];
    grad = corrected_kernel_gradient(B_i, B_i, dx, dy, F);  // B_j = B_i for a boundary particle
    const double pr_j = neumann ? p_over_rho2_[i] : p_over_rho2_[j];
    const double coef = pressure_pair_term(p.mass, p_over_rho2_[i], pr_j, 1.0);
    a = {coef * (grad.x - plain.x), coef * (grad.y - plain.y)};
  }
  if (c.transport_velocity) {
    const double V_i = p.mass * inv_rho_[i], V_j = neumann ? V_i : p.mass * inv_rho_[j];
    const Vec2 t = transport_stress_term(p.mass, V_i, V_j, stress_of(p, fields_, true, config_.time.dt, i),
                                         Tensor2{}, grad);  // the wall carries no transport stress
    a.x += t.x;
    a.y += t.y;
  }
  return a;
}

void Simulation::correction_forces_in_team() {
  const CorrectionsConfig& c = config_.corrections;
  const bool kgc = c.kernel_gradient, tvf = c.transport_velocity;
  Particles& p = particles_;
  const VerletList& nl = neighbors_;
  const Box box = box_;
  const double m = p.mass, dt = config_.time.dt;
  const double* pf = pair_f_.data();
  auto do_row = [&](std::size_t r) {
    for_pairs_of_row(
        nl, r,
        [&](std::size_t i, std::size_t j, std::size_t k) {
          const double F = pf[k];
          if (F == 0.0) return;
          const double dx = box.minimum_image_x(p.x[i] - p.x[j]), dy = box.minimum_image_y(p.y[i] - p.y[j]);
          const Vec2 plain{dx * F, dy * F};
          Vec2 grad = plain, a{};
          if (kgc) {
            grad = corrected_kernel_gradient(fields_.renormalisation[i], fields_.renormalisation[j], dx, dy, F);
            const double coef = pressure_pair_term(m, p_over_rho2_[i], p_over_rho2_[j], 1.0);
            a = {coef * (grad.x - plain.x), coef * (grad.y - plain.y)};
          }
          if (tvf) {
            const Vec2 t = transport_stress_term(m, m * inv_rho_[i], m * inv_rho_[j], stress_of(p, fields_, tvf, dt, i),
                                                 stress_of(p, fields_, tvf, dt, j), grad);
            a.x += t.x;
            a.y += t.y;
          }
          p.ax[i] += a.x;  // antisymmetric: j takes the opposite
          p.ay[i] += a.y;
          p.ax[j] -= a.x;
          p.ay[j] -= a.y;
        },
        [&](std::size_t i, std::size_t b, std::size_t k) {
          const double dx = box.minimum_image_x(p.x[i] - p.x[b]), dy = box.minimum_image_y(p.y[i] - p.y[b]);
          const Vec2 a = correction_wall_acceleration(i, b, dx, dy, pf[k]);
          p.ax[i] += a.x;
          p.ay[i] += a.y;
        });
  };
  for_rows_by_parity(nl.n_rows(), [](std::size_t) {}, do_row, [](std::size_t) {});
}

// ---- in the integrator -----------------------------------------------------------------------

void Simulation::apply_corrections_in_team() {
  Particles& p = particles_;
  const CorrectionsConfig& c = config_.corrections;
  const bool shift = c.shifting != ShiftingType::none, xsph = c.xsph != 0.0, tvf = c.transport_velocity;
  const bool continuity = continuity_density_;
  const double dt = config_.time.dt;
  const Box box = box_;
  const CorrectionFields& f = fields_;
#pragma omp for schedule(static) nowait
  for (std::size_t i = 0; i < p.n_fluid; ++i) {
    double dx = 0.0, dy = 0.0;
    if (shift) {  // Lind et al. 2012: the particle moves by delta r and carries v + (grad v) . delta r
      dx += f.shift_x[i];
      dy += f.shift_y[i];
      p.vx[i] += f.shift_dvx[i];
      p.vy[i] += f.shift_dvy[i];
    }
    if (xsph) {  // Monaghan 1989: dx/dt = v + eps sum ...
      dx += dt * f.xsph_vx[i];
      dy += dt * f.xsph_vy[i];
    }
    if (tvf) {  // Adami et al. 2013: advected with v~ = v + dt a_b
      dx += dt * dt * f.background_ax[i];
      dy += dt * dt * f.background_ay[i];
    }
    if (dx != 0.0 || dy != 0.0) {
      p.x[i] = box.wrap_x(p.x[i] + dx);
      p.y[i] = box.wrap_y(p.y[i] + dy);
    }
    if (continuity) p.rho[i] += dt * f.drho_dt[i];
  }
}

// ---- remeshing (Chaniotis, Poulikakos & Koumoutsakos 2002) ----------------------------------

void Simulation::remesh() {
  // Every fluid particle goes back to its own site of the initial lattice; its velocity (and,
  // with the continuity equation, its density) is the M4' interpolation of the old particles'
  // at that site, normalised by the sum of the weights. Chaniotis et al. also let the masses
  // follow the interpolation; here every particle keeps the one mass of the model (eq. 4 needs
  // it), so mass is conserved exactly, and momentum is kept exact by giving the change of the
  // total momentum back to every particle equally (docs/corrections/README.md).
  Particles& p = particles_;
  const std::size_t n = p.n_fluid;
  if (n == 0) return;
  const double s = config_.domain.spacing;
  const std::vector<double> ox(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(n));
  const std::vector<double> oy(p.y.begin(), p.y.begin() + static_cast<std::ptrdiff_t>(n));
  const std::vector<double> ovx(p.vx.begin(), p.vx.begin() + static_cast<std::ptrdiff_t>(n));
  const std::vector<double> ovy(p.vy.begin(), p.vy.begin() + static_cast<std::ptrdiff_t>(n));
  const std::vector<double> orho(p.rho.begin(), p.rho.begin() + static_cast<std::ptrdiff_t>(n));
  double x_min = ox[0], x_max = ox[0], y_min = oy[0], y_max = oy[0];
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = static_cast<std::size_t>(p.id[i]);
    x_min = std::min({x_min, ox[i], lattice_x_[id]});
    x_max = std::max({x_max, ox[i], lattice_x_[id]});
    y_min = std::min({y_min, oy[i], lattice_y_[id]});
    y_max = std::max({y_max, oy[i], lattice_y_[id]});
  }
  CellGrid grid(box_, x_min, x_max, y_min, y_max, 2.0 * s);  // M4' reaches two spacings
  std::vector<std::int32_t> order(n), start;
  grid.sort(ox, oy, 0, n, order, start);
  double old_px = 0.0, old_py = 0.0, new_px = 0.0, new_py = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    old_px += ovx[i];
    old_py += ovy[i];
  }
  for (std::size_t k = 0; k < n; ++k) {
    const auto id = static_cast<std::size_t>(p.id[k]);
    const double X = lattice_x_[id], Y = lattice_y_[id];
    const int cell = grid.cell_of(X, Y), column = grid.column_of_cell(cell), row = grid.row_of_cell(cell);
    std::array<int, 9> cells{};
    int n_cells = 0;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        int cr = row + dr, cc = column + dc;
        if (grid.wraps_y()) cr = (cr + grid.ny()) % grid.ny();
        if (grid.wraps_x()) cc = (cc + grid.nx()) % grid.nx();
        if (cr < 0 || cr >= grid.ny() || cc < 0 || cc >= grid.nx()) continue;
        const int id_cell = grid.cell_index(cc, cr);
        if (std::find(cells.begin(), cells.begin() + n_cells, id_cell) == cells.begin() + n_cells)
          cells[static_cast<std::size_t>(n_cells++)] = id_cell;  // a narrow periodic grid repeats cells
      }
    for (int a = 1; a < n_cells; ++a)  // ascending: one summation order, whatever the layout
      for (int b = a; b > 0 && cells[static_cast<std::size_t>(b - 1)] > cells[static_cast<std::size_t>(b)]; --b)
        std::swap(cells[static_cast<std::size_t>(b - 1)], cells[static_cast<std::size_t>(b)]);
    double sw = 0.0, svx = 0.0, svy = 0.0, srho = 0.0;
    for (int q = 0; q < n_cells; ++q) {
      const auto cq = static_cast<std::size_t>(cells[static_cast<std::size_t>(q)]);
      for (auto m = static_cast<std::size_t>(start[cq]); m < static_cast<std::size_t>(start[cq + 1]); ++m) {
        const auto i = static_cast<std::size_t>(order[m]);
        const double w = m4_prime(box_.minimum_image_x(X - ox[i]) / s) * m4_prime(box_.minimum_image_y(Y - oy[i]) / s);
        sw += w;
        svx += w * ovx[i];
        svy += w * ovy[i];
        srho += w * orho[i];
      }
    }
    // A site that no old particle reaches within the interpolation's weight keeps its
    // particle's own values (the weights of a filled neighbourhood sum to ~1).
    const bool reached = sw > 0.1;
    p.x[k] = X;
    p.y[k] = Y;
    p.vx[k] = reached ? svx / sw : ovx[k];
    p.vy[k] = reached ? svy / sw : ovy[k];
    if (continuity_density_) p.rho[k] = reached ? srho / sw : orho[k];
    new_px += p.vx[k];
    new_py += p.vy[k];
  }
  const double fix_x = (old_px - new_px) / static_cast<double>(n), fix_y = (old_py - new_py) / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    p.vx[k] += fix_x;
    p.vy[k] += fix_y;
  }
}

}  // namespace sph
