#pragma once
// The two-phase schedule of every pair pass over the half lists (verlet_list.hpp). Rows of one
// parity never share a pair, so each phase runs its rows in parallel; phase 0 also initialises
// the sums of its rows and of the row after each (which only it touches in that phase), phase 1
// finishes both (all their contributions are then in). Every sum thus has one order, set by
// the lists alone: the results are bit-identical whatever the thread count.

#include <cstddef>

namespace sph {

/// Called inside a parallel region: init_row(r) starts row r's sums, do_row(r) adds the pairs
/// row r owns (to its rows and the next), and finish_row(r) derives what needs row r's complete
/// sums. A single row runs on one thread.
template <class Init, class Do, class Finish>
void for_rows_by_parity(std::size_t n_rows, Init&& init_row, Do&& do_row, Finish&& finish_row) {
  if (n_rows == 1) {
#pragma omp single
    {
      init_row(0);
      do_row(0);
      finish_row(0);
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
    finish_row(2 * q + 1);
    finish_row((2 * q + 2) % n_rows);
  }
}

}  // namespace sph
