#include "motion/RigidMotion.hpp"

#include "core/Error.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace sph {

namespace {
/// The second derivatives M_k of the natural cubic spline through (t_k, y_k): M_0 = M_n = 0 and
/// h_{k-1} M_{k-1} + 2 (h_{k-1} + h_k) M_k + h_k M_{k+1} = 6 (slope_k - slope_{k-1}) inside,
/// solved by the tridiagonal (Thomas) algorithm.
template <class Y>
std::vector<Y> naturalSplineD2(const std::vector<double>& t, const std::vector<Y>& y) {
    const std::size_t n = t.size();
    std::vector<Y> m(n, y[0] * 0.0);
    if (n < 3) return m;
    std::vector<double> diag(n, 1.0), upper(n, 0.0);
    std::vector<Y> rhs(n, y[0] * 0.0);
    for (std::size_t k = 1; k + 1 < n; ++k) {
        const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
        const double lower = h0;
        diag[k] = 2.0 * (h0 + h1) - lower * upper[k - 1];
        upper[k] = h1 / diag[k];
        rhs[k] = (6.0 * ((y[k + 1] - y[k]) / h1 - (y[k] - y[k - 1]) / h0) - lower * rhs[k - 1]) /
                 diag[k];
    }
    for (std::size_t k = n - 2; k >= 1; --k) m[k] = rhs[k] - upper[k] * m[k + 1];
    return m;
}
} // namespace

RigidMotion::RigidMotion(const RigidMotionConfig& config) : c_(config) {
    c_.axis.normalize();
    if (c_.sda && c_.sda->lamda > 1.0) { // ship to model, by Froude scaling (OpenFOAM's)
        SdaMotion& m = *c_.sda;
        const double sqrtLamda = std::sqrt(m.lamda);
        m.heaveA /= m.lamda;
        m.swayA /= m.lamda;
        m.Tp /= sqrtLamda;
        m.Tpn /= sqrtLamda;
        m.dTi /= sqrtLamda;
        m.dTp /= sqrtLamda;
    }
    if (c_.table && c_.table->interpolation == MotionTable::Interpolation::cubicSpline &&
        !c_.table->time.empty()) {
        tableD2_ = naturalSplineD2(c_.table->time, c_.table->displacement);
        tableAngleD2_ = naturalSplineD2(c_.table->time, c_.table->angle);
    }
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
    if (c_.table && !c_.table->time.empty()) addTable(t, p);
    if (c_.sda) addSda(t, p);
    return p;
}

void RigidMotion::addSda(double t, RigidPose& p) const {
    const SdaMotion& m = *c_.sda;
    const double twoPi = 2.0 * std::numbers::pi;
    const double r = m.dTp / m.dTi, u = m.Tp + r * t; // u = Tp_i(t), the current roll period
    if (!(u > 0.0))
        throw SimulationError("SDA motion: the roll period Tp + (dTp/dTi) t reaches zero at t = " +
                              std::to_string(-m.Tp / r) + " s; the motion ends there");
    // phr = 2 pi (t / Tp) f(q) / q, f(q) = ln(1 + q) - q / (1 + q), q = r t / Tp: the same as
    // OpenFOAM's form, without its 0/0 at r = 0 (a series for small q)
    const double q = r * t / m.Tp;
    const double fOverQ = std::abs(q) < 1e-4 ? q / 2 - 2 * q * q / 3 + 3 * q * q * q / 4
                                             : (std::log1p(q) - q / (1 + q)) / q;
    const double phr = twoPi * t / m.Tp * fOverQ;
    const double dphr = twoPi * r * t / (u * u), ddphr = twoPi * r * (m.Tp - r * t) / (u * u * u);
    const double phi = twoPi / u * t + phr, dphi = twoPi / u, ddphi = -twoPi * r / (u * u);
    // A(t): the Gaussian about Tpn while it is above rollAmin (its rates there), else rollAmin
    const double sTpn = u - m.Tpn, gauss = m.rollAmax * std::exp(-sTpn * sTpn / (2 * m.Q));
    double A = m.rollAmin, dA = 0.0, ddA = 0.0;
    if (gauss > m.rollAmin) {
        A = gauss;
        dA = -gauss * sTpn * r / m.Q;
        ddA = gauss * r * r * (sTpn * sTpn / (m.Q * m.Q) - 1.0 / m.Q);
    }
    const double sinPhi = std::sin(phi), cosPhi = std::cos(phi);
    p.angle += A * sinPhi;
    p.angularVelocity += dA * sinPhi + A * cosPhi * dphi;
    p.angularAcceleration +=
        ddA * sinPhi + 2 * dA * cosPhi * dphi + A * (cosPhi * ddphi - sinPhi * dphi * dphi);
    // sway = swayA (sin phr - sin phi), heave = heaveA (cos phi - cos phr)
    const double sinPhr = std::sin(phr), cosPhr = std::cos(phr);
    const double sway = m.swayA * (sinPhr - sinPhi),
                 dSway = m.swayA * (cosPhr * dphr - cosPhi * dphi),
                 ddSway = m.swayA * (cosPhr * ddphr - sinPhr * dphr * dphr - cosPhi * ddphi +
                                     sinPhi * dphi * dphi);
    const double heave = m.heaveA * (cosPhi - cosPhr),
                 dHeave = m.heaveA * (-sinPhi * dphi + sinPhr * dphr),
                 ddHeave = m.heaveA * (-cosPhi * dphi * dphi - sinPhi * ddphi +
                                       cosPhr * dphr * dphr + sinPhr * ddphr);
    p.displacement += sway * m.swayDirection + heave * m.heaveDirection;
    p.velocity += dSway * m.swayDirection + dHeave * m.heaveDirection;
    p.acceleration += ddSway * m.swayDirection + ddHeave * m.heaveDirection;
}

