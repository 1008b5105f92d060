#pragma once
// What the command-line tests share: running `sphlab ARGS` (SPHLAB_EXE) with its output
// captured, and reading a file whole.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cli_test {

struct Result {
  int status;          ///< the exit status, -1 if the process did not exit normally
  std::string output;  ///< stdout and stderr together
};

/// Runs `sphlab ARGUMENTS` (a shell command line; stdin is /dev/null) and waits for it.
inline Result sphlab(const std::string& arguments) {
  const std::string command = std::string(SPHLAB_EXE) + " " + arguments + " 2>&1 < /dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

/// The file's bytes ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace cli_test
