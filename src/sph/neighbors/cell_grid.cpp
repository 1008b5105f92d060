#include "sph/neighbors/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph {

CellGrid::CellGrid(const Box& box, double x_min, double x_max, double y_min, double y_max, double radius) {
  reset(box, x_min, x_max, y_min, y_max, radius);
}

void CellGrid::reset(const Box& box, double x_min, double x_max, double y_min, double y_max, double radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("CellGrid: the search radius must be positive");
  wrap_x_ = box.periodic_x();
  wrap_y_ = box.periodic_y();
  if (wrap_x_) {
    if (!(box.lx >= 2.0 * radius))
      throw std::invalid_argument("CellGrid: the periodic length in x must be at least 2 search radii");
    const int columns = static_cast<int>(std::floor(box.lx / radius));
    x_min_ = 0.0;
    nx_ = columns >= 3 ? columns : 1;
    inv_cell_x_ = static_cast<double>(nx_) / box.lx;
  } else {
    // Cells exactly `radius` wide (the last may stick out).
    x_min_ = x_min;
    nx_ = std::max(1, static_cast<int>(std::floor((x_max - x_min) / radius)) + 1);
    inv_cell_x_ = 1.0 / radius;
  }
  if (wrap_y_) {
    if (!(box.ly >= 2.0 * radius))
      throw std::invalid_argument("CellGrid: the periodic length must be at least 2 search radii");
    // The period split into ny equal rows.
    const int rows = static_cast<int>(std::floor(box.ly / radius));
    y_min_ = 0.0;
    ny_ = rows >= 4 ? rows - rows % 2 : 1;
    inv_cell_y_ = static_cast<double>(ny_) / box.ly;
  } else {
    const int rows = std::max(1, static_cast<int>(std::floor((y_max - y_min) / radius)) + 1);
    y_min_ = y_min;
    ny_ = rows == 1 ? 1 : rows + rows % 2;
    inv_cell_y_ = 1.0 / radius;
  }
}

int CellGrid::cell_of(double x, double y) const {
  const int cx = std::clamp(static_cast<int>((x - x_min_) * inv_cell_x_), 0, nx_ - 1);
  const int cy = std::clamp(static_cast<int>((y - y_min_) * inv_cell_y_), 0, ny_ - 1);
  return cell_index(cx, cy);
}

void CellGrid::sort(std::span<const double> x, std::span<const double> y, std::size_t first, std::size_t last,
                    std::span<std::int32_t> order, std::vector<std::int32_t>& start) {
  const std::size_t n = last - first;
  const int cells = n_cells();
  cell_.resize(n);
  start.assign(static_cast<std::size_t>(cells) + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    cell_[k] = cell_of(x[first + k], y[first + k]);
    ++start[static_cast<std::size_t>(cell_[k]) + 1];
  }
  for (int c = 0; c < cells; ++c) start[c + 1] += start[c];
  fill_.assign(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) order[fill_[cell_[k]]++] = static_cast<std::int32_t>(first + k);
}

}  // namespace sph
