#pragma once
// The periodic direction y (the flow direction) of length H: minimum-image separations and
// wrapping of positions into [0, H).
#include <cmath>

namespace sph {

struct PeriodicY {
  double length;

  /// Minimum image of a separation dy (|result| <= H/2). Written without division so the
  /// pair loops stay cheap: separations are always within one period of each other.
  [[nodiscard]] double minimum_image(double dy) const {
    if (dy > 0.5 * length) return dy - length;
    if (dy < -0.5 * length) return dy + length;
    return dy;
  }

  /// Wraps a position into [0, H); valid for any finite y.
  [[nodiscard]] double wrap(double y) const {
    double w = std::fmod(y, length);
    if (w < 0.0) w += length;
    if (w >= length) w = 0.0;  // fmod of a tiny negative number can round up to H
    return w;
  }
};

}  // namespace sph
