#pragma once
// Draws a run's profiles.png with the shipped matplotlib script (python/plot_profiles.py).
#include <filesystem>
#include <string>

namespace sph {

/// The Python interpreter for plots: $SPHLAB_PYTHON, else /usr/bin/python3 (Debian's, which
/// has python3-matplotlib), else python3 on PATH.
std::string plot_python();

/// Path of a script shipped in python/: $SPHLAB_PYTHON_DIR, else the source tree's python/.
std::filesystem::path python_script(const std::string& name);

/// Runs the plot script on a run directory. Returns "" on success, else a message for the user
/// (the run itself has succeeded either way).
std::string plot_profiles(const std::filesystem::path& run_directory);

}  // namespace sph
