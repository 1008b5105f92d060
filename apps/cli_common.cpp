#include "cli_common.hpp"

#include <omp.h>

#include "sph/io/case_loader.hpp"
#include "sph/io/run_directory.hpp"

namespace sphlab_cli {

sph::CaseConfig load_case(const std::string& file, const std::vector<std::string>& overrides) {
  if (!file.empty()) sph::require_regular_file(file, "case file");
  sph::CaseConfig config = file.empty() ? sph::CaseConfig{} : sph::load_case_file(file);
  for (const auto& assignment : overrides) sph::apply_override(config, assignment);
  sph::validate_case(config, file.empty() ? std::string("built-in default case with --set overrides") : file);
  return config;
}

std::string case_source(const std::string& file) {
  return file.empty() ? std::string("built-in default case with --set overrides") : file;
}

void set_threads(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
}

}  // namespace sphlab_cli
