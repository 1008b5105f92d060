#pragma once
// The binned y-velocity profile across the channel (SPEC 3): one bin per initial lattice
// column, so at the paper's resolutions each bin holds one column of particles.
#include <span>
#include <vector>

#include "sph/particles/particles.hpp"

namespace sph {

struct ProfileBin {
  double x;       ///< mean x of the particles in the bin (x from the wall plane x = 0)
  double v_mean;  ///< mean v_y
  int count;
};

/// Bin edges halfway between the distinct x positions of the fluid columns (positions closer
/// than `tolerance` count as one column); the outer edges are the wall planes 0 and L.
std::vector<double> column_bin_edges(std::span<const double> fluid_x, double L, double tolerance);

/// Mean v_y of fluid particles per bin; bins that hold no particle are left out.
std::vector<ProfileBin> velocity_profile(const Particles& particles, std::span<const double> edges);

}  // namespace sph
