// sphlab run [CASE.toml] [-o DIR] [--set key=value]... [--threads N] [--resume DIR]
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "sph/core/error.hpp"
#include "sph/simulation/run_case.hpp"
#include "sph/io/run_directory.hpp"
#include "sph/simulation/stop_signal.hpp"

namespace {

struct RunArguments {
  std::string case_file, out, resume;
  std::vector<std::string> sets;
  int threads = 0;
  bool allow_unstable = false, overwrite = false, no_plot = false, quiet = false;
};

void print_summary(const nlohmann::json& s, const std::string& dir) {
  const auto& ev = s["effective_viscosity"];
  std::cout << fmt::format("summary ({}/summary.json):\n", dir);
  std::cout << fmt::format("  mu/mu0           {:.6g} +- {} over t = {:g} .. {:g} ({}{})\n", ev.value("mean", 0.0),
                           ev.contains("stderr") && !ev["stderr"].is_null() ? fmt::format("{:.2g}", ev["stderr"].get<double>())
                                                                            : std::string("n/a"),
                           ev["window"]["t_begin"].get<double>(), ev["window"]["t_end"].get<double>(),
                           ev["window"]["method"].get<std::string>(),
                           ev["window"]["steady"].get<bool>() ? "" : "; NOT steady: " + ev["window"]["reason"].get<std::string>());
  auto num = [](const nlohmann::json& j) { return j.is_null() ? std::string("n/a") : fmt::format("{:.5g}", j.get<double>()); };
  std::cout << fmt::format("  dissipation      nominal {} total {} theoretical {}\n", num(s["dissipation"]["nominal"]),
                           num(s["dissipation"]["total"]), num(s["dissipation"]["theoretical"]));
  std::cout << fmt::format("  rightmost particle: velocity error {} (relative), boundary force ({}, {})\n",
                           num(s["rightmost_velocity_error"]), num(s["rightmost_force"]["x"]), num(s["rightmost_force"]["y"]));
  std::cout << fmt::format("  {} fluid particles, {} steps, {:.3g} s, {} ns per particle-step\n",
                           s["particles"].get<std::size_t>(), s["steps"].get<long>(), s["wall_seconds"].get<double>(),
                           num(s["ns_per_particle_step"]));
}

int run(const RunArguments& a) {
  sphlab_cli::set_threads(a.threads);
  sph::RunOptions options;
  sph::CaseConfig config;
  if (!sph::watch_study_parent()) {
    std::cerr << "sphlab run: the study that started this run is gone; not starting\n";
    return 128 + 15;
  }
  if (!a.resume.empty()) {
    // --resume DIR: the case is the directory's resolved config.toml plus any overrides
    // (time.end to run further; physics keys must not change).
    if (!a.case_file.empty())
      throw sph::InputError(fmt::format("error: --resume {} takes its case from {}/config.toml, not from {}; drop {} "
                                        "(change time.end or output.* with --set)",
                                        a.resume, a.resume, a.case_file, a.case_file));
    if (!a.out.empty())
      throw sph::InputError(fmt::format("error: --resume {} continues the run in {} itself; drop -o {} (to start a new "
                                        "run elsewhere: `sphlab run {}/config.toml -o {}`)",
                                        a.resume, a.resume, a.out, a.resume, a.out));
    sph::check_resumable(a.resume);
    config = sphlab_cli::load_case(a.resume + "/config.toml", a.sets);
    options.source = a.resume + "/config.toml";
    options.directory = a.resume;
    options.resume = true;
  } else {
    config = sphlab_cli::load_case(a.case_file, a.sets);
    options.source = sphlab_cli::case_source(a.case_file);
    options.directory = a.out.empty() ? std::string("runs/couette") : a.out;
  }
  options.allow_unstable = a.allow_unstable;
  options.overwrite = a.overwrite;
  options.plot = !a.no_plot;
  options.quiet = a.quiet;
  const nlohmann::json s = sph::run_case(config, options, std::cout);
  if (!a.quiet) print_summary(s, options.directory.string());
  return 0;
}

const sphlab_cli::CommandRegistration registration(10, [](CLI::App& app) -> std::function<int()> {
  auto args = std::make_shared<RunArguments>();
  auto* cmd = app.add_subcommand("run", "run a case (the built-in default, the paper's Fig. 3 case, when no file is given)");
  cmd->add_option("case", args->case_file, "case file (TOML); see docs/config.md");
  cmd->add_option("-o,--output", args->out, "run directory (default runs/couette)");
  cmd->add_option("--resume", args->resume, "continue the run in DIR from its checkpoint (further with --set time.end=...)");
  cmd->add_option("--set", args->sets, "override a case key, key=value (arrays as [a,b]); repeatable");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, sphlab_cli::max_threads));
  cmd->add_flag("--allow-unstable", args->allow_unstable, "run even if time.dt exceeds a stability limit by more than 1.5x");
  cmd->add_flag("--overwrite", args->overwrite, "replace a run already in the output directory");
  cmd->add_flag("--no-plot", args->no_plot, "do not draw profiles.png");
  cmd->add_flag("-q,--quiet", args->quiet, "no header or summary on stdout");
  return [args] { return run(*args); };
});

}  // namespace
