#include "sph/neighbors/verlet_list.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

namespace sph {

/// The full lists, built from the half lists when an observer first asks after a rebuild.
struct VerletList::FullView {
  std::mutex mutex;
  std::atomic<long> built_for{-1};  ///< the builds() count these lists belong to
  std::vector<std::int64_t> offsets;
  std::vector<std::int32_t> indices;
};

VerletList::VerletList(double cutoff, double skin, PeriodicY periodic, std::size_t n_centres)
    : cutoff_(cutoff), skin_(skin), radius_(cutoff + skin), periodic_(periodic), n_centres_(n_centres),
      full_(std::make_unique<FullView>()) {}
VerletList::~VerletList() = default;
VerletList::VerletList(VerletList&&) noexcept = default;
VerletList& VerletList::operator=(VerletList&&) noexcept = default;

// ---------------------------------------------------------------------------------------------
// Rebuild: sort by cell, then the half lists.

void VerletList::rebuild(Particles& particles) {
  const auto [x_min, x_max] = std::minmax_element(particles.x.begin(), particles.x.end());
  CellGrid grid(particles.size() ? *x_min : 0.0, particles.size() ? *x_max : 0.0, periodic_.length, radius_);
  sort_by_cell(particles, grid);
  build_lists(particles, grid);
  x_built_ = particles.x;
  y_built_ = particles.y;
  representative_ = {-1, -1, -1};
  for (std::size_t j = particles.size(); j-- > particles.n_fluid;)
    representative_[static_cast<std::size_t>(particles.kind[j])] = static_cast<std::int32_t>(j);
  row_checks_.resize(rows_.size());
  ++builds_;
}

void VerletList::sort_by_cell(Particles& particles, CellGrid& grid) {
  const std::size_t n = particles.size(), nf = particles.n_fluid;
  order_.resize(n);
  // Counting sort, stable: fluid among fluid (so fluid stays first), boundary among boundary.
  grid.sort(particles.x, particles.y, 0, nf, std::span(order_.data(), nf), fluid_cells_);
  grid.sort(particles.x, particles.y, nf, n, std::span(order_.data() + nf, n - nf), boundary_cells_);
  permute_particles(particles, order_);
  rows_.resize(static_cast<std::size_t>(grid.ny()));
  for (int r = 0; r < grid.ny(); ++r) {
    const auto first = static_cast<std::size_t>(grid.cell_index(0, r));
    const auto last = static_cast<std::size_t>(grid.cell_index(0, r + 1));
    rows_[static_cast<std::size_t>(r)] = {static_cast<std::size_t>(fluid_cells_[first]),
                                          static_cast<std::size_t>(fluid_cells_[last]),
                                          nf + static_cast<std::size_t>(boundary_cells_[first]),
                                          nf + static_cast<std::size_t>(boundary_cells_[last])};
  }
}

void VerletList::build_lists(const Particles& particles, const CellGrid& grid) {
  const std::size_t n = particles.size(), nf = particles.n_fluid;
  n_fluid_ = nf;
  const double radius2 = radius_ * radius_;
  const double* x = particles.x.data();
  const double* y = particles.y.data();
  const PeriodicY periodic = periodic_;
  const std::size_t n_centres = n_centres_;
  const int ny = grid.ny();

  // Hands every j owned by i (see the header) to emit, fluid neighbours first, each part in
  // increasing j.
  auto for_each_owned = [&](std::size_t i, auto&& emit) {
    const int cell = grid.cell_of(x[i], y[i]);
    const int row = grid.row_of_cell(cell), column = grid.column_of_cell(cell);
    const int c0 = std::max(column - 1, 0), c1 = std::min(column + 1, grid.nx() - 1);
    const int next = (row + 1) % ny;
    // Rows in increasing index order: the next row comes first only across the periodic seam.
    std::array<int, 2> rows{row, next};
    int n_rows = ny > 1 ? 2 : 1;
    if (n_rows == 2 && next < row) rows = {next, row};
    for (const auto* starts : {&fluid_cells_, &boundary_cells_}) {
      const std::size_t base = starts == &fluid_cells_ ? 0 : nf;
      for (int k = 0; k < n_rows; ++k) {
        const int r = rows[static_cast<std::size_t>(k)];
        std::size_t a = base + static_cast<std::size_t>((*starts)[static_cast<std::size_t>(grid.cell_index(c0, r))]);
        std::size_t b = base + static_cast<std::size_t>((*starts)[static_cast<std::size_t>(grid.cell_index(c1, r)) + 1]);
        if (r == row) a = std::max(a, i + 1);     // within a row, the lower index owns the pair
        if (i >= n_centres) b = std::min(b, n_centres);  // no pairs among non-centres
        const double xi = x[i], yi = y[i];
        for (std::size_t j = a; j < b; ++j) {
          const double dx = xi - x[j];
          const double dy = periodic.minimum_image(yi - y[j]);
          if (dx * dx + dy * dy < radius2) emit(j);
        }
      }
    }
  };

  fluid_count_.resize(n);
  offsets_.resize(n + 1);
  offsets_[0] = 0;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t fluid = 0, all = 0;
    for_each_owned(i, [&](std::size_t j) {
      fluid += j < nf;
      ++all;
    });
    fluid_count_[i] = fluid;
    offsets_[i + 1] = all;
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  indices_.resize(static_cast<std::size_t>(offsets_[n]) + kEntryPadding);
  std::fill(indices_.end() - static_cast<std::ptrdiff_t>(kEntryPadding), indices_.end(), 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t* out = indices_.data() + offsets_[i];
    for_each_owned(i, [&](std::size_t j) { *out++ = static_cast<std::int32_t>(j); });
  }
}

// ---------------------------------------------------------------------------------------------
// The displacement bound (see the header for the argument).

double VerletList::displacement_bound_in_team(const Particles& particles) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr double big = std::numeric_limits<double>::max();
  const double* x = particles.x.data();
  const double* y = particles.y.data();
  const double* xb = x_built_.data();
  const double* yb = y_built_.data();
  const PeriodicY periodic = periodic_;
  const std::size_t n_rows = rows_.size();

