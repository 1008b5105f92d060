#include "sph/neighbors/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph {

CellGrid::CellGrid(double x_min, double x_max, double H, double radius) : x_min_(x_min) {
  if (!(radius > 0.0) || H < 3.0 * radius)
    throw std::invalid_argument("CellGrid: the periodic length must be at least 3 search radii");
  nx_ = std::max(1, static_cast<int>(std::floor((x_max - x_min) / radius)) + 1);
  ny_ = std::max(3, static_cast<int>(std::floor(H / radius)));
  // x: cells exactly `radius` wide (the last may stick out); y: H split into ny equal cells.
  inv_cell_x_ = 1.0 / radius;
  inv_cell_y_ = static_cast<double>(ny_) / H;
}

int CellGrid::cell_of(double x, double y) const {
  const int cx = std::clamp(static_cast<int>((x - x_min_) * inv_cell_x_), 0, nx_ - 1);
  const int cy = std::clamp(static_cast<int>(y * inv_cell_y_), 0, ny_ - 1);
  return cell_index(cx, cy);
}

void CellGrid::bin(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = x.size();
  const int n_cells = nx_ * ny_;
  cell_.resize(n);
  start_.assign(static_cast<std::size_t>(n_cells) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_[i] = cell_of(x[i], y[i]);
    ++start_[static_cast<std::size_t>(cell_[i]) + 1];
  }
  for (int c = 0; c < n_cells; ++c) start_[c + 1] += start_[c];
  sorted_.resize(n);
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill_[cell_[i]]++] = static_cast<std::int32_t>(i);
}

}  // namespace sph
