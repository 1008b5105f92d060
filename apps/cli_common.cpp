#include "cli_common.hpp"

#include <omp.h>

#include "sph/analysis/auto_time_step.hpp"
#include "sph/io/case_loader.hpp"

namespace sphlab_cli {

sph::CaseConfig load_case(const std::string& file, const std::vector<std::string>& overrides) {
  sph::CaseConfig config = sph::load_case(file, overrides);
  sph::resolve_auto_time_step(config);
  return config;
}

void set_threads(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
}

}  // namespace sphlab_cli
