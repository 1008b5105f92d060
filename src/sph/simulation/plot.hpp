#pragma once
// The drawing is done by the Python package python/sphlab_plots (matplotlib): profiles.png at
// the end of a run, `sphlab plot`, `sphlab report`, `sphlab paper`. This finds the interpreter
// and the package and runs it.
#include <filesystem>
#include <string>
#include <vector>

namespace sph {

/// The Python interpreter for plots: $SPHLAB_PYTHON; else the first of `python3` on PATH and
/// Debian's /usr/bin/python3 that can import matplotlib; else "" (see plot_python_problem).
std::string plot_python();

/// Why no interpreter was found, naming what was tried and what to install; "" if one was.
std::string plot_python_problem();

/// The directory holding the packages sphlab_plots and sphlab: $SPHLAB_PYTHON_DIR, else the
/// source tree's python/.
std::filesystem::path python_package_dir();

/// Path of a script shipped in python/ (python_package_dir() / name).
std::filesystem::path python_script(const std::string& name);

/// The shell command `PYTHONPATH=<package dir> <python> -m sphlab_plots <args...>` (each
/// argument quoted). Empty when no interpreter has matplotlib.
std::string plot_package_command(const std::vector<std::string>& args);

/// A shell-quoted word.
std::string shell_quoted(const std::string& s);

/// Runs a shell command; its exit status (1 if it did not exit normally).
int run_shell(const std::string& command);

/// Runs the plot script on a run directory. Returns "" on success, else a message for the user
/// (the run itself has succeeded either way).
std::string plot_profiles(const std::filesystem::path& run_directory);

}  // namespace sph
