#pragma once
// The two pair terms of the momentum equation, eq. (5), as pure functions of one pair.
// Both share F_ij = (1/r_ij) dW_ij/dr: grad_i W_ij = x_ij F_ij, with x_ij = x_i - x_j.

namespace sph {

/// Symmetric pressure term of eq. (5): its contribution to dv_i/dt is
/// pressure_pair_coefficient(...) * F_ij * x_ij, i.e. -m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij.
inline double pressure_pair_coefficient(double m_j, double p_i, double rho_i, double p_j, double rho_j) {
  return -m_j * (p_i / (rho_i * rho_i) + p_j / (rho_j * rho_j));
}

/// Morris et al. (1997) viscous term of eq. (5): its contribution to dv_i/dt is
/// morris_viscous_coefficient(...) * v_ij, i.e. m_j (mu_i + mu_j) v_ij / (rho_i rho_j) F_ij.
/// F_ij < 0, so the term pulls v_i towards v_j.
inline double morris_viscous_coefficient(double m_j, double mu_i, double mu_j, double rho_i, double rho_j,
                                         double F_ij) {
  return m_j * (mu_i + mu_j) / (rho_i * rho_j) * F_ij;
}

}  // namespace sph
