#include "motion/RigidBody.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace sph {

namespace {
/// The projection onto the directions orthogonal to every one of `fixed`. Where they are all
/// coordinate axes (the usual constraints, and 2D's), exactly the remaining axes.
Eigen::Matrix3d allowedProjection(const std::vector<Vec3>& fixed) {
    bool axes = true;
    Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero(); // sum of d d^T: its range is span(fixed)
    for (const Vec3& d : fixed) {
        const Vec3 u = d.normalized();
        int k = -1;
        for (int i = 0; i < 3; ++i)
            if (std::abs(u[i]) == 1.0) k = i;
        if (k < 0)
            axes = false;
        else
            P(k, k) = 0.0;
        S += u * u.transpose();
    }
    if (axes) return P;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S);
    P.setZero();
    for (int i = 0; i < 3; ++i)
        if (eig.eigenvalues()[i] < 1e-9 * eig.eigenvalues().maxCoeff())
            P += eig.eigenvectors().col(i) * eig.eigenvectors().col(i).transpose();
    return P;
}
} // namespace

RigidBody::RigidBody(const RigidBodyConfig& config, int dim, const Vec3& g)
    : c_(config), mg_(config.mass * g) {
    if (dim == 2) { // the x-y plane, turning about z
        c_.fixedTranslations.push_back(Vec3::UnitZ());
        c_.fixedRotations.push_back(Vec3::UnitX());
        c_.fixedRotations.push_back(Vec3::UnitY());
    }
    translations_ = allowedProjection(c_.fixedTranslations);
    rotations_ = allowedProjection(c_.fixedRotations);
    inertia0_ = c_.orientation * c_.momentOfInertia.asDiagonal() * c_.orientation.transpose();
    for (const LinearSpringRestraint& r : c_.linearSprings)
        anchorMotions_.push_back(r.anchorMotion ? std::optional<RigidMotion>(*r.anchorMotion)
                                                : std::nullopt);
    s_.centre = c_.centreOfMass;
    s_.velocity = translations_ * c_.velocity;
    s_.angularVelocity = rotations_ * c_.angularVelocity;
    s_.velocityPrev = s_.velocity;
    s_.angularVelocityPrev = s_.angularVelocity;
}

void RigidBody::move(const Vec3& x0, Vec3& x, Vec3& v, Vec3& a) const {
    const Vec3 r = s_.orientation * (x0 - c_.centreOfMass);
    const Vec3& w = s_.angularVelocity;
    x = s_.centre + r;
    v = s_.velocity + w.cross(r);
    a = s_.wallAcceleration + s_.wallAngularAcceleration.cross(r) + w.cross(w.cross(r));
}

Vec3 RigidBody::gravityForce() const {
    return mg_;
}

void RigidBody::addLinearSpring(std::size_t k, double t, Vec3& F, Vec3& M) const {
    const LinearSpringRestraint& r = c_.linearSprings[k];
    Vec3 anchor = r.anchor, anchorVelocity = Vec3::Zero();
    if (const std::optional<RigidMotion>& m = anchorMotions_[k]) { // where its motion has it
        Vec3 a;
        m->move(m->pose(t), r.anchor, anchor, anchorVelocity, a);
    }
    const Vec3 arm = s_.orientation * (r.refAttachmentPt - c_.centreOfMass);
    const Vec3 d = s_.centre + arm - anchor; // from the anchor to the attachment point
    const double L = d.norm();
    if (!(L > 0.0)) return; // no direction: the spring is at its anchor
    const Vec3 e = d / L;
    const Vec3 va = s_.velocity + s_.angularVelocity.cross(arm) - anchorVelocity;
    const Vec3 f = (-r.stiffness * (L - r.restLength) - r.damping * va.dot(e)) * e;
    F += f;
    M += arm.cross(f);
}

Vec3 RigidBody::angularSpringMoment(const AngularSpringRestraint& r) const {
    const Vec3& w = s_.angularVelocity;
    if (r.type == AngularSpringRestraint::Type::spherical) {
        const Eigen::AngleAxisd turned(s_.orientation); // from the orientation at t = 0
        return -r.stiffness * turned.angle() * turned.axis() - r.damping * w;
    }
    const Vec3 a = r.axis.normalized();
    const Vec3 ref = a.unitOrthogonal(), now = s_.orientation * ref;
    const double theta = std::atan2(a.dot(ref.cross(now)), ref.dot(now));
    return (-r.stiffness * theta - r.damping * w.dot(a)) * a;
}

Vec3 RigidBody::translationalAcceleration(const Vec3& F) const {
    return translations_ * F / c_.mass;
}

Vec3 RigidBody::angularAcceleration(const Vec3& M) const {
    const Eigen::Matrix3d& P = rotations_;
    if (P.isZero(0.0)) return Vec3::Zero(); // no rotation allowed: exactly none
    const Eigen::Matrix3d R = rotation();
    const Eigen::Matrix3d I = R * inertia0_ * R.transpose();
    const Vec3& w = s_.angularVelocity;
    // (P I P + 1 - P) x = P (M - w x I w): x = P x and P I x = P (M - w x I w), the dynamics
    // in the allowed rotations (their basis B: B^T I B y = B^T (M - w x I w), x = B y)
    const Eigen::Matrix3d A = P * I * P + (Eigen::Matrix3d::Identity() - P);
    return A.ldlt().solve(P * (M - w.cross(I * w)));
}

