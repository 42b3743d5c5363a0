#pragma once
// Equations of state p(rho) of weakly compressible SPH, and their inverse rho(p), which the
// ghost-wall boundary uses to give a wall particle the density of its extrapolated pressure.

#include <cmath>
#include <string>

namespace sph {

class Dictionary;

struct EquationOfStateConfig {
    std::string model = "tait"; ///< tait | linear
    double rho0 = 1000.0;       ///< rest density [kg/m^3]
    double stiffness = 0.0;     ///< k1 = B [Pa]
    double c0 = 0.0;            ///< the speed of sound as the case gave it; 0: from k1
    double exponent = 7.0;      ///< k2 = gamma (tait only)
    bool clampNegativePressure = true;
};

/// constant/physicalProperties.yaml's `equationOfState` block, for water of rest density rho0:
/// `model`, c0 or stiffness, the chosen model's own coefficients (tait: exponent), and
/// `clampNegativePressure`, whose default is the density model's (clampByDefault): on with
/// summation, whose free surface has too low a density and would pull (the seed's clamp); off
/// with continuity, whose surface keeps rho0: there the clamp makes a splash that thinned
/// come back denser than it left (measured in docs/validation.md).
EquationOfStateConfig readEquationOfState(Dictionary& eos, double rho0, bool clampByDefault = true);

class EquationOfState {
public:
    explicit EquationOfState(const EquationOfStateConfig& c);

    /// tait (seed eq. 2.6): p = k1 ((rho/rho0)^k2 - 1); linear: p = k1 (rho/rho0 - 1);
    /// both clamped at p >= 0 unless clampNegativePressure is off.
    double pressure(double rho) const {
        const double ratio = rho * invRho0_;
        return clampPressure(stiffness_ * (power(ratio) - 1.0));
    }
    /// The seed's clamp p = max(0, p), when it is on.
    double clampPressure(double p) const { return clamp_ && p < 0.0 ? 0.0 : p; }
    /// The inverse: rho = rho0 (p/k1 + 1)^(1/k2) (tait), rho0 (p/k1 + 1) (linear).
    double density(double p) const {
        const double base = p / stiffness_ + 1.0;
        return rho0_ * (tait_ ? std::pow(base, invExponent_) : base);
    }
    /// Speed of sound at rest, c0 = sqrt(dp/drho) = sqrt(k1 k2 / rho0): the case's c0 itself
    /// when it gave c0 (k1 is then derived from it, and c0 never computed back).
    double soundSpeed() const { return c0_; }
    /// The least density a particle integrates to: rho0 with the clamp, 0 without. Under the
    /// clamp a density below rho0 holds no pressure, only a delay: a splash thins by continuity
    /// (measured: 260 kg/m^3 in the damBreak tutorial's jet) and must be compressed back to rho0
    /// before it pushes on what it hits, and it went through the wall meanwhile. The floor
    /// has its own cost: what a splash loses in expanding is not given back, so it comes back
    /// denser than it left (a ratchet; why continuity's default is no clamp).
    double densityFloor() const { return clamp_ ? rho0_ : 0.0; }
    double rho0() const { return rho0_; }

    /// k1 that gives a speed of sound c0: k1 = rho0 c0^2 / k2 (k2 = 1 for linear).
    static double stiffnessFor(const std::string& model, double rho0, double c0, double exponent);

private:
    /// (rho/rho0)^k2: by repeated multiplication for a whole exponent up to 8 (Tait's 7), which
    /// is several times faster than std::pow and vectorises; std::pow otherwise.
    double power(double ratio) const {
        if (wholeExponent_ == 0) return std::pow(ratio, exponent_);
        double result = ratio;
        for (int k = 1; k < wholeExponent_; ++k) result *= ratio;
        return result;
    }

    bool tait_;
    double rho0_, invRho0_, stiffness_, exponent_, invExponent_, c0_;
    bool clamp_;
    int wholeExponent_; // k2 when it is a whole number from 1 to 8, else 0
};

} // namespace sph
