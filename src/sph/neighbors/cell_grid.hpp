#pragma once
// A uniform grid of cells at least one search radius on a side, periodic in y, open in x, and
// a stable counting sort of particles by cell. No physics here.
//
// Cells are numbered row by row (cell = row * nx + column, a row being a band of constant y),
// so that the three cells of one row around a column are consecutive: once particles are
// sorted by cell, the candidates of a particle in one row are one contiguous index range, and
// in a long periodic channel all the neighbours of a particle lie within a few rows of it in
// memory.
//
// The number of rows is even (and at least 4) or 1: the half neighbour lists give each pair
// to the particle in the lower row (rows of one colour of a two-colouring then never share a
// pair, see verlet_list.hpp); a channel shorter than 4 search radii gets one row.
#include <cstdint>
#include <span>
#include <vector>

namespace sph {

class CellGrid {
 public:
  /// Cells of side >= radius covering x in [x_min, x_max] and y in [0, H).
  /// Needs H >= 2 radius (below that the minimum image is ambiguous).
  CellGrid(double x_min, double x_max, double H, double radius);
  CellGrid() = default;  ///< one cell; reset() before use
  /// As the constructor, keeping the buffers (a rebuild allocates nothing once they have grown).
  void reset(double x_min, double x_max, double H, double radius);

  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] int n_cells() const { return nx_ * ny_; }
  [[nodiscard]] int cell_of(double x, double y) const;
  [[nodiscard]] int row_of_cell(int cell) const { return cell / nx_; }
  [[nodiscard]] int column_of_cell(int cell) const { return cell % nx_; }
  [[nodiscard]] int cell_index(int column, int row) const { return row * nx_ + column; }

  /// Stable counting sort of particles [first, last) by cell: afterwards order[k] (k in
  /// [0, last - first)) is the particle that goes to place first + k, and the particles of
  /// cell c go to places first + start[c] .. first + start[c + 1]. Allocates nothing once the
  /// buffers have their size.
  void sort(std::span<const double> x, std::span<const double> y, std::size_t first, std::size_t last,
            std::span<std::int32_t> order, std::vector<std::int32_t>& start);

 private:
  double x_min_ = 0.0, inv_cell_x_ = 1.0, inv_cell_y_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::int32_t> cell_, fill_;
};

}  // namespace sph