  // Each wall's displacement, from one of its particles.
  std::array<double, 3> sx{}, sy{};
  for (std::size_t g = 0; g < 3; ++g)
    if (const std::int32_t k = representative_[g]; k >= 0) {
      sx[g] = x[k] - xb[k];
      sy[g] = periodic.minimum_image(y[k] - yb[k]);
    }

  // Pass 1: sums for the least-squares fit d = u0 + G x over fluid particles; rigidity and
  // x extent of each wall.
#pragma omp for schedule(static)
  for (std::size_t r = 0; r < n_rows; ++r) {
    RowCheck c;
    bool finite = true;
    for (std::size_t i = rows_[r].fluid_begin; i < rows_[r].fluid_end; ++i) {
      const double dx = x[i] - xb[i], dy = periodic.minimum_image(y[i] - yb[i]);
      finite &= (std::abs(dx) <= big) & (std::abs(dy) <= big);
      c.n += 1.0;
      c.sx += x[i];
      c.sxx += x[i] * x[i];
      c.sdx += dx;
      c.sdy += dy;
      c.sxdx += x[i] * dx;
      c.sxdy += x[i] * dy;
    }
    c.x_min.fill(inf);
    c.x_max.fill(-inf);
    for (std::size_t j = rows_[r].boundary_begin; j < rows_[r].boundary_end; ++j) {
      const auto g = static_cast<std::size_t>(particles.kind[j]);
      const double ex = x[j] - xb[j] - sx[g], ey = periodic.minimum_image(y[j] - yb[j]) - sy[g];
      finite &= (std::abs(ex) <= big) & (std::abs(ey) <= big);
      c.rigid2[g] = std::max(c.rigid2[g], ex * ex + ey * ey);
      c.x_min[g] = std::min(c.x_min[g], x[j]);
      c.x_max[g] = std::max(c.x_max[g], x[j]);
    }
    c.finite = finite;
    row_checks_[r] = c;
  }
  // (implicit barrier) Every thread combines the rows in the same order.
  double n = 0, s_x = 0, s_xx = 0, s_dx = 0, s_dy = 0, s_xdx = 0, s_xdy = 0;
  std::array<double, 3> rigid2{}, x_min, x_max;
  x_min.fill(inf);
  x_max.fill(-inf);
  bool finite = true;
  for (std::size_t r = 0; r < n_rows; ++r) {
    const RowCheck& c = row_checks_[r];
    n += c.n;
    s_x += c.sx;
    s_xx += c.sxx;
    s_dx += c.sdx;
    s_dy += c.sdy;
    s_xdx += c.sxdx;
    s_xdy += c.sxdy;
    finite = finite && c.finite;
    for (std::size_t g = 0; g < 3; ++g) {
      rigid2[g] = std::max(rigid2[g], c.rigid2[g]);
      x_min[g] = std::min(x_min[g], c.x_min[g]);
      x_max[g] = std::max(x_max[g], c.x_max[g]);
    }
  }
  // Any u0, G gives a valid bound; the fit only makes it tight.
  double gx = 0.0, gy = 0.0, u0x = 0.0, u0y = 0.0;
  if (n > 0.0) {
    const double var = n * s_xx - s_x * s_x;
    if (var > 0.0) {
      gx = (n * s_xdx - s_x * s_dx) / var;
      gy = (n * s_xdy - s_x * s_dy) / var;
    }
    if (!std::isfinite(gx) || !std::isfinite(gy)) gx = gy = 0.0;
    u0x = (s_dx - gx * s_x) / n;
    u0y = (s_dy - gy * s_x) / n;
    if (!std::isfinite(u0x) || !std::isfinite(u0y)) u0x = u0y = 0.0;
  }
  const double rc = cutoff_;
  std::array<bool, 3> wall{};
  for (std::size_t g = 0; g < 3; ++g) wall[g] = representative_[g] >= 0;

