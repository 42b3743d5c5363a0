#include "physics/EquationOfState.hpp"

namespace sph {

EquationOfState::EquationOfState(const EquationOfStateConfig& c)
    : tait_(c.model == "tait"), rho0_(c.rho0), invRho0_(1.0 / c.rho0), stiffness_(c.stiffness),
      exponent_(tait_ ? c.exponent : 1.0), invExponent_(1.0 / exponent_),
      c0_(std::sqrt(c.stiffness * exponent_ / c.rho0)), clamp_(c.clampNegativePressure),
      wholeExponent_(exponent_ >= 1.0 && exponent_ <= 8.0 && exponent_ == std::floor(exponent_)
                         ? static_cast<int>(exponent_)
                         : 0) {}

double EquationOfState::stiffnessFor(const std::string& model, double rho0, double c0,
                                     double exponent) {
    return rho0 * c0 * c0 / (model == "tait" ? exponent : 1.0);
}

} // namespace sph
