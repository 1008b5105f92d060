// results.csv from fake run directories: the summary's own statistics, the steady flag, and
// rows for unfinished and failed cases.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "sph/io/csv_reader.hpp"
#include "sph/study/study_results.hpp"

namespace fs = std::filesystem;

namespace {

TEST(StudyResults, OneRowPerCaseFromSummaries) {
  const fs::path root = fs::temp_directory_path() / "sphlab_test_study_results";
  fs::remove_all(root);
  const auto spec = sph::load_study_string(
      "[study]\nname = \"t\"\n[study.grid]\n\"fluid.stiffness\" = [1.625, 6.5]\n\"walls.right_velocity\" = [0.1]\n"
      "[[study.case]]\n\"kernel.type\" = \"cubic_spline\"\n",
      "s.toml", ".");
  const auto cases = sph::expand_study(spec);
  ASSERT_EQ(cases.size(), 3u);
  fs::create_directories(root / cases[0].directory);
  std::ofstream(root / cases[0].directory / "summary.json") << R"({
    "ratio": 0.006153846, "steady": false, "wall_seconds": 12.5, "particles": 760, "steps": 1000,
    "ns_per_particle_step": 1000.0,
    "effective_viscosity": {"mean": 1.25, "stderr": 0.01,
                            "window": {"t_begin": 100.0, "t_end": 500.0, "steady": false}},
    "dissipation": {"nominal": 0.1, "total": 0.2, "theoretical": 0.0767}})";
  fs::create_directories(root / cases[1].directory);
  std::ofstream(root / cases[1].directory / sph::failure_marker) << "failed";
  const fs::path path = sph::write_results(spec, cases, root);

  const sph::CsvTable t = sph::read_csv(path);  // every row has one cell per column
  EXPECT_EQ(t.columns, sph::results_columns({"fluid.stiffness", "walls.right_velocity", "kernel.type"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0][t.index("fluid.stiffness")], 1.625);
  EXPECT_EQ(t.rows[0][t.index("mu_ratio")], 1.25);
  EXPECT_EQ(t.rows[0][t.index("mu_ratio_stderr")], 0.01);
  EXPECT_EQ(t.rows[0][t.index("steady")], 0.0);  // flagged, not dropped
  EXPECT_EQ(t.rows[0][t.index("dissipation_total")], 0.2);
  EXPECT_EQ(t.rows[0][t.index("wall_seconds")], 12.5);
  EXPECT_EQ(t.rows[0][t.index("window_t_begin")], 100.0);
  EXPECT_TRUE(std::isnan(t.rows[1][t.index("mu_ratio")]));
  // The explicit case leaves the grid keys at the base's values, written out.
  EXPECT_EQ(t.rows[2][t.index("fluid.stiffness")], 1.625);
  EXPECT_EQ(t.rows[2][t.index("walls.right_velocity")], 0.2);

  std::ifstream in(path);
  std::string header, row0, row1, row2;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_NE(row0.find(",finished,fluid.stiffness=1.625__walls.right_velocity=0.1"), std::string::npos) << row0;
  EXPECT_NE(row1.find(",failed,"), std::string::npos) << row1;
  EXPECT_NE(row2.find("cubic_spline"), std::string::npos);
  EXPECT_NE(row2.find(",unfinished,kernel.type=cubic_spline"), std::string::npos) << row2;
  fs::remove_all(root);
}

}  // namespace
