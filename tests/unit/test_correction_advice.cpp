// sphlab advise's corrections lines (analysis/correction_advice.hpp) from a measured-points file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sph/analysis/correction_advice.hpp"
#include "sph/core/error.hpp"

namespace fs = std::filesystem;

namespace {

fs::path write_points(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

sph::CaseConfig elastic_case() {
  sph::CaseConfig c;
  c.fluid.stiffness = 6.5;
  c.walls.right_velocity = 0.025;  // nu0 gamma_dot / K = 3.85e-4
  return c;
}

}  // namespace

TEST(CorrectionAdvice, NamesTheBestCorrectionsAtTheNearestMeasuredRatioFirst) {
  const fs::path file = write_points("sphlab-corrections-points.csv",
                                     "# test\ncorrection,ratio,mu_ratio,stderr,steady,status\n"
                                     "\"shifting (Lind)\",0.000384615,1.9,0.02,1,finished\n"
                                     "\"kernel gradient\",0.000384615,0.997,0.001,1,finished\n"
                                     "\"XSPH, eps = 0.5\",0.000384615,,,0,failed\n"
                                     "\"kernel gradient\",0.00615,1.001,0.001,1,finished\n");
  const sph::CaseConfig c = elastic_case();
  const std::string text = sph::corrections_advice(c, sph::advise(c), file);
  const auto best = text.find("kernel gradient"), worse = text.find("shifting (Lind)");
  ASSERT_NE(best, std::string::npos) << text;
  ASSERT_NE(worse, std::string::npos) << text;
  EXPECT_LT(best, worse) << text;
  EXPECT_NE(text.find("0.000385"), std::string::npos) << text;
  EXPECT_NE(text.find("XSPH, eps = 0.5"), std::string::npos) << text;  // a quoted comma
  EXPECT_NE(text.find("stopped unstable"), std::string::npos) << text;
  EXPECT_EQ(text.find("1.001"), std::string::npos) << "a point at another ratio: " << text;
}

TEST(CorrectionAdvice, SaysNothingOnTheNewtonianSideAndNamesAMalformedFile) {
  sph::CaseConfig newtonian;  // the Fig. 3 case, 1.2e-2
  const fs::path good = write_points("sphlab-corrections-good.csv", "correction,ratio,mu_ratio,stderr,steady,status\n");
  EXPECT_EQ(sph::corrections_advice(newtonian, sph::advise(newtonian), good), "");
  const fs::path bad = write_points("sphlab-corrections-bad.csv", "correction,ratio\n\"a\",1,2\n");
  EXPECT_THROW((void)sph::load_measured_corrections(bad), sph::RuntimeError);
  const sph::CaseConfig c = elastic_case();
  EXPECT_NE(sph::corrections_advice(c, sph::advise(c), bad).find(bad.string()), std::string::npos);
}
