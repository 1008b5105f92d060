#pragma once
// The pair terms of the continuity-free WCSPH of the paper as pure scalar functions of one
// pair: eq. (4) summation density, eq. (5) pressure and Morris viscous terms. Every loop calls
// these (the vectorised pair loops and the readable PairTerms of the observers alike,
// simulation/pair_terms.hpp): a formula exists once. All share F_ij = (1/r_ij) dW_ij/dr:
// grad_i W_ij = x_ij F_ij, with x_ij = x_i - x_j. Always inlined, so that the loops calling
// them inside `#pragma omp simd` vectorise.

namespace sph {

/// Eq. (4): rho_i = m sum_j W_ij (the particle itself included in the sum).
[[gnu::always_inline]] inline double summation_density(double m, double sum_w) { return m * sum_w; }

/// P/rho^2, what the pressure term of eq. (5) gathers per particle.
[[gnu::always_inline]] inline double pressure_over_rho2(double P, double rho) { return P / (rho * rho); }

/// Symmetric pressure term of eq. (5), as the factor of x_ij in dv_i/dt:
/// -m_j (P_i/rho_i^2 + P_j/rho_j^2) F_ij, from the particles' P/rho^2.
[[gnu::always_inline]] inline double pressure_pair_term(double m_j, double p_over_rho2_i, double p_over_rho2_j,
                                                        double F_ij) {
  return -m_j * (p_over_rho2_i + p_over_rho2_j) * F_ij;
}

/// Morris et al. (1997) viscous term of eq. (5), as the factor of v_ij in dv_i/dt:
/// m_j (mu_i + mu_j) v_ij / (rho_i rho_j) F_ij, with the owner's m (mu_i + mu_j) / rho_i taken
/// once per owner and 1/rho_j gathered. F_ij < 0, so the term pulls v_i towards v_j.
[[gnu::always_inline]] inline double morris_viscous_term(double two_mu_m_over_rho_i, double inv_rho_j, double F_ij) {
  return two_mu_m_over_rho_i * inv_rho_j * F_ij;
}

/// The same two terms from rho and P, as the paper writes them (tests, documentation).
inline double pressure_pair_coefficient(double m_j, double p_i, double rho_i, double p_j, double rho_j) {
  return -m_j * (pressure_over_rho2(p_i, rho_i) + pressure_over_rho2(p_j, rho_j));
}
inline double morris_viscous_coefficient(double m_j, double mu_i, double mu_j, double rho_i, double rho_j,
                                         double F_ij) {
  return m_j * (mu_i + mu_j) / (rho_i * rho_j) * F_ij;
}

}  // namespace sph