void RigidBody::load(const Vec3& fluidForce, const Vec3& fluidMoment, double t,
                     const Vec3& contactForce, const Vec3& contactMoment) {
    s_.fluidForce = fluidForce;
    s_.fluidMoment = fluidMoment;
    s_.contactForce = contactForce;
    s_.contactMoment = contactMoment;
    Vec3 F = fluidForce + gravityForce(), M = fluidMoment;
    if (!contactForce.isZero(0.0) || !contactMoment.isZero(0.0)) { // none: F's bits unchanged
        F += contactForce;
        M += contactMoment;
    }
    for (std::size_t k = 0; k < c_.linearSprings.size(); ++k) addLinearSpring(k, t, F, M);
    for (const AngularSpringRestraint& r : c_.angularSprings) M += angularSpringMoment(r);
    s_.force = F;
    s_.moment = M;
    s_.acceleration = translationalAcceleration(F);
    s_.angularAcceleration = angularAcceleration(M);
}

void RigidBody::turn(const Vec3& theta) {
    const double angle = theta.norm();
    if (!(angle > 0.0)) return; // unchanged bit for bit
    s_.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle)) * s_.orientation;
    s_.orientation.normalize();
}

void RigidBody::beginStep() {
    s_.wallAcceleration = s_.acceleration;
    s_.wallAngularAcceleration = s_.angularAcceleration;
}

void RigidBody::kick(double dt) {
    s_.velocity += dt * s_.acceleration;
    s_.angularVelocity += dt * s_.angularAcceleration;
}

void RigidBody::drift(double dt) {
    s_.centre += dt * s_.velocity;
    turn(dt * s_.angularVelocity);
}

void RigidBody::verletStep(double dt, double span, bool euler) {
    if (euler) span = dt;
    s_.centre += dt * s_.velocity + 0.5 * dt * dt * s_.acceleration;
    turn(dt * s_.angularVelocity + 0.5 * dt * dt * s_.angularAcceleration);
    const Vec3 v = euler ? s_.velocity : s_.velocityPrev;
    const Vec3 w = euler ? s_.angularVelocity : s_.angularVelocityPrev;
    s_.velocityPrev = s_.velocity;
    s_.angularVelocityPrev = s_.angularVelocity;
    s_.velocity = v + span * s_.acceleration;
    s_.angularVelocity = w + span * s_.angularAcceleration;
}

void RigidBody::startVerlet() {
    s_.velocityPrev = s_.velocity;
    s_.angularVelocityPrev = s_.angularVelocity;
}

} // namespace sph

namespace sph {

namespace {
/// The inertia about the centre c of a part of mass m, centre x and own inertia I0 (about x):
/// I0 + m (|r|^2 - r_k^2) per axis, r = x - c (parallel axes).
Vec3 shifted(const Vec3& I0, double m, const Vec3& r) {
    const Vec3 r2 = r.cwiseProduct(r);
    return I0 + m * (Vec3::Constant(r2.sum()) - r2);
}
} // namespace

MassProperties massOfBoxes(const std::vector<std::pair<Vec3, Vec3>>& boxes, double density,
                           int dim) {
    MassProperties p;
    for (const auto& [lo, hi] : boxes) {
        Vec3 size = hi - lo;
        if (dim == 2) size.z() = 1.0; // per m of depth
        const double m = density * size.prod();
        p.mass += m;
        p.centre += m * 0.5 * (lo + hi);
    }
    p.centre /= p.mass;
    for (const auto& [lo, hi] : boxes) {
        const Vec3 s = hi - lo, s2 = s.cwiseProduct(s);
        const double m = density * (dim == 2 ? s.x() * s.y() : s.prod());
        const Vec3 own = dim == 2 ? Vec3(0.0, 0.0, m * (s2.x() + s2.y()) / 12.0)
                                  : Vec3(m * (s2.y() + s2.z()) / 12.0, m * (s2.x() + s2.z()) / 12.0,
                                         m * (s2.x() + s2.y()) / 12.0);
        p.inertia += shifted(own, m, 0.5 * (lo + hi) - p.centre);
    }
    if (dim == 2) p.inertia.head<2>().setZero();
    return p;
}

MassProperties massOfCells(const std::vector<Vec3>& positions, double dp, double density, int dim) {
    MassProperties p;
    const double m = density * std::pow(dp, dim);
    for (const Vec3& x : positions) p.centre += x;
    p.centre /= static_cast<double>(positions.size());
    p.mass = m * static_cast<double>(positions.size());
    const Vec3 own = Vec3::Constant(m * dp * dp / 6.0);
    for (const Vec3& x : positions) p.inertia += shifted(own, m, x - p.centre);
    if (dim == 2) p.inertia.head<2>().setZero();
    return p;
}

} // namespace sph
