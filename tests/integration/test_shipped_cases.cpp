// Every shipped case file runs (PySPH runs every example for one step in CI): cases/*.toml
// load, pass the preflights and take one time step through the command line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fmt/format.h>
#include <string>

#include "sph/io/case_loader.hpp"

namespace fs = std::filesystem;

TEST(ShippedCases, EachRunsOneStep) {
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SPHLAB_SOURCE_DIR) / "cases")) {
    if (entry.path().extension() != ".toml") continue;
    ++cases;
    const sph::CaseConfig c = sph::load_case_file(entry.path().string());
    const fs::path dir = fs::path(SPHLAB_BINARY_DIR) / "test-runs" / ("shipped-" + entry.path().stem().string());
    const std::string command =
        fmt::format("{} run {} -o {} --overwrite --no-plot -q --threads 1 --set time.end={} > /dev/null 2>&1", SPHLAB_EXE,
                    entry.path().string(), dir.string(), c.time.dt);
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
    EXPECT_TRUE(fs::exists(dir / "summary.json")) << entry.path();
  }
  EXPECT_GE(cases, 10);
}
