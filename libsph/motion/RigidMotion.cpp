#include "motion/RigidMotion.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace sph {

RigidMotion::RigidMotion(const RigidMotionConfig& config) : c_(config) {
    c_.axis.normalize();
}

namespace {
/// The half-cosine ramp r(t) = (1 - cos(pi t / T)) / 2 on [0, T], 1 after, and its rates.
struct Ramp {
    double r = 1.0, dr = 0.0, ddr = 0.0;
};
Ramp halfCosineRamp(double t, double T) {
    if (!(T > 0.0) || t >= T) return {};
    if (t <= 0.0) return {0.0, 0.0, 0.0};
    const double k = std::numbers::pi / T;
    return {0.5 * (1.0 - std::cos(k * t)), 0.5 * k * std::sin(k * t),
            0.5 * k * k * std::cos(k * t)};
}
} // namespace

RigidPose RigidMotion::pose(double t) const {
    RigidPose p = unrampedPose(t);
    // (r f)' = r' f + r f',  (r f)'' = r'' f + 2 r' f' + r f''
    const Ramp g = halfCosineRamp(t, c_.rampTime);
    p.acceleration = g.ddr * p.displacement + 2.0 * g.dr * p.velocity + g.r * p.acceleration;
    p.velocity = g.dr * p.displacement + g.r * p.velocity;
    p.displacement *= g.r;
    p.angularAcceleration =
        g.ddr * p.angle + 2.0 * g.dr * p.angularVelocity + g.r * p.angularAcceleration;
    p.angularVelocity = g.dr * p.angle + g.r * p.angularVelocity;
    p.angle *= g.r;
    return p;
}

RigidPose RigidMotion::unrampedPose(double t) const {
    RigidPose p;
    if (c_.translation) {
        const SinusoidalTranslation& s = *c_.translation;
        const double arg = s.omega * t + s.phase;
        p.displacement += s.amplitude * std::sin(arg);
        p.velocity += s.amplitude * s.omega * std::cos(arg);
        p.acceleration -= s.amplitude * s.omega * s.omega * std::sin(arg);
    }
    if (c_.rotation) {
        const SinusoidalRotation& s = *c_.rotation;
        const double arg = s.omega * t + s.phase;
        p.angle += s.amplitude * std::sin(arg);
        p.angularVelocity += s.amplitude * s.omega * std::cos(arg);
        p.angularAcceleration -= s.amplitude * s.omega * s.omega * std::sin(arg);
    }
    if (c_.table && !c_.table->time.empty()) {
        const MotionTable& tab = *c_.table;
        const std::size_t n = tab.time.size();
        if (n == 1 || t <= tab.time.front()) {
            p.displacement += tab.displacement.front();
            p.angle += tab.angle.front();
        } else if (t >= tab.time.back()) {
            p.displacement += tab.displacement.back();
            p.angle += tab.angle.back();
        } else {
            const std::size_t k =
                std::upper_bound(tab.time.begin(), tab.time.end(), t) - tab.time.begin();
            const double dt = tab.time[k] - tab.time[k - 1];
            const double w = (t - tab.time[k - 1]) / dt;
            p.displacement += (1.0 - w) * tab.displacement[k - 1] + w * tab.displacement[k];
            p.velocity += (tab.displacement[k] - tab.displacement[k - 1]) / dt;
            p.angle += (1.0 - w) * tab.angle[k - 1] + w * tab.angle[k];
            p.angularVelocity += (tab.angle[k] - tab.angle[k - 1]) / dt;
        }
    }
    return p;
}

Vec3 RigidMotion::rotate(const RigidPose& pose, const Vec3& direction) const {
    return Eigen::AngleAxisd(pose.angle, c_.axis) * direction;
}

void RigidMotion::move(const RigidPose& pose, const Vec3& x0, Vec3& x, Vec3& v, Vec3& a) const {
    const Vec3 r = rotate(pose, x0 - c_.origin);
    const Vec3 w = pose.angularVelocity * c_.axis;
    const Vec3 dw = pose.angularAcceleration * c_.axis;
    x = c_.origin + pose.displacement + r;
    v = pose.velocity + w.cross(r);
    a = pose.acceleration + dw.cross(r) + w.cross(w.cross(r));
}

} // namespace sph
