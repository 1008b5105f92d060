// sphlab advise [CASE.toml] [--set key=value]...: the paper's numbers for a case, no run.
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "sph/analysis/advice.hpp"
#include "sph/particles/couette_lattice.hpp"

namespace {

struct AdviseArguments {
  std::string case_file;
  std::vector<std::string> sets;
};

const sphlab_cli::CommandRegistration registration(20, [](CLI::App& app) -> std::function<int()> {
  auto args = std::make_shared<AdviseArguments>();
  auto* cmd = app.add_subcommand("advise", "print nu0*gamma_dot/K, Ma, Re, dt limits and a verdict, without running");
  cmd->add_option("case", args->case_file, "case file (TOML)");
  cmd->add_option("--set", args->sets, "override a case key, key=value; repeatable");
  return [args] {
    const sph::CaseConfig config = sphlab_cli::load_case(args->case_file, args->sets);
    std::cout << fmt::format("sphlab advise — {} fluid particles\n", sph::couette_fluid_count(config));
    std::cout << sph::format_advice(sph::advise(config));
    return 0;
  };
});

}  // namespace