  // Pass 2: residuals of the fluid particles (it writes other fields than the combination
  // above reads, so no barrier is needed in between).
#pragma omp for schedule(static)
  for (std::size_t r = 0; r < n_rows; ++r) {
    double plain2 = 0.0, fit2 = 0.0;
    std::array<double, 3> to_wall2{};
    for (std::size_t i = rows_[r].fluid_begin; i < rows_[r].fluid_end; ++i) {
      const double dx = x[i] - xb[i], dy = periodic.minimum_image(y[i] - yb[i]);
      plain2 = std::max(plain2, dx * dx + dy * dy);
      const double fx = dx - u0x - gx * x[i], fy = dy - u0y - gy * x[i];
      fit2 = std::max(fit2, fx * fx + fy * fy);
      for (std::size_t g = 0; g < 3; ++g) {
        // Only a fluid particle within r_c in x of a wall can interact with it now.
        const double gap = std::max(x_min[g] - x[i], x[i] - x_max[g]);
        const double wx = dx - sx[g], wy = dy - sy[g];
        if (wall[g] && gap < rc) to_wall2[g] = std::max(to_wall2[g], wx * wx + wy * wy);
      }
    }
    row_checks_[r].plain2 = plain2;
    row_checks_[r].fit2 = fit2;
    row_checks_[r].to_wall2 = to_wall2;
  }
  double plain2 = 0.0, fit2 = 0.0;
  std::array<double, 3> to_wall2{};
  for (std::size_t r = 0; r < n_rows; ++r) {
    plain2 = std::max(plain2, row_checks_[r].plain2);
    fit2 = std::max(fit2, row_checks_[r].fit2);
    for (std::size_t g = 0; g < 3; ++g) to_wall2[g] = std::max(to_wall2[g], row_checks_[r].to_wall2[g]);
  }
  // No thread may start the next check (overwriting row_checks_) before all have read them.
#pragma omp barrier
  if (!finite) return inf;

