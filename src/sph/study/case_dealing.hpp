#pragma once
// How the cases of a study are dealt over the ranks of `mpirun -np R sphlab study ...`:
// round-robin by case index, a pure function of (case count, rank, ranks), so that every rank
// computes its share alone, without messages, and the same study always lands the same way.
#include <cstddef>
#include <vector>

namespace sph {

/// The case indices rank `rank` of `ranks` runs: rank, rank + ranks, rank + 2 ranks, ...
/// Throws InputError unless 0 <= rank < ranks.
[[nodiscard]] std::vector<std::size_t> cases_for_rank(std::size_t n_cases, int rank, int ranks);

}  // namespace sph
