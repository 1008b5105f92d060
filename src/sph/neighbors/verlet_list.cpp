#include "sph/neighbors/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sph {

VerletList::VerletList(double cutoff, double skin, PeriodicY periodic, std::size_t n_centres)
    : cutoff_(cutoff), skin_(skin), radius_(cutoff + skin), periodic_(periodic), n_centres_(n_centres) {}

bool VerletList::needs_rebuild(const Particles& particles) const {
  if (builds_ == 0 || x_built_.size() != particles.size()) return true;
  const double limit = 0.25 * skin_ * skin_;  // (skin/2)^2
  const std::size_t n = particles.size();
  bool exceeded = false;
  // Every particle is checked (moving wall particles included); `!(d2 <= limit)` is also
  // true for NaN, so a corrupted state always reaches the rebuild and its checks.
#pragma omp parallel for schedule(static) reduction(|| : exceeded)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = particles.x[i] - x_built_[i];
    const double dy = periodic_.minimum_image(particles.y[i] - y_built_[i]);
    exceeded = exceeded || !(dx * dx + dy * dy <= limit);
  }
  return exceeded;
}

void VerletList::rebuild(Particles& particles) {
  sort_by_cell(particles);
  build_lists(particles);
  x_built_ = particles.x;
  y_built_ = particles.y;
  ++builds_;
}

namespace {
double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
}  // namespace

void VerletList::sort_by_cell(Particles& particles) {
  CellGrid grid(min_of(particles.x), max_of(particles.x), periodic_.length, radius_);
  const std::size_t n = particles.size();
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  // Stable counting order by cell within each group keeps fluid first and is deterministic.
  std::vector<std::int32_t>& order = order_;
  auto by_cell = [&](std::int32_t a, std::int32_t b) {
    return grid.cell_of(particles.x[a], particles.y[a]) < grid.cell_of(particles.x[b], particles.y[b]);
  };
  std::stable_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(particles.n_fluid), by_cell);
  std::stable_sort(order.begin() + static_cast<std::ptrdiff_t>(particles.n_fluid), order.end(), by_cell);
  permute_particles(particles, order);
}

void VerletList::build_lists(const Particles& particles) {
  const std::size_t n = particles.size();
  CellGrid grid(min_of(particles.x), max_of(particles.x), periodic_.length, radius_);
  grid.bin(particles.x, particles.y);
  const double radius2 = radius_ * radius_;
  const std::span<const std::int32_t> cell_of = grid.cell_of_particle();

  // Visits the neighbours of i within the search radius, cell by cell, and hands each j to f.
  auto for_each_candidate = [&](std::size_t i, auto&& f) {
    const int cx = grid.cell_x(cell_of[i]), cy = grid.cell_y(cell_of[i]);
    for (int ox = -1; ox <= 1; ++ox) {
      const int nx = cx + ox;
      if (nx < 0 || nx >= grid.nx()) continue;
      for (int oy = -1; oy <= 1; ++oy) {
        const int ny = (cy + oy + grid.ny()) % grid.ny();
        for (const std::int32_t j : grid.particles_in(grid.cell_index(nx, ny))) {
          if (static_cast<std::size_t>(j) == i) continue;
          const double dx = particles.x[i] - particles.x[j];
          const double dy = periodic_.minimum_image(particles.y[i] - particles.y[j]);
          if (dx * dx + dy * dy < radius2) f(j);
        }
      }
    }
  };

  counts_.assign(n_centres_, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n_centres_; ++i) {
    std::int32_t c = 0;
    for_each_candidate(i, [&](std::int32_t) { ++c; });
    counts_[i] = c;
  }
  offsets_.resize(n_centres_ + 1);
  offsets_[0] = 0;
  for (std::size_t i = 0; i < n_centres_; ++i) offsets_[i + 1] = offsets_[i] + counts_[i];
  indices_.resize(static_cast<std::size_t>(offsets_[n_centres_]));
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n_centres_; ++i) {
    std::int32_t* out = indices_.data() + offsets_[i];
    std::int32_t* const begin = out;
    for_each_candidate(i, [&](std::int32_t j) { *out++ = j; });
    std::sort(begin, out);  // increasing j: a fixed summation order, and memory locality
  }
  (void)n;
}

}  // namespace sph