  // Fluid-fluid pairs: the better of the plain and the fitted bound.
  double bound = std::min(2.0 * std::sqrt(plain2), 2.0 * std::sqrt(fit2) + std::hypot(gx, gy) * rc);
  for (std::size_t g = 0; g < 3; ++g) {
    if (!wall[g]) continue;
    const double e = std::sqrt(rigid2[g]);
    bound = std::max(bound, std::sqrt(to_wall2[g]) + e);  // fluid with wall g
    bound = std::max(bound, 2.0 * e);                       // within wall g
    for (std::size_t h = g + 1; h < 3; ++h) {               // wall g with wall h, if close
      if (!wall[h]) continue;
      const double gap = std::max(x_min[h] - x_max[g], x_min[g] - x_max[h]);
      if (gap < rc) bound = std::max(bound, std::hypot(sx[g] - sx[h], sy[g] - sy[h]) + e + std::sqrt(rigid2[h]));
    }
  }
  return bound;
}

double VerletList::displacement_bound(const Particles& particles) const {
  double bound = 0.0;
#pragma omp parallel
  {
    const double b = displacement_bound_in_team(particles);
#pragma omp master
    bound = b;
  }
  return bound;
}

bool VerletList::needs_rebuild_for(const Particles& particles, double bound) const {
  return builds_ == 0 || x_built_.size() != particles.size() || !(bound <= skin_);
}

bool VerletList::needs_rebuild(const Particles& particles) const {
  if (builds_ == 0 || x_built_.size() != particles.size()) return true;
  return needs_rebuild_for(particles, displacement_bound(particles));
}

// ---------------------------------------------------------------------------------------------
// Full lists.

void VerletList::build_full_view() const {
  FullView& f = *full_;
  const std::size_t n_owners = offsets_.size() - 1;
  const std::size_t nc = std::min(n_centres_, n_owners);
  f.offsets.assign(nc + 1, 0);
  for (std::size_t i = 0; i < n_owners; ++i)
    for (std::size_t k = begin(i); k < end(i); ++k) {
      const auto j = static_cast<std::size_t>(indices_[k]);
      if (i < nc) ++f.offsets[i + 1];
      if (j < nc) ++f.offsets[j + 1];
    }
  for (std::size_t i = 0; i < nc; ++i) f.offsets[i + 1] += f.offsets[i];
  f.indices.resize(static_cast<std::size_t>(f.offsets[nc]));
  std::vector<std::int64_t> fill(f.offsets.begin(), f.offsets.end() - 1);
  for (std::size_t i = 0; i < n_owners; ++i)
    for (std::size_t k = begin(i); k < end(i); ++k) {
      const auto j = static_cast<std::size_t>(indices_[k]);
      if (i < nc) f.indices[static_cast<std::size_t>(fill[i]++)] = static_cast<std::int32_t>(j);
      if (j < nc) f.indices[static_cast<std::size_t>(fill[j]++)] = static_cast<std::int32_t>(i);
    }
  for (std::size_t i = 0; i < nc; ++i)
    std::sort(f.indices.begin() + f.offsets[i], f.indices.begin() + f.offsets[i + 1]);
}

std::span<const std::int32_t> VerletList::neighbors_of(std::size_t i) const {
  FullView& f = *full_;
  if (f.built_for.load(std::memory_order_acquire) != builds_) {
    const std::lock_guard lock(f.mutex);
    if (f.built_for.load(std::memory_order_relaxed) != builds_) {
      build_full_view();
      f.built_for.store(builds_, std::memory_order_release);
    }
  }
  if (i + 1 >= f.offsets.size()) return {};
  return {f.indices.data() + f.offsets[i], static_cast<std::size_t>(f.offsets[i + 1] - f.offsets[i])};
}

}  // namespace sph
