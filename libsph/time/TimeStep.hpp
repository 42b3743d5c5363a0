#pragma once
// The stable time step of explicit WCSPH (Adami et al. 2012; Monaghan 1992), with h_s the
// smoothing length (half the cubic spline's or Wendland's support radius):
//   dt <= min( maxCo h_s / (c0 + |v|max),  0.25 sqrt(h_s / |a|max),  0.125 h_s^2 / nu )
// The Courant number reported in the log is Co = dt (c0 + |v|max) / h_s.

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

struct TimeStepBounds {
    double courant; ///< acoustic CFL bound
    double force;   ///< body-force bound
    double viscous; ///< viscous diffusion bound
    double min() const { return std::min({courant, force, viscous}); }
};

inline TimeStepBounds timeStepBounds(double maxCo, double smoothingLength, double c0, double vMax,
                                     double aMax, double nu) {
    const double inf = std::numeric_limits<double>::infinity();
    return {maxCo * smoothingLength / (c0 + vMax),
            aMax > 0.0 ? 0.25 * std::sqrt(smoothingLength / aMax) : inf,
            nu > 0.0 ? 0.125 * smoothingLength * smoothingLength / nu : inf};
}

/// The acoustic Courant number, the one the time step is bounded by: dt (c0 + |v|max) / h_s.
inline double acousticCourantNumber(double dt, double smoothingLength, double c0, double vMax) {
    return dt * (c0 + vMax) / smoothingLength;
}

/// The flow Courant number, OpenFOAM's: dt |v|max / h_s.
inline double flowCourantNumber(double dt, double smoothingLength, double vMax) {
    return dt * vMax / smoothingLength;
}

} // namespace sph
