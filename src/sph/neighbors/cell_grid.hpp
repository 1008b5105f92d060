#pragma once
// A uniform grid of square cells at least one search radius wide, periodic in y, open in x.
// It bins particles (counting sort) and lists the 3x3 block of cells around each cell. No
// physics here.
#include <cstdint>
#include <span>
#include <vector>

namespace sph {

class CellGrid {
 public:
  /// Cells of side >= radius covering x in [x_min, x_max] and y in [0, H).
  /// Needs H >= 3 radius so that the 3x3 stencil never visits a cell twice.
  CellGrid(double x_min, double x_max, double H, double radius);

  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] int cell_of(double x, double y) const;
  [[nodiscard]] int cell_x(int cell) const { return cell / ny_; }
  [[nodiscard]] int cell_y(int cell) const { return cell % ny_; }
  [[nodiscard]] int cell_index(int cx, int cy) const { return cx * ny_ + cy; }

  /// Bins the given positions: afterwards particles_in(c) lists the particles of cell c in
  /// increasing index order.
  void bin(std::span<const double> x, std::span<const double> y);
  [[nodiscard]] std::span<const std::int32_t> particles_in(int cell) const {
    return {sorted_.data() + start_[cell], static_cast<std::size_t>(start_[cell + 1] - start_[cell])};
  }
  [[nodiscard]] std::span<const std::int32_t> cell_of_particle() const { return cell_; }

 private:
  double x_min_, inv_cell_x_, inv_cell_y_;
  int nx_, ny_;
  std::vector<std::int32_t> cell_, start_, sorted_, fill_;
};

}  // namespace sph
