#pragma once
// Viscous terms. Both models share the seed's pair expression (eq. 2.5)
//   a_i += sum_j m_j K_ij (v_ij . x_ij) / (|x_ij|^2 + 0.01 h^2) grad W_ij
// and differ in K_ij:
//   laplacian  (seed eq. 2.5, physical):  K_ij = 2 (d + 2) nu / rho_j
//   artificial (Monaghan 1992):           K_ij = alpha c0 h_s / rho_ij, only for approaching pairs
// with h_s the smoothing length (half the support radius) and rho_ij = (rho_i + rho_j) / 2.

#include <string>

namespace sph {

struct ViscosityConfig {
    std::string model = "artificial"; ///< artificial | laplacian
    double alpha = 0.02;              ///< artificial viscosity coefficient
};

class ViscosityModel {
public:
    ViscosityModel(const ViscosityConfig& c, int dim, double nu, double c0, double supportRadius)
        : artificial_(c.model == "artificial"), laplacianCoeff_(2.0 * (dim + 2) * nu),
          artificialCoeff_(c.alpha * c0 * 0.5 * supportRadius),
          eps2_(0.01 * supportRadius * supportRadius) {}

    /// K_ij (v_ij . x_ij) / (|x_ij|^2 + 0.01 h^2): multiply by m_j grad W_ij.
    double pairFactor(double vDotX, double r2, double rhoI, double rhoJ) const {
        if (artificial_) {
            if (vDotX >= 0.0) return 0.0;
            return artificialCoeff_ * 2.0 / (rhoI + rhoJ) * vDotX / (r2 + eps2_);
        }
        return laplacianCoeff_ / rhoJ * vDotX / (r2 + eps2_);
    }

    /// The kinematic viscosity this model amounts to, for the viscous time-step bound:
    /// nu itself, or alpha c0 h_s / (2 (d + 2)) for the artificial one.
    double effectiveNu(int dim) const {
        return artificial_ ? artificialCoeff_ / (2.0 * (dim + 2))
                           : laplacianCoeff_ / (2.0 * (dim + 2));
    }

    static const char* validModels() { return "artificial laplacian"; }

private:
    bool artificial_;
    double laplacianCoeff_, artificialCoeff_, eps2_;
};

} // namespace sph
