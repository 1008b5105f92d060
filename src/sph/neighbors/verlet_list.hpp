#pragma once
// Neighbour lists with a skin (Verlet 1967), kept across steps. Each centre particle i gets
// the full list of particles j != i within r_c + skin at build time, in increasing j. The
// list is rebuilt, and the particles re-sorted by cell, only when some particle has moved
// more than skin/2 since the last build: until then no pair can have come from beyond
// r_c + skin to within r_c, so filtering r < r_c in the pair loops gives exactly the pairs
// of a rebuild every step.
//
// Full lists (each pair seen from both sides) let every pair loop gather into its own
// particle only: no write conflicts, and sums in a fixed order whatever the thread count.
#include <cstdint>
#include <span>
#include <vector>

#include "sph/core/periodic.hpp"
#include "sph/neighbors/cell_grid.hpp"
#include "sph/particles/particles.hpp"

namespace sph {

class VerletList {
 public:
  /// cutoff: interaction radius r_c; skin: absolute skin length; n_centres: list owners are
  /// particles [0, n_centres) (fluid only, or all particles when boundary particles need
  /// a summation density).
  VerletList(double cutoff, double skin, PeriodicY periodic, std::size_t n_centres);

  /// True when a particle has moved more than skin/2 since the last build (or on NaN).
  [[nodiscard]] bool needs_rebuild(const Particles& particles) const;

  /// Re-sorts the particles by cell (fluid among fluid, boundary among boundary) and
  /// rebuilds the lists.
  void rebuild(Particles& particles);

  [[nodiscard]] std::span<const std::int32_t> neighbors_of(std::size_t i) const {
    return {indices_.data() + offsets_[i], static_cast<std::size_t>(offsets_[i + 1] - offsets_[i])};
  }
  [[nodiscard]] std::size_t n_centres() const { return n_centres_; }
  [[nodiscard]] std::size_t total_entries() const { return indices_.size(); }
  [[nodiscard]] long builds() const { return builds_; }
  [[nodiscard]] double cutoff() const { return cutoff_; }
  [[nodiscard]] const PeriodicY& periodic() const { return periodic_; }

 private:
  void sort_by_cell(Particles& particles);
  void build_lists(const Particles& particles);

  double cutoff_, skin_, radius_;
  PeriodicY periodic_;
  std::size_t n_centres_;
  long builds_ = 0;
  std::vector<std::int32_t> offsets_, indices_, counts_, order_;
  std::vector<double> x_built_, y_built_;
};

}  // namespace sph
