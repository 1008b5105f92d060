#include "cli_common.hpp"

#include <omp.h>

#include "sph/analysis/auto_time_step.hpp"
#include "sph/io/case_loader.hpp"
#include "sph/io/run_directory.hpp"

namespace sphlab_cli {

sph::CaseConfig load_case(const std::string& file, const std::vector<std::string>& overrides) {
  if (!file.empty()) sph::require_regular_file(file, "case file");
  sph::CaseConfig config = sph::load_case(file, overrides);
  sph::resolve_auto_time_step(config);
  return config;
}

std::string case_source(const std::string& file) {
  return file.empty() ? std::string("built-in default case with --set overrides") : file;
}

void set_threads(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
}

}  // namespace sphlab_cli
