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

/// K_ij (v_ij . x_ij) / (|x_ij|^2 + 0.01 h^2), Monaghan's artificial viscosity: only for
/// approaching pairs (v_ij . x_ij < 0).
struct ArtificialViscosity {
    double coeff; ///< alpha c0 h_s
    double eps2;  ///< 0.01 h^2
    double operator()(double vDotX, double r2, double rhoI, double rhoJ) const {
        // Computed for every pair, then selected: a division under a condition is not
        // vectorised.
        const double approaching = 2.0 * coeff * vDotX / ((rhoI + rhoJ) * (r2 + eps2));
        return vDotX < 0.0 ? approaching : 0.0;
    }
};

/// K_ij (v_ij . x_ij) / (|x_ij|^2 + 0.01 h^2), the seed's viscosity Laplacian (eq. 2.5).
struct LaplacianViscosity {
    double coeff; ///< 2 (d + 2) nu
    double eps2;  ///< 0.01 h^2
    double operator()(double vDotX, double r2, double /*rhoI*/, double rhoJ) const {
        return coeff / rhoJ * vDotX / (r2 + eps2);
    }
};

class ViscosityModel {
public:
    ViscosityModel(const ViscosityConfig& c, int dim, double nu, double c0, double supportRadius)
        : artificial_(c.model == "artificial"), artificialTerm_{c.alpha * c0 * 0.5 * supportRadius,
                                                                0.01 * supportRadius *
                                                                    supportRadius},
          laplacianTerm_{2.0 * (dim + 2) * nu, 0.01 * supportRadius * supportRadius} {}

    /// Call fn(term) with the chosen model's pair term (ArtificialViscosity or
    /// LaplacianViscosity), once per sweep, so that the pair loop is compiled for each.
    template <class Fn> decltype(auto) visit(Fn&& fn) const {
        return artificial_ ? fn(artificialTerm_) : fn(laplacianTerm_);
    }

    /// K_ij (v_ij . x_ij) / (|x_ij|^2 + 0.01 h^2): multiply by m_j grad W_ij.
    double pairFactor(double vDotX, double r2, double rhoI, double rhoJ) const {
        return visit([&](const auto& term) { return term(vDotX, r2, rhoI, rhoJ); });
    }

    /// The kinematic viscosity this model amounts to, for the viscous time-step bound:
    /// nu itself, or alpha c0 h_s / (2 (d + 2)) for the artificial one.
    double effectiveNu(int dim) const {
        return (artificial_ ? artificialTerm_.coeff : laplacianTerm_.coeff) / (2.0 * (dim + 2));
    }

    static const char* validModels() { return "artificial laplacian"; }

private:
    bool artificial_;
    ArtificialViscosity artificialTerm_;
    LaplacianViscosity laplacianTerm_;
};

} // namespace sph
