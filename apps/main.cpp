// sphlab: the command line. It parses and calls; the library does the work (STYLE 9).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <iostream>

#include "cli_common.hpp"
#include "sph/analysis/advice.hpp"
#include "sph/core/error.hpp"
#include "sph/core/version.hpp"
#include "sph/io/case_loader.hpp"
#include "sph/particles/couette_lattice.hpp"
#include "sph/simulation/run_case.hpp"

namespace {

int run_command(const std::string& case_file, const std::string& out, const std::string& resume,
                const std::vector<std::string>& sets, int threads, bool allow_unstable, bool overwrite, bool no_plot,
                bool quiet) {
  sphlab_cli::set_threads(threads);
  sph::RunOptions options;
  sph::CaseConfig config;
  if (!resume.empty()) {
    // --resume DIR: the case is the directory's resolved config.toml, plus any overrides
    // (time.end to run further; physics keys must not change).
    config = sphlab_cli::load_case(resume + "/config.toml", sets);
    options.directory = resume;
    options.resume = true;
  } else {
    config = sphlab_cli::load_case(case_file, sets);
    options.directory = out.empty() ? std::string("runs/couette") : out;
  }
  options.allow_unstable = allow_unstable;
  options.overwrite = overwrite;
  options.plot = !no_plot;
  options.quiet = quiet;
  const nlohmann::json s = sph::run_case(config, options, std::cout);
  if (!quiet) {
    const auto& ev = s["effective_viscosity"];
    std::cout << fmt::format("summary ({}/summary.json):\n", options.directory.string());
    std::cout << fmt::format("  mu/mu0           {} +- {} over t = {} .. {} ({})\n", ev.value("mean", 0.0),
                             ev.contains("stderr") ? ev["stderr"].dump() : "null", ev["window"]["t_begin"].get<double>(),
                             ev["window"]["t_end"].get<double>(), ev["window"]["method"].get<std::string>());
    std::cout << fmt::format("  dissipation      nominal {} total {} theoretical {}\n", s["dissipation"]["nominal"].dump(),
                             s["dissipation"]["total"].dump(), s["dissipation"]["theoretical"].dump());
    std::cout << fmt::format("  rightmost particle: velocity error {} (relative), boundary force ({}, {})\n",
                             s["rightmost_velocity_error"].dump(), s["rightmost_force"]["x"].dump(),
                             s["rightmost_force"]["y"].dump());
    std::cout << fmt::format("  {} fluid particles, {} steps, {:.3g} s, {:.4g} ns per particle-step\n",
                             s["particles"].get<std::size_t>(), s["steps"].get<long>(), s["wall_seconds"].get<double>(),
                             s["ns_per_particle_step"].is_null() ? 0.0 : s["ns_per_particle_step"].get<double>());
  }
  return 0;
}

int advise_command(const std::string& case_file, const std::vector<std::string>& sets) {
  const sph::CaseConfig config = sphlab_cli::load_case(case_file, sets);
  std::cout << fmt::format("sphlab advise — {} fluid particles\n", sph::couette_fluid_count(config));
  std::cout << sph::format_advice(sph::advise(config));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphlab: traditional SPH laboratory (Zhou, Ge & Li 2013 plane Couette flow)"};
  app.set_version_flag("--version", fmt::format("sphlab {} ({})", sph::version_string, sph::git_revision));
  app.require_subcommand(1);

  std::string case_file, out, resume;
  std::vector<std::string> sets;
  int threads = 0;
  bool allow_unstable = false, overwrite = false, no_plot = false, quiet = false;

  auto* run = app.add_subcommand("run", "run a case (the built-in default, the paper's Fig. 3 case, when no file is given)");
  run->add_option("case", case_file, "case file (TOML); see docs/config.md");
  run->add_option("-o,--output", out, "run directory (default runs/couette)");
  run->add_option("--resume", resume, "continue the run in DIR from its checkpoint (to a later time.end with --set)");
  run->add_option("--set", sets, "override a case key, key=value (arrays as [a,b]); repeatable");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)");
  run->add_flag("--allow-unstable", allow_unstable, "run even if time.dt exceeds a stability limit by more than 1.5x");
  run->add_flag("--overwrite", overwrite, "replace a run already in the output directory");
  run->add_flag("--no-plot", no_plot, "do not draw profiles.png");
  run->add_flag("-q,--quiet", quiet, "no header or summary on stdout");

  auto* adv = app.add_subcommand("advise", "print nu0*gamma_dot/K, Ma, Re, dt limits and a verdict, without running");
  adv->add_option("case", case_file, "case file (TOML)");
  adv->add_option("--set", sets, "override a case key, key=value; repeatable");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : sph::exit_input_error;
  }
  try {
    if (*run) return run_command(case_file, out, resume, sets, threads, allow_unstable, overwrite, no_plot, quiet);
    if (*adv) return advise_command(case_file, sets);
  } catch (const sph::InputError& e) {
    std::cerr << e.what() << "\n";
    return sph::exit_input_error;
  } catch (const sph::InstabilityError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return sph::exit_instability;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
