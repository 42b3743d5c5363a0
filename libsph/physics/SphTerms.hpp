#pragma once
// The pair terms of the WCSPH equations, one function each, as written in the seed report
// (shared/seed) with x_ij = x_i - x_j, v_ij = v_i - v_j and grad_i W_ij = F(r_ij) x_ij.
// Each returns the factor that multiplies x_ij (a vector term; v_ij for Morris's viscosity) or
// the scalar contribution, in the precision of its arguments (the sweeps' pair arithmetic is
// single precision, PairFields.hpp; function objects use double).

namespace sph {

/// eq. 2.3, density summation: rho_i = sum_j m_j W_ij (the particle's own m_i W(0) included).
template <class T> inline T densityTerm(T mj, T Wij) {
    return mj * Wij;
}

/// Continuity: d rho_i/dt = sum_j m_j (v_ij . x_ij) F_ij, with grad_i W_ij = F_ij x_ij.
template <class T> inline T continuityTerm(T mj, T vDotX, T Fij) {
    return mj * vDotX * Fij;
}

/// Density diffusion (delta-SPH): D_i = sum_j coeff psi_ij F_ij |x_ij|^2 / (|x_ij|^2 + eps2)
/// V_j, with coeff = 2 delta h_s c0, psi_ij the density difference (DensityModel.hpp) and
/// V_j = m_j / rho_j.
template <class T> inline T diffusionTerm(T coeff, T psi, T Fij, T r2, T eps2, T Vj) {
    return coeff * psi * Fij * r2 / (r2 + eps2) * Vj;
}

/// eq. 2.7, pressure acceleration: a_i = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W_ij.
template <class T> inline T pressureTerm(T mj, T pOverRho2I, T pOverRho2J, T Fij) {
    return -mj * (pOverRho2I + pOverRho2J) * Fij;
}

/// Viscous acceleration: a_i = sum_j m_j F_ij (X_ij x_ij + V_ij v_ij), `viscousFactor` being the
/// viscosity model's X_ij (the seed's eq. 2.5: K_ij (v_ij . x_ij)/(|x_ij|^2 + 0.01 h^2)) or V_ij
/// (Morris et al. 1997), see Viscosity.hpp; the factor multiplies x_ij or v_ij.
template <class T> inline T viscousTerm(T mj, T viscousFactor, T Fij) {
    return mj * viscousFactor * Fij;
}

/// Particle shifting: div r_i = -sum_j V_j x_ij . grad_i W_ij (d inside the fluid).
template <class T> inline T positionDivergenceTerm(T Vj, T Fij, T r2) {
    return -Vj * Fij * r2;
}

/// Particle shifting: grad C_i = sum_j V_j (1 + R (W_ij/W(dp))^n) grad_i W_ij with R = 0.2 and
/// n = 4 (Lind et al. 2012), the factor of x_ij.
template <class T> inline T concentrationGradientTerm(T Vj, T Fij, T WijOverWdp) {
    const T w2 = WijOverWdp * WijOverWdp;
    return Vj * (T(1) + T(0.2) * w2 * w2) * Fij;
}

} // namespace sph
