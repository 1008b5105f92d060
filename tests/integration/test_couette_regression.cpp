// The Couette contract of the scene redesign (issue 11): today's Couette cases give, bit for
// bit, the timeseries.csv and profiles.csv that main gave before the redesign (commit 719adf5).
// The stored files and the cases that made them are in tests/data/couette_regression
// (README.md there: provenance). Seven short cases cover every integrator, kernel, EOS, wall
// pressure treatment, the perturbation, a moving left wall, beta_max, body force, the four
// paper resolutions (760 to 4800 particles), the paper's ramp, and 1 and 2 threads. A property
// test stands beside the stored numbers: the Fig. 3 validation (series solution, the paper's
// numbers) runs the same code. Exact equality is the point: any change of arithmetic in the
// loops or the observers, even of the last bit, fails here.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <filesystem>
#include <ostream>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path data_dir = fs::path(SPHLAB_SOURCE_DIR) / "tests" / "data" / "couette_regression";

struct Case {
  std::string name, threads, overrides;
};

std::vector<Case> read_cases() {
  std::vector<Case> cases;
  std::ifstream in(data_dir / "cases.txt");
  std::string line;
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(' '));
    s.erase(s.find_last_not_of(' ') + 1);
    return s;
  };
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('|'), b = line.find('|', a + 1);
    cases.push_back({trim(line.substr(0, a)), trim(line.substr(a + 1, b - a - 1)), trim(line.substr(b + 1))});
  }
  return cases;
}

using cli_test::slurp;

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class CouetteRegression : public ::testing::TestWithParam<Case> {};

TEST_P(CouetteRegression, ReproducesMainBeforeTheScenesBitForBit) {
  const Case& c = GetParam();
  const fs::path dir = fs::path(SPHLAB_BINARY_DIR) / "test-runs" / ("regression-" + c.name);
  std::string arguments = "run -q --no-plot --overwrite -o " + dir.string() + " --threads " + c.threads;
  std::stringstream words(c.overrides);
  for (std::string w; words >> w;) arguments += " --set '" + w + "'";
  const cli_test::Result r = cli_test::sphlab(arguments);
  ASSERT_EQ(r.status, 0) << arguments << "\n" << r.output;
  for (const char* file : {"timeseries.csv", "profiles.csv"}) {
    const std::string stored = slurp(data_dir / (c.name + "." + file)), now = slurp(dir / file);
    ASSERT_FALSE(stored.empty());
    EXPECT_TRUE(stored == now) << c.name << ": " << file << " differs from the stored numbers of main 719adf5";
  }
}

INSTANTIATE_TEST_SUITE_P(StoredCases, CouetteRegression, ::testing::ValuesIn(read_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
