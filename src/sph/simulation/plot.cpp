#include "sph/simulation/plot.hpp"

#include <cstdlib>
#include <fmt/format.h>
#include <sys/wait.h>

namespace sph {

std::string plot_python() {
  if (const char* p = std::getenv("SPHLAB_PYTHON"); p && *p) return p;
  if (std::filesystem::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

std::filesystem::path python_script(const std::string& name) {
  if (const char* d = std::getenv("SPHLAB_PYTHON_DIR"); d && *d) return std::filesystem::path(d) / name;
  return std::filesystem::path(SPHLAB_SOURCE_DIR) / "python" / name;
}

namespace {
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

std::string plot_profiles(const std::filesystem::path& run_directory) {
  const auto script = python_script("plot_profiles.py");
  if (!std::filesystem::exists(script)) return fmt::format("profiles.png not drawn: {} not found", script.string());
  const std::string command =
      fmt::format("{} {} {}", quoted(plot_python()), quoted(script.string()), quoted(run_directory.string()));
  const int status = std::system(command.c_str());
  if (status == 0) return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 4)
    return "profiles.png not drawn: matplotlib is not installed (apt install python3-matplotlib)";
  return fmt::format("profiles.png not drawn: `{}` failed", command);
}

}  // namespace sph
