#include "motion/Contact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sph {

double dampingRatio(double e) {
    if (!(e > 0.0)) return 1.0;
    const double l = std::log(e);
    return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

ContactLaw::ContactLaw(const ContactConfig& c, double dt)
    : dt_(dt), k_((alpha / dt) * (alpha / dt)), c_(2.0 * dampingRatio(c.restitution) * alpha / dt),
      mu_(c.friction) {}

double ContactLaw::dashpotWeight(double delta, double vn) const {
    const double travel = std::abs(vn) * dt_; // how far the pair goes along n in a step
    if (!(delta < travel)) return 1.0;        // in contact all of the step, before and after
    return vn < 0.0 ? 1.0 + delta / travel : delta / travel;
}

double ContactLaw::normalAcceleration(double delta, double vn) const {
    return k_ * delta - dashpotWeight(delta, vn) * c_ * vn;
}

Vec3 ContactLaw::frictionAcceleration(double fn, const Vec3& vt) const {
    const double slip = vt.norm();
    if (!(slip > 0.0)) return Vec3::Zero();
    const double coulomb = mu_ * std::max(0.0, fn), viscous = slipTaken * slip / dt_;
    return -std::min(coulomb, viscous) / slip * vt;
}

Vec3 ContactLaw::pairAcceleration(double delta, const Vec3& n, const Vec3& v) const {
    const double vn = v.dot(n);
    const double fn = normalAcceleration(delta, vn);
    return fn * n + frictionAcceleration(fn, v - vn * n);
}

} // namespace sph
