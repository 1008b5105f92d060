// Resume logic on fake run directories: finished / resumable / restart / never started; and
// the dealing of cases over MPI ranks.
#include <gtest/gtest.h>

#include <fstream>

#include "sph/core/error.hpp"
#include "sph/study/case_dealing.hpp"
#include "sph/study/case_status.hpp"

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sphlab_test_study_resume_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void touch(const fs::path& p) { std::ofstream(p) << "x"; }

TEST(StudyResume, StatusFromTheFilesARunLeaves) {
  const fs::path root = fresh_dir("status");
  EXPECT_EQ(sph::case_status(root / "never"), sph::CaseStatus::not_started);
  fs::create_directories(root / "empty");
  touch(root / "empty" / "case.toml");  // the study wrote the case, the run never began
  EXPECT_EQ(sph::case_status(root / "empty"), sph::CaseStatus::not_started);
  fs::create_directories(root / "early");
  touch(root / "early" / "config.toml");  // killed before its first checkpoint
  EXPECT_EQ(sph::case_status(root / "early"), sph::CaseStatus::restart);
  fs::create_directories(root / "stopped");
  touch(root / "stopped" / "config.toml");
  touch(root / "stopped" / "checkpoint.bin");
  EXPECT_EQ(sph::case_status(root / "stopped"), sph::CaseStatus::resumable);
  fs::create_directories(root / "done");
  touch(root / "done" / "config.toml");
  touch(root / "done" / "checkpoint.bin");
  touch(root / "done" / "summary.json");  // written atomically, last
  EXPECT_EQ(sph::case_status(root / "done"), sph::CaseStatus::finished);
  fs::remove_all(root);
}

TEST(StudyDealing, TwoRanksSplitTheCasesRoundRobin) {
  EXPECT_EQ(sph::cases_for_rank(5, 0, 2), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(sph::cases_for_rank(5, 1, 2), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(sph::cases_for_rank(1, 1, 2), (std::vector<std::size_t>{}));
  EXPECT_EQ(sph::cases_for_rank(3, 0, 1), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(StudyDealing, EveryCaseExactlyOnceForAnyRankCount) {
  for (int ranks = 1; ranks <= 7; ++ranks) {
    std::vector<int> seen(23, 0);
    for (int r = 0; r < ranks; ++r)
      for (std::size_t i : sph::cases_for_rank(23, r, ranks)) ++seen.at(i);
    for (int s : seen) EXPECT_EQ(s, 1) << ranks << " ranks";
  }
}

TEST(StudyDealing, InvalidRankThrows) {
  EXPECT_THROW((void)sph::cases_for_rank(3, 2, 2), sph::InputError);
  EXPECT_THROW((void)sph::cases_for_rank(3, -1, 2), sph::InputError);
  EXPECT_THROW((void)sph::cases_for_rank(3, 0, 0), sph::InputError);
}

}  // namespace
