#pragma once
// What `sphlab plot` and `sphlab report` share: checking the directory, the advice of a run
// (computed here, in C++, and handed to the plotting package as JSON), running the package.
#include <string>
#include <vector>

namespace sphlab_cli {

/// Runs `python3 -m sphlab_plots ARGS` for DIR (a run: with --advice FILE, the advice of its
/// config.toml). Throws sph::InputError when DIR is neither a run nor a study; returns the
/// package's exit status (its messages go to stderr), 1 when no Python has matplotlib.
int run_plot_package(const std::string& command, const std::string& directory, std::vector<std::string> args);

}  // namespace sphlab_cli
