#pragma once
// The simulation box: which directions are periodic (none, x, y or both), with minimum-image
// separations and wrapping of positions into [0, L). A run chooses its periodicity once (as it
// chooses its kernel): `Box` is the runtime description a scene hands the solver, `BoxOf<PX,
// PY>` the typed value the pair loops are instantiated with, so that a direction that does not
// wrap costs nothing in them (AnyBox / std::visit, like AnyKernel).
#include <cmath>
#include <cstdint>
#include <string_view>
#include <variant>

namespace sph {

enum class Periodicity : std::uint8_t { none, x, y, xy };

/// Minimum image of a separation d along a direction of period `length` (|result| <= length/2).
/// Written without division so the pair loops stay cheap: separations are always within one
/// period of each other (the box is at least two search radii long in a periodic direction).
[[gnu::always_inline]] inline double periodic_minimum_image(double d, double length) {
  if (d > 0.5 * length) return d - length;
  if (d < -0.5 * length) return d + length;
  return d;
}

/// Wraps a position into [0, length); valid for any finite value.
inline double periodic_wrap(double v, double length) {
  // Nearly every call in a step: a particle still inside the period. fmod would return v itself
  // (it is exact), so skipping it changes no bit and saves its call (docs/performance.md).
  if (v >= 0.0 && v < length) return v;
  double w = std::fmod(v, length);
  if (w < 0.0) w += length;
  if (w >= length) w = 0.0;  // fmod of a tiny negative number can round up to length
  return w;
}

/// The typed box of the pair loops: a direction that is not periodic is the identity.
template <bool PeriodicX, bool PeriodicY>
struct BoxOf {
  double lx = 0.0, ly = 0.0;  ///< periods (unused in a direction that does not wrap)
  static constexpr bool periodic_x = PeriodicX, periodic_y = PeriodicY;

  [[nodiscard]] [[gnu::always_inline]] double minimum_image_x(double dx) const {
    if constexpr (PeriodicX) return periodic_minimum_image(dx, lx);
    else return dx;
  }
  [[nodiscard]] [[gnu::always_inline]] double minimum_image_y(double dy) const {
    if constexpr (PeriodicY) return periodic_minimum_image(dy, ly);
    else return dy;
  }
  [[nodiscard]] double wrap_x(double x) const {
    if constexpr (PeriodicX) return periodic_wrap(x, lx);
    else return x;
  }
  [[nodiscard]] double wrap_y(double y) const {
    if constexpr (PeriodicY) return periodic_wrap(y, ly);
    else return y;
  }
};

using AnyBox = std::variant<BoxOf<false, false>, BoxOf<true, false>, BoxOf<false, true>, BoxOf<true, true>>;

/// The runtime description: periodicity and the periods (0 in a direction that does not wrap).
struct Box {
  Periodicity periodicity = Periodicity::none;
  double lx = 0.0, ly = 0.0;

  static Box open() { return {Periodicity::none, 0.0, 0.0}; }
  static Box periodic_in_x(double lx) { return {Periodicity::x, lx, 0.0}; }
  static Box periodic_in_y(double ly) { return {Periodicity::y, 0.0, ly}; }
  static Box periodic_in_xy(double lx, double ly) { return {Periodicity::xy, lx, ly}; }

  [[nodiscard]] bool periodic_x() const { return periodicity == Periodicity::x || periodicity == Periodicity::xy; }
  [[nodiscard]] bool periodic_y() const { return periodicity == Periodicity::y || periodicity == Periodicity::xy; }
  [[nodiscard]] double minimum_image_x(double dx) const { return periodic_x() ? periodic_minimum_image(dx, lx) : dx; }
  [[nodiscard]] double minimum_image_y(double dy) const { return periodic_y() ? periodic_minimum_image(dy, ly) : dy; }
  [[nodiscard]] double wrap_x(double x) const { return periodic_x() ? periodic_wrap(x, lx) : x; }
  [[nodiscard]] double wrap_y(double y) const { return periodic_y() ? periodic_wrap(y, ly) : y; }

  /// The typed value for the loops.
  [[nodiscard]] AnyBox typed() const {
    switch (periodicity) {
      case Periodicity::none: return BoxOf<false, false>{lx, ly};
      case Periodicity::x: return BoxOf<true, false>{lx, ly};
      case Periodicity::y: return BoxOf<false, true>{lx, ly};
      case Periodicity::xy: return BoxOf<true, true>{lx, ly};
    }
    return BoxOf<false, false>{lx, ly};
  }
  friend bool operator==(const Box&, const Box&) = default;
};

inline std::string_view periodicity_name(Periodicity p) {
  switch (p) {
    case Periodicity::none: return "none";
    case Periodicity::x: return "x";
    case Periodicity::y: return "y";
    case Periodicity::xy: return "xy";
  }
  return "?";
}

}  // namespace sph