void RigidMotion::addTable(double t, RigidPose& p) const {
    const MotionTable& tab = *c_.table;
    const std::size_t n = tab.time.size();
    if (n == 1 || t <= tab.time.front()) {
        p.displacement += tab.displacement.front();
        p.angle += tab.angle.front();
        return;
    }
    if (t >= tab.time.back()) {
        p.displacement += tab.displacement.back();
        p.angle += tab.angle.back();
        return;
    }
    const std::size_t k = std::upper_bound(tab.time.begin(), tab.time.end(), t) - tab.time.begin();
    const double h = tab.time[k] - tab.time[k - 1];
    const double b = (t - tab.time[k - 1]) / h, a = 1.0 - b;
    // linear: y = a y0 + b y1, y' = (y1 - y0) / h
    p.displacement += a * tab.displacement[k - 1] + b * tab.displacement[k];
    p.velocity += (tab.displacement[k] - tab.displacement[k - 1]) / h;
    p.angle += a * tab.angle[k - 1] + b * tab.angle[k];
    p.angularVelocity += (tab.angle[k] - tab.angle[k - 1]) / h;
    if (tableD2_.empty()) return;
    // cubicSpline adds: y += ((a^3 - a) M0 + (b^3 - b) M1) h^2 / 6,
    // y' += (-(3a^2 - 1) M0 + (3b^2 - 1) M1) h / 6,  y'' = a M0 + b M1
    const double c0 = (a * a * a - a) * h * h / 6.0, c1 = (b * b * b - b) * h * h / 6.0;
    const double d0 = -(3.0 * a * a - 1.0) * h / 6.0, d1 = (3.0 * b * b - 1.0) * h / 6.0;
    p.displacement += c0 * tableD2_[k - 1] + c1 * tableD2_[k];
    p.velocity += d0 * tableD2_[k - 1] + d1 * tableD2_[k];
    p.acceleration += a * tableD2_[k - 1] + b * tableD2_[k];
    p.angle += c0 * tableAngleD2_[k - 1] + c1 * tableAngleD2_[k];
    p.angularVelocity += d0 * tableAngleD2_[k - 1] + d1 * tableAngleD2_[k];
    p.angularAcceleration += a * tableAngleD2_[k - 1] + b * tableAngleD2_[k];
}

Vec3 RigidMotion::rotate(const RigidPose& pose, const Vec3& direction) const {
    return Eigen::AngleAxisd(pose.angle, c_.axis) * direction;
}

Eigen::Matrix3d RigidMotion::rotation(const RigidPose& pose) const {
    return Eigen::AngleAxisd(pose.angle, c_.axis).toRotationMatrix();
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
