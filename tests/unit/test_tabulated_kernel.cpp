// kernel.evaluation = "table" (kernels/tabulated.hpp): the table's error against the formula
// is the one docs/config.md and docs/performance.md state, it keeps the kernel's properties to
// that error, and a run with it stays within that error of the exact run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "error_message.hpp"
#include "sph/core/error.hpp"
#include "sph/io/case_loader.hpp"
#include "sph/kernels/kernel.hpp"
#include "sph/simulation/simulation.hpp"

namespace {

struct MaxError {
  double w = 0.0, f = 0.0;          ///< over [0, r_c), relative to W(0) and |F(0)|
  double w_far = 0.0, f_far = 0.0;  ///< over [0.1 r_c, r_c)
};

template <class Exact>
MaxError table_error(const Exact& exact) {
  const sph::TabulatedKernel table(exact);
  const double rc = exact.support(), w0 = exact.W(0.0), f0 = std::abs(exact.dW_dr_over_r(0.0));
  MaxError e;
  constexpr int samples = 400'000;  // ~400 points per table interval in r^2 far out, more near 0
  for (int m = 0; m < samples; ++m) {
    const double r = rc * m / samples;
    const sph::TabulatedKernel::Values v = table.of_r2(r * r);
    const double ew = std::abs(v.w - exact.W(r)) / w0, ef = std::abs(v.f - exact.dW_dr_over_r(r)) / f0;
    e.w = std::max(e.w, ew);
    e.f = std::max(e.f, ef);
    if (r >= 0.1 * rc) {
      e.w_far = std::max(e.w_far, ew);
      e.f_far = std::max(e.f_far, ef);
    }
  }
  return e;
}

TEST(TabulatedKernel, QuinticErrorIsTheStatedOne) {
  // The bounds of tabulated.hpp and docs/config.md, for the paper's kernel at two cut-offs
  // (the error is relative, so it does not depend on r_c).
  for (double cutoff : {1.0, 0.4}) {
    const MaxError e = table_error(sph::QuinticKernel(cutoff));
    EXPECT_LT(e.w, 1e-5) << "cutoff " << cutoff;
    EXPECT_LT(e.f, 6e-5) << "cutoff " << cutoff;
    EXPECT_LT(e.w_far, 8e-6) << "cutoff " << cutoff;
    EXPECT_LT(e.f_far, 1.1e-5) << "cutoff " << cutoff;
    // Not trivially small either: this is an approximation, and the bound is tight.
    EXPECT_GT(e.w, 1e-7);
  }
}

TEST(TabulatedKernel, WhyOnlyTheQuinticIsTabulated) {
  // The cubic spline's and the Wendland kernel's F = (1/r) dW/dr are linear in r at r = 0,
  // i.e. go as sqrt(s) in s = r^2: linear interpolation in s is then only good to ~1e-2 |F(0)|
  // in the first intervals, against 6e-5 for the quintic (whose F has no odd power below r^3).
  // So the case loader refuses kernel.evaluation = "table" with them; this pins the reason.
  for (const MaxError e : {table_error(sph::CubicSplineKernel(1.0)), table_error(sph::WendlandC2Kernel(1.0))}) {
    EXPECT_GT(e.f, 5e-3);
    EXPECT_LT(e.w, 1e-4);
  }
}

TEST(TabulatedKernel, IsExactAtTheSamplesAndVanishesAtTheCutoff) {
  const sph::QuinticKernel exact(1.0);
  const sph::TabulatedKernel table(exact);
  const double ds = 1.0 / static_cast<double>(sph::TabulatedKernel::intervals);
  for (std::size_t k : {std::size_t{0}, std::size_t{1}, std::size_t{100}, std::size_t{1023}}) {
    const double s = static_cast<double>(k) * ds;
    EXPECT_NEAR(table.of_r2(s).w, exact.W(std::sqrt(s)), 1e-15 * exact.W(0.0)) << k;
  }
  // The self-contribution of eq. (4): the formula's, to the round-off of the 1/h^2 scaling.
  EXPECT_DOUBLE_EQ(table.W(0.0), exact.W(0.0));
  EXPECT_DOUBLE_EQ(table.dW_dr_over_r(0.0), exact.dW_dr_over_r(0.0));
  EXPECT_EQ(table.W(1.0), 0.0);
  EXPECT_EQ(table.W(1.5), 0.0);
  EXPECT_EQ(table.dW_dr(2.0), 0.0);
  // r^2 just below r_c^2 may round to the last sample: it must read the closing entry.
  EXPECT_NEAR(table.of_r2(std::nextafter(1.0, 0.0)).w, 0.0, 1e-12);
  EXPECT_EQ(table.h(), exact.h());
  EXPECT_EQ(table.support(), exact.support());
}

TEST(TabulatedKernel, KeepsTheNormalisationToItsError) {
  // Eq. (3), integral of W over the plane = 1, within the table's error (1e-5 W(0) times the
  // support's area pi r_c^2 W(0) ~ 1.5: a few 1e-5).
  const sph::TabulatedKernel table(sph::QuinticKernel(1.0));
  constexpr int n = 20000;
  const double dr = table.support() / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double r = k * dr, weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += weight * table.W(r) * 2.0 * std::numbers::pi * r;
  }
  EXPECT_NEAR(sum * dr / 3.0, 1.0, 3e-5);
}

