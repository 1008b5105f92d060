// sphlab advise [CASE.toml] [--set key=value]...: the paper's numbers for a case, no run, and
// what the measured curves shipped in data/ predict for it (sph/analysis/prediction.hpp).
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "sph/analysis/advice.hpp"
#include "sph/analysis/prediction.hpp"
#include "sph/core/error.hpp"
#include "sph/io/run_directory.hpp"
#include "sph/particles/couette_lattice.hpp"
#include "sph/simulation/preflight.hpp"

namespace {

struct AdviseArguments {
  std::string case_file;
  std::vector<std::string> sets;
  std::string measured;
};

/// The measured curves: --measured FILE, else $SPHLAB_DATA_DIR/measured_mu_ratio.csv, else the
/// source tree's data/measured_mu_ratio.csv (written by `sphlab paper --fig 5`).
std::filesystem::path measured_curves_path(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* d = std::getenv("SPHLAB_DATA_DIR"); d && *d) return std::filesystem::path(d) / "measured_mu_ratio.csv";
  return std::filesystem::path(SPHLAB_SOURCE_DIR) / "data" / "measured_mu_ratio.csv";
}

const sphlab_cli::CommandRegistration registration(20, [](CLI::App& app) -> std::function<int()> {
  auto args = std::make_shared<AdviseArguments>();
  auto* cmd = app.add_subcommand("advise", "print nu0*gamma_dot/K, Ma, Re, dt limits and a verdict, without running");
  cmd->add_option("case", args->case_file, "case file (TOML)");
  cmd->add_option("--set", args->sets, "override a case key, key=value; repeatable");
  cmd->add_option("--measured", args->measured, "measured curves to predict from (default data/measured_mu_ratio.csv)");
  return [args] {
    const sph::CaseConfig config = sphlab_cli::load_case(args->case_file, args->sets);
    (void)sph::preflight(config, sphlab_cli::case_source(args->case_file));  // before any lattice loop
    if (!args->measured.empty()) sph::require_regular_file(args->measured, "measured-curves file (--measured)");
    std::cout << fmt::format("sphlab advise — {} fluid particles\n", sph::couette_fluid_count(config));
    const sph::Advice advice = sph::advise(config);
    std::cout << sph::format_advice(advice);
    const auto path = measured_curves_path(args->measured);
    if (std::filesystem::exists(path)) {
      std::cout << sph::format_prediction(sph::load_measured_curves(path), config.fluid.stiffness, advice.ratio,
                                          advice.v_max, advice.shear_rate, config.fluid.viscosity);
    } else {
      if (!args->measured.empty())
        throw sph::InputError(fmt::format("error: --measured {}: no such file", args->measured));
      std::cout << fmt::format("prediction: no measured curves ({} not found; `sphlab paper --fig 5` writes it)\n",
                               path.string());
    }
    return 0;
  };
});

}  // namespace
