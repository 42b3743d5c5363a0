#pragma once
// The stable time step of explicit WCSPH (Adami et al. 2012; Monaghan 1992), with h_s the
// smoothing length (half the cubic spline's or Wendland's support radius):
//   dt <= min( maxCo h_s / (c0 + |v|max),  0.25 sqrt(h_s / |a|max),  0.125 h_s^2 / nu )
// The log reports the acoustic Courant number dt (c0 + |v|max) / h_s beside the flow's
// dt |v|max / h_s. nextDeltaT is the step the solver takes: the one choice of it, which the
// time loop, the tests and the benchmark all call.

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

/// controlDict's time-step settings.
struct StepControl {
    bool adjustTimeStep = true;
    double deltaT = 0.0;    ///< the fixed step, or the first one when adjusted [s]
    double maxDeltaT = 1.0; ///< [s]
};

/// The next step from `time`: with adjustTimeStep the stable step, at most maxDeltaT and
/// 1.2 times the previous step (as OpenFOAM grows it), else deltaT; shortened into equal steps
/// that land on `landOn` (the next write time with writeControl adjustableRunTime; infinity
/// for none), and never past `endTime`.
inline double nextDeltaT(const StepControl& c, double stable, double previous, double time,
                         double landOn, double endTime) {
    double dt = c.adjustTimeStep ? std::min({stable, c.maxDeltaT, 1.2 * previous}) : c.deltaT;
    if (std::isfinite(landOn)) {
        const double remaining = landOn - time;
        const double steps = std::ceil(remaining / dt - 1e-9);
        if (steps >= 1.0) dt = remaining / steps;
    }
    return std::min(dt, endTime - time);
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
