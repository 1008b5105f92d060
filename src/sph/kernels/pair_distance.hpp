#pragma once
// r and 1/r of a pair from r^2, for the pair loops. The kernels need r (their brackets are
// polynomials in q = r/h) and (1/r) dW/dr; an IEEE square root and division per pair would
// occupy the FP divider for ~5 cycles per pair, which alone cost more than the rest of a pair
// loop. Here 1/r starts from a single-precision estimate (a short divider trip) and two Newton
// steps in double, y <- y (3 - r^2 y^2)/2, bring it to double precision: the relative error
// goes 1e-7 -> 1e-14 -> below the rounding of the last step, so r and 1/r are within a few ulp
// of sqrt(r^2) and 1/sqrt(r^2) (tests/unit/test_kernels.cpp). The operations are fixed, so the
// result is as reproducible as an IEEE square root.
//
// Valid for 1e-30 < r^2 < 1e30 (the float estimate must neither underflow nor overflow); below,
// r = 0 and 1/r = 0 are returned and the caller takes the r -> 0 limit.
#include <cmath>

namespace sph {

struct PairDistance {
  double r, inv_r;
};

inline PairDistance pair_distance(double r2) {
  const bool tiny = !(r2 > 1e-30);
  const double safe = tiny ? 1.0 : r2;
  const float estimate = 1.0f / std::sqrt(static_cast<float>(safe));
  double y = static_cast<double>(estimate);
  const double half = 0.5 * safe;
  y = y * (1.5 - half * y * y);
  y = y * (1.5 - half * y * y);
  return tiny ? PairDistance{0.0, 0.0} : PairDistance{safe * y, y};
}

}  // namespace sph
