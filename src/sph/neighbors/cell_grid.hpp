#pragma once
// A uniform grid of cells at least one search radius on a side over the box (core/box.hpp):
// a periodic direction is covered exactly ([0, L) in whole cells), an open one from the
// particles' extent. A stable counting sort of particles by cell. No physics here.
//
// Cells are numbered row by row (cell = row * nx + column, a row being a band of constant y),
// so that the three cells of one row around a column are consecutive (two runs across a
// periodic x seam): once particles are sorted by cell, the candidates of a particle in one row
// are one or two contiguous index ranges, and in a long channel all the neighbours of a particle
// lie within a few rows of it in memory.
//
// The number of rows is even or 1: the half neighbour lists give each pair to the particle in
// the lower row (rows of one colour of a two-colouring then never share a pair, see
// verlet_list.hpp). A periodic y needs at least 4 rows (else one row); an open y gets one row
// more where its count is odd (the extra row stays empty). A periodic x needs at least 3
// columns (else one column, every particle of a row a candidate).
#include <cstdint>
#include <span>
#include <vector>

#include "sph/core/box.hpp"

namespace sph {

class CellGrid {
 public:
  /// Cells of side >= radius over the box; [x_min, x_max] x [y_min, y_max] is the particles'
  /// extent (used in an open direction). A periodic direction needs a period of at least
  /// 2 radius (below that the minimum image is ambiguous).
  CellGrid(const Box& box, double x_min, double x_max, double y_min, double y_max, double radius);
  CellGrid() = default;  ///< one cell; reset() before use
  /// As the constructor, keeping the buffers (a rebuild allocates nothing once they have grown).
  void reset(const Box& box, double x_min, double x_max, double y_min, double y_max, double radius);

  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] bool wraps_x() const { return wrap_x_; }
  [[nodiscard]] bool wraps_y() const { return wrap_y_; }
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
  double x_min_ = 0.0, y_min_ = 0.0, inv_cell_x_ = 1.0, inv_cell_y_ = 1.0;
  int nx_ = 1, ny_ = 1;
  bool wrap_x_ = false, wrap_y_ = false;
  std::vector<std::int32_t> cell_, fill_;
};

}  // namespace sph
