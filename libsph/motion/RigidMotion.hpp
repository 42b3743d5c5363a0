#pragma once
// Prescribed rigid-body motion of a wall set: sinusoidal translation, sinusoidal rotation about
// an axis through a point, a table of (time, displacement, angle) interpolated linearly, or a
// sum of these; or OpenFOAM's SDA ship motion (roll, sway and heave, SdaMotion). The pose at time t
// is computed from t itself, never accumulated step by step:
//   x(t) = c + d(t) + R(theta(t)) (x0 - c)
//   v(t) = d'(t) + w x r,   a(t) = d''(t) + w' x r + w x (w x r),   r = x(t) - c - d(t)
// with x0 a particle's position at t = 0, c the rotation centre at t = 0 (moving with d),
// w = theta'(t) n and n the rotation axis. With a ramp time T the motion starts smoothly:
// d and theta are multiplied by the half-cosine r(t) = (1 - cos(pi t / T)) / 2 up to T (1
// after), so the body starts from rest at its t = 0 position, its velocity rising from zero.

#include "core/Vector.hpp"

#include <optional>
#include <vector>

namespace sph {

/// d(t) = amplitude sin(omega t + phase)
struct SinusoidalTranslation {
    Vec3 amplitude = Vec3::Zero(); ///< [m]
    double omega = 0.0;            ///< [rad/s]
    double phase = 0.0;            ///< [rad]
};

/// theta(t) = amplitude sin(omega t + phase), about the motion's axis through its origin
struct SinusoidalRotation {
    double amplitude = 0.0; ///< [rad]
    double omega = 0.0;     ///< [rad/s]
    double phase = 0.0;     ///< [rad]
};

/// Rows (t, d, theta), times ascending, held beyond the ends. `linear`: straight segments, the
/// velocity each segment's slope (a jump at every row), no acceleration inside a segment.
/// `cubicSpline`: the natural cubic spline through the rows, whose velocity and acceleration
/// are continuous (the acceleration linear in each segment, zero at the first and last rows).
struct MotionTable {
    enum class Interpolation { linear, cubicSpline };
    std::vector<double> time;
    std::vector<Vec3> displacement;
    std::vector<double> angle; ///< [rad]
    Interpolation interpolation = Interpolation::linear;
};

/// OpenFOAM's SDA (ship design analysis) motion, solidBodyMotionFunctions::SDA, for its
/// sloshingTank tutorials: roll theta about the axis through CofG (the motion's origin), sway
/// and heave along two directions, with a roll period that drifts, Tp_i(t) = Tp + r t,
/// r = dTp/dTi, and the phase phi(t) = w t + phr(t), w = 2 pi / Tp_i(t), whose rate is 2 pi /
/// Tp_i(t):
///   theta(t) = A(t) sin(phi),  A(t) = max(rollAmax exp(-(Tp_i - Tpn)^2 / (2 Q)), rollAmin)
///   sway(t)  = swayA (sin(phi + pi) - sin(phr + pi)),  heave(t) = heaveA (sin(phi + pi/2) -
///              sin(phr + pi/2)),  phr(t) = 2 pi ((Tp/u - 1) + ln(u / Tp)) / r,  u = Tp_i(t)
/// so the body is at its t = 0 pose at t = 0. lamda > 1 scales the ship to a model: the
/// amplitudes of sway and heave by 1/lamda, the periods and dTi, dTp by 1/sqrt(lamda) (Froude).
struct SdaMotion {
    double lamda = 1.0, rollAmax = 0.0, rollAmin = 0.0, heaveA = 0.0, swayA = 0.0, Q = 1.0;
    double Tp = 1.0, Tpn = 1.0, dTi = 1.0, dTp = 0.0;
    Vec3 swayDirection = Vec3(1.0, 0.0, 0.0), heaveDirection = Vec3(0.0, 1.0, 0.0);
};

struct RigidMotionConfig {
    Vec3 origin = Vec3::Zero();      ///< rotation centre at t = 0
    Vec3 axis = Vec3(0.0, 0.0, 1.0); ///< rotation axis (z in 2D)
    std::optional<SinusoidalTranslation> translation;
    std::optional<SinusoidalRotation> rotation;
    std::optional<MotionTable> table;
    std::optional<SdaMotion> sda; ///< alone: origin is its CofG, axis its roll axis
    double rampTime = 0.0;        ///< [s]; 0: full motion from t = 0
};

/// The pose of the body and its rates at one time.
struct RigidPose {
    Vec3 displacement = Vec3::Zero(), velocity = Vec3::Zero(), acceleration = Vec3::Zero();
    double angle = 0.0, angularVelocity = 0.0, angularAcceleration = 0.0;
};

class RigidMotion {
public:
    explicit RigidMotion(const RigidMotionConfig& config);

    RigidPose pose(double t) const;

    /// Where a point of the body that was at x0 at t = 0 is at this pose, and its velocity and
    /// acceleration.
    void move(const RigidPose& pose, const Vec3& x0, Vec3& x, Vec3& v, Vec3& a) const;
    /// A direction fixed in the body (such as its "up"), rotated to this pose.
    Vec3 rotate(const RigidPose& pose, const Vec3& direction) const;
    /// The rotation of this pose, R(theta) about the axis.
    Eigen::Matrix3d rotation(const RigidPose& pose) const;
    /// The rotation centre at t = 0 and the rotation axis.
    const Vec3& origin() const { return c_.origin; }
    const Vec3& axis() const { return c_.axis; }

private:
    RigidPose unrampedPose(double t) const; ///< the sum of the components, without the ramp
    void addTable(double t, RigidPose& p) const;
    void addSda(double t, RigidPose& p) const;
    RigidMotionConfig c_;
    /// The table's second derivatives at its rows (cubicSpline), found once.
    std::vector<Vec3> tableD2_;
    std::vector<double> tableAngleD2_;
};

} // namespace sph
