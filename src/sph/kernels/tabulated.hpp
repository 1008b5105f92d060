#pragma once
// A kernel tabulated in s = r^2 (kernel.evaluation = "table", docs/config.md): W and
// F = (1/r) dW/dr interpolated linearly between samples at s_k = k r_c^2 / N, so that a pair
// inside the cut-off costs an index, four table loads and two multiply-adds: no square root,
// no division, none of the quintic's brackets and powers (docs/performance.md).
//
// Error (N = 1024 intervals, the quintic; tests/unit/test_tabulated_kernel.cpp measures it):
// W within 1e-5 W(0) and F within 6e-5 |F(0)| over [0, r_c), F's largest near r = 0 where the
// s grid is coarsest in r (the first interval spans r < 0.031 r_c); for r >= 0.1 r_c, W within
// 8e-6 W(0) and F within 1.1e-5 |F(0)|. The interpolant is continuous and closes at W = F = 0
// at the cut-off. Only the quintic: the cubic spline's and Wendland's F are linear in r at 0,
// i.e. go as sqrt(s), and linear interpolation in s leaves ~1e-2 |F(0)| there (the case loader
// refuses them). Not bit-compatible with the exact kernel: an option for speed, off by default.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sph {

class TabulatedKernel {
 public:
  static constexpr const char* name = "table";
  static constexpr std::size_t intervals = 1024;

  /// The table of `exact`'s kind of kernel (W, dW_dr_over_r, h, support, support_in_h), scaled
  /// to its h: W(r) = W_1(r/h) / h^2 and F(r) = F_1(r/h) / h^4 for h = 1's W_1, F_1.
  template <class Exact>
  explicit TabulatedKernel(const Exact& exact)
      : h_(exact.h()),
        support_(exact.support()),
        inv_ds_(static_cast<double>(intervals) / (support_ * support_)),
        w_scale_(1.0 / (h_ * h_)),
        f_scale_(1.0 / (h_ * h_ * h_ * h_)),
        table_(unit_table<Exact>()) {}

  [[nodiscard]] double h() const { return h_; }
  [[nodiscard]] double support() const { return support_; }

  /// W and (1/r) dW/dr at r^2 = r2, for 0 <= r2 < r_c^2: what the pair loops call.
  struct Values {
    double w, f;
  };
  [[gnu::always_inline]] [[nodiscard]] Values of_r2(double r2) const {
    // Clamped before the conversion, so that any r2 gives a valid entry (r2 >= r_c^2: the
    // closing entry, W = F = 0 up to round-off).
    const double s = std::min(r2 * inv_ds_, static_cast<double>(intervals));
    const int k = static_cast<int>(s);
    const double t = s - static_cast<double>(k);
    // The four values of one entry, loaded through a pointer to it: scalar loads from one
    // 32-byte block. (Written as table_[4k + i], GCC 12 vectorises the loops around this with
    // four gathers per lane, measured slower: docs/performance.md.)
    const double* e = table_ + 4 * k;
    return {w_scale_ * (e[0] + t * e[1]), f_scale_ * (e[2] + t * e[3])};
  }

  // The common kernel interface (kernel.hpp), through r^2; 0 beyond the support.
  [[nodiscard]] double W(double r) const { return r < support_ ? of_r2(r * r).w : 0.0; }
  [[nodiscard]] double dW_dr(double r) const { return r < support_ ? r * of_r2(r * r).f : 0.0; }
  [[nodiscard]] double dW_dr_over_r(double r) const { return r < support_ ? of_r2(r * r).f : 0.0; }

 private:
  /// One table per kind of kernel, at h = 1, built on first use and never freed, so that the
  /// kernel itself is a few numbers and a pointer: the loops copy it by value, and a copy that
  /// owned the table (or counted references to it) would cost per call and, being in memory,
  /// keep the compiler from vectorising the loops (the table could alias what they store).
  /// Per interval k: W_k, W_{k+1} - W_k, F_k, F_{k+1} - F_k side by side, so that the four
  /// loads of one pair fall in one 32-byte block; a last entry (slope 0) for s = N exactly,
  /// which r^2 < r_c^2 can round to.
  template <class Exact>
  static const double* unit_table() {
    static const std::vector<double> table = [] {
      const Exact unit(Exact::support_in_h);  // h = 1
      const double ds = unit.support() * unit.support() / static_cast<double>(intervals);
      std::vector<double> w(intervals + 1), f(intervals + 1), t(4 * (intervals + 1), 0.0);
      for (std::size_t k = 0; k <= intervals; ++k) {
        const double r = k == intervals ? unit.support() : std::sqrt(static_cast<double>(k) * ds);
        w[k] = unit.W(r);
        f[k] = unit.dW_dr_over_r(r);
      }
      for (std::size_t k = 0; k <= intervals; ++k) {
        t[4 * k + 0] = w[k];
        t[4 * k + 1] = k < intervals ? w[k + 1] - w[k] : 0.0;
        t[4 * k + 2] = f[k];
        t[4 * k + 3] = k < intervals ? f[k + 1] - f[k] : 0.0;
      }
      return t;
    }();
    return table.data();
  }

  double h_, support_, inv_ds_, w_scale_, f_scale_;
  const double* table_;
};

}  // namespace sph
