// Every kernel passes the same suite (STYLE 4): normalisation, the first moment of the
// gradient, compact support, and dW/dr against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sph/kernels/kernel.hpp"

namespace {

template <class K>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<sph::QuinticKernel, sph::CubicSplineKernel, sph::WendlandC2Kernel>;
TYPED_TEST_SUITE(KernelTest, Kernels);

/// Radial integral of f(r) 2 pi r dr over [0, R] by composite Simpson with n intervals.
template <class F>
double radial_integral(F f, double R, int n = 20000) {
  const double dr = R / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double r = k * dr, w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += w * f(r) * 2.0 * std::numbers::pi * r;
  }
  return sum * dr / 3.0;
}

TYPED_TEST(KernelTest, IsNormalised) {
  // Eq. (3): integral of W over the plane = 1. Simpson on 20000 intervals of a piecewise
  // polynomial is exact to ~1e-12; 1e-9 leaves room for the kinks at integer q.
  for (double cutoff : {1.0, 0.4}) {
    const TypeParam k(cutoff);
    EXPECT_NEAR(radial_integral([&](double r) { return k.W(r); }, k.support()), 1.0, 1e-9) << "cutoff " << cutoff;
  }
}

TYPED_TEST(KernelTest, GradientFirstMomentIsMinusOne) {
  // integral of x dW/dx dA = -1 (PySPH's kernel test): in polar form, integral of
  // r/2 dW/dr 2 pi r dr = -1 after the angular average of cos^2.
  const TypeParam k(1.0);
  EXPECT_NEAR(radial_integral([&](double r) { return 0.5 * r * k.dW_dr(r); }, k.support()), -1.0, 1e-9);
}

TYPED_TEST(KernelTest, VanishesAtAndBeyondSupport) {
  const TypeParam k(1.0);
  EXPECT_DOUBLE_EQ(k.W(k.support()), 0.0);
  EXPECT_DOUBLE_EQ(k.W(1.5 * k.support()), 0.0);
  EXPECT_DOUBLE_EQ(k.dW_dr(k.support()), 0.0);
  EXPECT_GT(k.W(0.0), k.W(0.1 * k.support()));
}

TYPED_TEST(KernelTest, DerivativeMatchesFiniteDifferences) {
  // Central differences with step 1e-6 are accurate to ~1e-10 relative for these smooth
  // pieces; 1e-6 (relative to max |dW/dr|) also covers points next to the kinks.
  const TypeParam k(1.0);
  const double eps = 1e-6, scale = std::abs(k.dW_dr(0.3 * k.support())) + 1.0;
  for (double q = 0.013; q < 1.0; q += 0.0371) {
    const double r = q * k.support();
    const double fd = (k.W(r + eps) - k.W(r - eps)) / (2 * eps);
    EXPECT_NEAR(k.dW_dr(r), fd, 1e-6 * scale) << "r = " << r;
    EXPECT_NEAR(k.dW_dr_over_r(r), k.dW_dr(r) / r, 1e-12 * scale / r);
  }
}

TYPED_TEST(KernelTest, GradientFactorIsFiniteAtZero) {
  // (1/r) dW/dr at r -> 0 must match its limit, since a pair at zero distance can occur.
  const TypeParam k(1.0);
  const double r = 1e-7;
  EXPECT_NEAR(k.dW_dr_over_r(0.0), k.dW_dr(r) / r, 1e-5 * std::abs(k.dW_dr_over_r(0.0)));
}

TEST(QuinticKernel, HasThePapersNormalisationAndSupport) {
  // SPEC 1: alpha = 7/(478 pi h^2), support 3h; with r_c = 1, h = 1/3.
  const sph::QuinticKernel k(1.0);
  EXPECT_DOUBLE_EQ(k.h(), 1.0 / 3.0);
  const double alpha = 7.0 / (478.0 * std::numbers::pi * k.h() * k.h());
  EXPECT_NEAR(k.W(0.0), alpha * (243.0 - 6.0 * 32.0 + 15.0), 1e-12);
}

TEST(KernelFactory, MakesTheNamedKernel) {
  EXPECT_TRUE(std::holds_alternative<sph::QuinticKernel>(sph::make_kernel(sph::KernelType::quintic, 1.0)));
  EXPECT_TRUE(std::holds_alternative<sph::CubicSplineKernel>(sph::make_kernel(sph::KernelType::cubic_spline, 1.0)));
  EXPECT_TRUE(std::holds_alternative<sph::WendlandC2Kernel>(sph::make_kernel(sph::KernelType::wendland_c2, 1.0)));
}

}  // namespace
