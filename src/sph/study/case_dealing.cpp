#include "sph/study/case_dealing.hpp"

#include <fmt/format.h>

#include "sph/core/error.hpp"

namespace sph {

std::vector<std::size_t> cases_for_rank(std::size_t n_cases, int rank, int ranks) {
  if (ranks < 1 || rank < 0 || rank >= ranks)
    throw InputError(fmt::format("error: MPI rank {} of {} ranks is not a valid rank", rank, ranks));
  std::vector<std::size_t> mine;
  for (auto i = static_cast<std::size_t>(rank); i < n_cases; i += static_cast<std::size_t>(ranks)) mine.push_back(i);
  return mine;
}

}  // namespace sph
