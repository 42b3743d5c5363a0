#pragma once
// A rigid body moved by the loads on it (OpenFOAM's sixDoFRigidBodyMotion): its state (centre of
// mass X, orientation q, velocity V, angular velocity w, in the global axes) and the equations
//   m dV/dt = P_t (F_fluid + m g + F_restraints)
//   I dw/dt = M - w x (I w),  dw/dt in the allowed rotations (constraints),  I = R I_0 R^T
//   dX/dt = V,  dq/dt = (0, w) q / 2
// with I_0 = Q I_b Q^T the inertia about the centre of mass at t = 0, I_b its principal moments
// and Q their axes (OpenFOAM's orientation; the global axes unless given), R the rotation since
// t = 0, P_t the projection onto the allowed translations, and the moment M
// about the centre of mass. The constraints remove directions of translation and axes of
// rotation; the restraints are springs and dampers to fixed points (linearSpring) and to the
// orientation at t = 0 (sphericalAngularSpring, linearAxialAngularSpring). In 2D the body moves
// in the x-y plane and turns about z only.
//
// Time integration follows the fluid's integrator (time/Integrator.hpp): kick(f dt) and drift(dt)
// for symplecticEuler and leapfrog, verletStep for verlet; the rotation is a unit quaternion,
// turned by the rotation vector w dt (exactly, by its angle-axis) and renormalised.