TEST(TabulatedKernel, TheCaseKeyChoosesIt) {
  sph::CaseConfig c;
  EXPECT_EQ(c.kernel.evaluation, sph::KernelEvaluation::exact);  // default: the formula
  c = sph::load_case_string("[kernel]\nevaluation = \"table\"\n", "t.toml");
  EXPECT_EQ(c.kernel.evaluation, sph::KernelEvaluation::table);
  EXPECT_TRUE(std::holds_alternative<sph::TabulatedKernel>(make_kernel(c.kernel.type, 1.0, c.kernel.evaluation)));
  const auto refusal = [](const char* text) {
    return error_message::required<sph::InputError>([&] { (void)sph::load_case_string(text, "t.toml"); });
  };
  const std::string wendland = refusal("[kernel]\ntype = \"wendland_c2\"\nevaluation = \"table\"\n");
  EXPECT_NE(wendland.find("kernel.evaluation"), std::string::npos) << wendland;
  EXPECT_NE(wendland.find("quintic"), std::string::npos) << wendland;
  const std::string misspelt = refusal("[kernel]\nevaluation = \"tables\"\n");
  EXPECT_NE(misspelt.find("kernel.evaluation"), std::string::npos) << misspelt;
  EXPECT_NE(misspelt.find("did you mean \"table\""), std::string::npos) << misspelt;
}

TEST(TabulatedKernel, ARunStaysWithinTheTableErrorOfTheExactRun) {
  // The default case for 100 steps (t = 2, a rebuild among them), both evaluations: densities and
  // velocities agree to the table's relative error times the few steps' growth, far below
  // the discretisation's own error (delta ~ Ma^2 ~ 2.5e-2).
  sph::CaseConfig exact_case;
  sph::CaseConfig table_case = exact_case;
  table_case.kernel.evaluation = sph::KernelEvaluation::table;
  sph::Simulation exact(exact_case), table(table_case);
  for (int s = 0; s < 100; ++s) {
    exact.step();
    table.step();
  }
  const sph::Particles &a = exact.particles(), &b = table.particles();
  ASSERT_EQ(a.size(), b.size());
  // Matched by id: a rebuild decision near its threshold could fall on another step in the
  // two runs, and a rebuild re-sorts the particles.
  std::vector<std::size_t> index_in_b(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) index_in_b[static_cast<std::size_t>(b.id[i])] = i;
  double rho_error = 0.0, v_error = 0.0, v_scale = 0.0;
  for (std::size_t i = 0; i < a.n_fluid; ++i) {
    const std::size_t k = index_in_b[static_cast<std::size_t>(a.id[i])];
    rho_error = std::max(rho_error, std::abs(a.rho[i] - b.rho[k]) / a.rho[i]);
    v_error = std::max(v_error, std::hypot(a.vx[i] - b.vx[k], a.vy[i] - b.vy[k]));
    v_scale = std::max(v_scale, std::hypot(a.vx[i], a.vy[i]));
  }
  EXPECT_LT(rho_error, 1e-5);
  EXPECT_LT(v_error, 1e-4 * v_scale);
  EXPECT_GT(rho_error, 0.0);  // the table is in use
}

}  // namespace
