#pragma once
// The analytical start-up solution of plane Poiseuille flow driven by a body force g along y
// between resting walls at x = 0 and x = L, from rest (Morris, Fox & Zhu 1997, section 4.2):
//   v(x, t) = g x (L - x) / (2 nu)
//             - sum_{n odd} 4 g L^2 / (nu pi^3 n^3) sin(n pi x / L) exp(-n^2 pi^2 nu t / L^2),
// the sine series of the steady parabola subtracted with each mode's viscous decay. g is
// applied at once (t = 0); the steady centreline velocity is g L^2 / (8 nu).
namespace sph {

/// v_y(x, t); t <= 0 gives 0 (rest). Modes are summed until the next one's bound is below
/// 1e-13 of the centreline velocity (at most 20000). Throws InputError unless L > 0, nu > 0,
/// g finite and 0 <= x <= L.
double poiseuille_series_velocity(double x, double t, double L, double nu, double g);

/// The steady profile g x (L - x) / (2 nu).
double poiseuille_steady_velocity(double x, double L, double nu, double g);

}  // namespace sph