#include "core/Vector.hpp"
#include "motion/Contact.hpp"
#include "motion/RigidMotion.hpp"

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace sph {

/// A linear spring and damper from an anchor to a point of the body (OpenFOAM's linearSpring):
/// F = -k (L - L0) e - c (e . (v_a - v_anchor)) e on the attachment point, e = (a - anchor)/L.
/// The anchor is fixed, or moves with a prescribed motion (a structure's shaken base).
struct LinearSpringRestraint {
    std::string name;
    Vec3 anchor = Vec3::Zero();
    Vec3 refAttachmentPt = Vec3::Zero();           ///< the body's point at t = 0
    double stiffness = 0.0;                        ///< k [N/m] (2D: N/m per m of depth)
    double damping = 0.0;                          ///< c [N s/m]
    double restLength = 0.0;                       ///< L0 [m]
    std::optional<RigidMotionConfig> anchorMotion; ///< none: the anchor is fixed
};

/// A rotational spring and damper to the orientation at t = 0: spherical, M = -k theta - c w
/// (theta the rotation vector from the orientation at t = 0); linearAxial, about `axis` only,
/// M = (-k theta_a - c w . a) a with theta_a the angle about it.
struct AngularSpringRestraint {
    enum class Type { spherical, linearAxial };
    std::string name;
    Type type = Type::spherical;
    Vec3 axis = Vec3(0.0, 0.0, 1.0);
    double stiffness = 0.0; ///< k [N m/rad]
    double damping = 0.0;   ///< c [N m s/rad]
};

/// The validated `rigidBody` motion of a wall set (case/ParticleSetsReader.cpp reads it).
struct RigidBodyConfig {
    double mass = 0.0;                   ///< [kg] (2D: kg per m of depth)
    Vec3 centreOfMass = Vec3::Zero();    ///< at t = 0
    Vec3 momentOfInertia = Vec3::Ones(); ///< principal, about the centre of mass [kg m^2]
    /// The principal axes at t = 0 in the global axes, as the columns of a rotation
    /// (OpenFOAM's orientation: global = Q body): the inertia about the centre of mass at t = 0
    /// is Q diag(momentOfInertia) Q^T.
    Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
    Vec3 velocity = Vec3::Zero();        ///< at t = 0
    Vec3 angularVelocity = Vec3::Zero(); ///< at t = 0 [rad/s]
    std::vector<Vec3> fixedTranslations; ///< directions it may not move along
    std::vector<Vec3> fixedRotations;    ///< axes it may not turn about
    std::vector<LinearSpringRestraint> linearSprings;
    std::vector<AngularSpringRestraint> angularSprings;
    ContactConfig contact; ///< with the other walls (motion/Contact.hpp)
};

/// The body's state at one time, all in the global axes.
struct RigidBodyState {
    Vec3 centre = Vec3::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Vec3 velocity = Vec3::Zero(), angularVelocity = Vec3::Zero();
    /// From the loads at this state (load()).
    Vec3 acceleration = Vec3::Zero(), angularAcceleration = Vec3::Zero();
    /// The accelerations the wall particles were last given: those the last step integrated
    /// with (the walls' pressure extrapolation at t_n+1 reads the body's a_n; a restart needs
    /// them to continue bitwise).
    Vec3 wallAcceleration = Vec3::Zero(), wallAngularAcceleration = Vec3::Zero();
    /// verlet: the velocities a step back.
    Vec3 velocityPrev = Vec3::Zero(), angularVelocityPrev = Vec3::Zero();
    /// The loads at this state: the fluid's, the contacts' with the other walls, and the total
    /// (fluid, contacts, gravity, restraints), the moment about the centre of mass. The
    /// contacts' have no history: load() finds them again from the state (not in a restart).
    Vec3 fluidForce = Vec3::Zero(), fluidMoment = Vec3::Zero();
    Vec3 contactForce = Vec3::Zero(), contactMoment = Vec3::Zero();
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
};

class RigidBody {
public:
    RigidBody(const RigidBodyConfig& config, int dim, const Vec3& g);

    const RigidBodyConfig& config() const { return c_; }
    const RigidBodyState& state() const { return s_; }
    /// A restart: the state read back.
    void setState(const RigidBodyState& s) { s_ = s; }

    /// The rotation from t = 0, R(q).
    Eigen::Matrix3d rotation() const { return s_.orientation.toRotationMatrix(); }
    const Vec3& centre0() const { return c_.centreOfMass; }
    /// Where a point of the body that was at x0 at t = 0 is now, and its velocity and
    /// acceleration (with the walls' accelerations, wallAcceleration):
    ///   x = X + R (x0 - X0),  v = V + w x r,  a = A + dw/dt x r + w x (w x r),  r = x - X
    void move(const Vec3& x0, Vec3& x, Vec3& v, Vec3& a) const;

    /// The fluid's force and moment (about the centre of mass) at this state, at time t (for the
    /// springs' moving anchors), and the contacts': the total load and the accelerations from it.
    void load(const Vec3& fluidForce, const Vec3& fluidMoment, double t = 0.0,
              const Vec3& contactForce = Vec3::Zero(), const Vec3& contactMoment = Vec3::Zero());

    /// v += dt a (and w), the accelerations of the last load().
    void kick(double dt);
    /// x += dt v, q turned by w dt.
    void drift(double dt);
    /// verlet (time/Integrator.hpp): x += dt v + dt^2/2 a, q turned by dt w + dt^2/2 dw/dt; the
    /// velocities from a step back over `span` (from now over dt for the Euler step).
    void verletStep(double dt, double span, bool euler);
    /// verlet's start: the velocities a step back are those now.
    void startVerlet();
    /// A step begins: the walls take the accelerations it integrates with.
    void beginStep();

private:
    Vec3 gravityForce() const;                                             // m g
    void addLinearSpring(std::size_t k, double t, Vec3& F, Vec3& M) const; // -k dL e - c v.e e
    Vec3 angularSpringMoment(const AngularSpringRestraint& r) const;       // -k theta - c w
    Vec3 translationalAcceleration(const Vec3& F) const;                   // P_t F / m
    Vec3 angularAcceleration(const Vec3& M) const; // P I dw/dt = P (M - w x I w), dw/dt = P dw/dt
    void turn(const Vec3& rotationVector);         // q = exp(theta) q

    RigidBodyConfig c_;
    std::vector<std::optional<RigidMotion>> anchorMotions_; // per linear spring
    Vec3 mg_;
    Eigen::Matrix3d translations_; // projection onto the allowed translations
    Eigen::Matrix3d rotations_;    // projection onto the allowed rotation axes
    Eigen::Matrix3d inertia0_;     // I_0 = Q I_b Q^T, about the centre of mass at t = 0
    RigidBodyState s_;
};

} // namespace sph

namespace sph {

/// A body's mass, centre of mass and principal moments of inertia (about the centre of mass,
/// in the global axes; 2D: per m of depth, the moment about z in z) from its density.
struct MassProperties {
    double mass = 0.0;
    Vec3 centre = Vec3::Zero();
    Vec3 inertia = Vec3::Zero();
};
/// Solid boxes {min, max} that do not overlap: exact (I_x = m (b^2 + c^2) / 12 each, moved to
/// the common centre by the parallel-axis theorem).
MassProperties massOfBoxes(const std::vector<std::pair<Vec3, Vec3>>& boxes, double density,
                           int dim);
/// Particles each holding its lattice cell of side dp (any shape): the cells' mass, centre and
/// inertia, each cell with its own m dp^2 / 6 about every axis. Off the principal axes (a body
/// not symmetric about the global axes) the off-diagonal products are left out.
MassProperties massOfCells(const std::vector<Vec3>& positions, double dp, double density, int dim);

} // namespace sph
