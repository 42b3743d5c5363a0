// Prescribed rigid motion: poses exact in time, velocities and accelerations consistent with
// the positions (central differences), rigid (distances kept), tables interpolated linearly,
// the half-cosine ramp starting from rest.

#include "case/CaseConfig.hpp"
#include "geometry/Shapes.hpp"
#include "motion/RigidMotion.hpp"
#include "simulation/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <string>

using namespace sph;

namespace {

RigidMotionConfig swayAndRoll() {
    RigidMotionConfig c;
    c.origin = Vec3(0.5, 0.3, 0.0);
    c.translation = SinusoidalTranslation{Vec3(0.02, 0.01, 0.0), 3.0, 0.4};
    c.rotation = SinusoidalRotation{0.1, 4.5, 0.0};
    return c;
}

void state(const RigidMotion& m, double t, const Vec3& x0, Vec3& x, Vec3& v, Vec3& a) {
    m.move(m.pose(t), x0, x, v, a);
}

/// The velocity and acceleration of the body point that was at x0, at t = t0, t0 + dt, ...
/// below t1, against central differences of the position and velocity. Central differences
/// are accurate to O(e^2) ~ 1e-10 here; round-off ~1e-16 / e.
void expectRatesAreDerivatives(const RigidMotion& m, const Vec3& x0, double t0, double t1,
                               double dt) {
    const double e = 1e-5;
    for (double t = t0; t < t1; t += dt) {
        Vec3 x, v, a, xm, vm, am, xp, vp, ap;
        state(m, t, x0, x, v, a);
        state(m, t - e, x0, xm, vm, am);
        state(m, t + e, x0, xp, vp, ap);
        ASSERT_TRUE(x.allFinite() && v.allFinite() && a.allFinite()) << "t = " << t;
        EXPECT_LT((v - (xp - xm) / (2 * e)).norm(), 1e-7) << "t = " << t;
        EXPECT_LT((a - (vp - vm) / (2 * e)).norm(), 1e-5) << "t = " << t;
    }
}

} // namespace

TEST(RigidMotion, VelocityAndAccelerationAreDerivativesOfPosition) {
    expectRatesAreDerivatives(RigidMotion(swayAndRoll()), Vec3(0.9, 0.05, 0.0), 0.0, 3.0, 0.173);
}

namespace {
/// OpenFOAM's sloshingTank2D motion (constant/dynamicMeshDict: SDA at the ship's scale,
/// lamda 50), in sphFoam's 2D axes: roll about z, sway along x, heave along y.
RigidMotionConfig sloshingTank2D() {
    RigidMotionConfig c;
    c.origin = Vec3(0.0, 0.0, 0.0);
    SdaMotion m;
    m.lamda = 50;
    m.rollAmax = 0.22654;
    m.rollAmin = 0.10472;
    m.heaveA = 3.79;
    m.swayA = 2.34;
    m.Q = 2;
    m.Tp = 13.93;
    m.Tpn = 11.93;
    m.dTi = 0.059;
    m.dTp = -0.001;
    c.sda = m;
    return c;
}
} // namespace

TEST(RigidMotion, SdaIsOpenFoamsShipMotion) {
    // OpenFOAM's solidBodyMotionFunctions::SDA written out (lamda scaling, the drifting period,
    // its phases), against sphFoam's pose of the same coefficients.
    const RigidMotion motion(sloshingTank2D());
    const double lamda = 50, s = std::sqrt(lamda), pi = std::numbers::pi;
    const double Tp = 13.93 / s, Tpn = 11.93 / s, dTi = 0.059 / s, dTp = -0.001 / s;
    const double heaveA = 3.79 / lamda, swayA = 2.34 / lamda, Q = 2;
    for (double t : {0.0, 0.013, 0.7, 2.9, 5.5, 11.0, 23.4, 40.0}) {
        const double Tpi = Tp + dTp * (t / dTi), wr = 2 * pi / Tpi, r = dTp / dTi;
        const double u = Tp + r * t;
        const double phr = 2 * pi * ((Tp / u - 1) + std::log(std::abs(u)) - std::log(Tp)) / r;
        const double phs = phr + pi, phh = phr + pi / 2;
        const double rollA =
            std::max(0.22654 * std::exp(-(Tpi - Tpn) * (Tpi - Tpn) / (2 * Q)), 0.10472);
        const double sway = swayA * (std::sin(wr * t + phs) - std::sin(phs));
        const double heave = heaveA * (std::sin(wr * t + phh) - std::sin(phh));
        const double roll = rollA * std::sin(wr * t + phr);
        const RigidPose p = motion.pose(t);
        EXPECT_NEAR(p.angle, roll, 1e-9) << "t = " << t;
        EXPECT_NEAR(p.displacement.x(), sway, 1e-9) << "t = " << t;
        EXPECT_NEAR(p.displacement.y(), heave, 1e-9) << "t = " << t;
    }
    EXPECT_EQ(motion.pose(0.0).angle, 0.0) << "at rest in its t = 0 pose";
    EXPECT_EQ(motion.pose(0.0).displacement.norm(), 0.0);
}

TEST(RigidMotion, SdaRatesAreDerivativesOfItsPose) {
    RigidMotionConfig c = sloshingTank2D();
    c.origin = Vec3(0.3, -0.1, 0.0);
    for (double dTp : {-0.001, 0.0}) { // a drifting period, and a fixed one (dTp = 0)
        c.sda->dTp = dTp;
        SCOPED_TRACE("dTp = " + std::to_string(dTp));
        expectRatesAreDerivatives(RigidMotion(c), Vec3(0.5, 0.3, 0.0), 0.05, 30.0, 1.37);
    }
}

TEST(RigidMotion, ExactInTimeAndRigid) {
    const RigidMotion m(swayAndRoll());
    const Vec3 p0(0.0, 0.0, 0.0), q0(1.0, 0.6, 0.0);
    for (double t : {0.0, 1.0, 1000.0}) {
        Vec3 p, q, v, a;
        state(m, t, p0, p, v, a);
        state(m, t, q0, q, v, a);
        EXPECT_NEAR((p - q).norm(), (p0 - q0).norm(), 1e-12) << "t = " << t;
    }
    // At t = 1000 s the pose is the formula's, not an accumulation of steps.
    const RigidPose pose = m.pose(1000.0);
    EXPECT_DOUBLE_EQ(pose.angle, 0.1 * std::sin(4.5 * 1000.0));
    EXPECT_DOUBLE_EQ(pose.displacement.x(), 0.02 * std::sin(3.0 * 1000.0 + 0.4));
}

TEST(RigidMotion, RotationTurnsAboutTheOrigin) {
    RigidMotionConfig c;
    c.origin = Vec3(1.0, 1.0, 0.0);
    c.table = MotionTable{{0.0, 1.0}, {Vec3::Zero(), Vec3::Zero()}, {0.0, std::numbers::pi / 2}};
    const RigidMotion m(c);
    Vec3 x, v, a;
    state(m, 1.0, Vec3(2.0, 1.0, 0.0), x, v, a); // a quarter turn about (1, 1)
    EXPECT_NEAR(x.x(), 1.0, 1e-12);
    EXPECT_NEAR(x.y(), 2.0, 1e-12);
    state(m, 0.5, Vec3(1.0, 1.0, 0.0), x, v, a); // the centre itself does not move
    EXPECT_LT((x - Vec3(1.0, 1.0, 0.0)).norm(), 1e-12);
    EXPECT_LT(v.norm(), 1e-12);
}

TEST(RigidMotion, TableIsInterpolatedLinearlyAndHeldAtTheEnds) {
    RigidMotionConfig c;
    c.table = MotionTable{
        {0.0, 1.0, 3.0}, {Vec3::Zero(), Vec3(0.1, 0.0, 0.0), Vec3(0.1, 0.2, 0.0)}, {0.0, 0.0, 0.0}};
    const RigidMotion m(c);
    RigidPose p = m.pose(0.5);
    EXPECT_NEAR(p.displacement.x(), 0.05, 1e-15);
    EXPECT_NEAR(p.velocity.x(), 0.1, 1e-15);
    p = m.pose(2.0);
    EXPECT_NEAR(p.displacement.y(), 0.1, 1e-15);
    EXPECT_NEAR(p.velocity.y(), 0.1, 1e-15);
    EXPECT_NEAR(p.velocity.x(), 0.0, 1e-15);
    p = m.pose(7.0);
    EXPECT_EQ(p.displacement, Vec3(0.1, 0.2, 0.0));
    EXPECT_EQ(p.velocity, Vec3::Zero());
}

// A table of y = 0.05 sin(2 t) sampled every 0.05 s: the cubic spline passes through every
// row, its velocity and acceleration are its derivatives and continuous across rows, and they
// follow the sampled function (second-order accurate in the row spacing).
TEST(RigidMotion, CubicSplineTableHasContinuousAcceleration) {
    RigidMotionConfig c;
    MotionTable tab;
    for (int k = 0; k <= 80; ++k) {
        const double t = 0.05 * k;
        tab.time.push_back(t);
        tab.displacement.emplace_back(0.05 * std::sin(2.0 * t), 0.0, 0.0);
        tab.angle.push_back(0.1 * std::sin(2.0 * t));
    }
    tab.interpolation = MotionTable::Interpolation::cubicSpline;
    c.table = tab;
    const RigidMotion m(c);
    for (std::size_t k = 0; k < tab.time.size(); ++k) {
        const RigidPose p = m.pose(tab.time[k]);
        EXPECT_NEAR(p.displacement.x(), tab.displacement[k].x(), 1e-15) << "row " << k;
        EXPECT_NEAR(p.angle, tab.angle[k], 1e-15) << "row " << k;
    }
    const double e = 1e-6;
    for (double t = 0.5; t < 3.5; t += 0.0731) {
        const RigidPose p = m.pose(t), lo = m.pose(t - e), hi = m.pose(t + e);
        EXPECT_NEAR(p.velocity.x(), (hi.displacement.x() - lo.displacement.x()) / (2 * e), 1e-8);
        EXPECT_NEAR(p.acceleration.x(), (hi.velocity.x() - lo.velocity.x()) / (2 * e), 1e-6);
        EXPECT_NEAR(p.angularAcceleration, (hi.angularVelocity - lo.angularVelocity) / (2 * e),
                    1e-6);
        // Away from the natural ends (zero acceleration there), the function's own rates.
        EXPECT_NEAR(p.velocity.x(), 0.1 * std::cos(2.0 * t), 1e-4) << t;
        EXPECT_NEAR(p.acceleration.x(), -0.2 * std::sin(2.0 * t), 2e-3) << t;
    }
    // Continuous across a row: the velocity and acceleration just before and after t = 1 agree;
    // the linear table's velocity jumps there.
    EXPECT_NEAR(m.pose(1.0 - 1e-9).acceleration.x(), m.pose(1.0 + 1e-9).acceleration.x(), 1e-7);
    EXPECT_NEAR(m.pose(1.0 - 1e-9).velocity.x(), m.pose(1.0 + 1e-9).velocity.x(), 1e-7);
    c.table->interpolation = MotionTable::Interpolation::linear;
    const RigidMotion linear(c);
    EXPECT_GT(std::abs(linear.pose(1.0 - 1e-9).velocity.x() - linear.pose(1.0 + 1e-9).velocity.x()),
              1e-4);
}

TEST(RigidMotion, RampStartsFromRestAndReachesTheFullMotion) {
    RigidMotionConfig c = swayAndRoll();
    c.rampTime = 1.3;
    const RigidMotion ramped(c), full(swayAndRoll());
    const Vec3 x0(0.9, 0.05, 0.0);
    Vec3 x, v, a;
    state(ramped, 0.0, x0, x, v, a);
    EXPECT_LT((x - x0).norm(), 1e-15) << "at rest where the case puts it";
    EXPECT_EQ(v, Vec3::Zero());
    // The rates are still the derivatives of the ramped position, inside the ramp and across
    // its end (where r'' jumps, so the acceleration is checked inside only).
    const double e = 1e-5;
    for (double t = 0.05; t < 2.0; t += 0.113) {
        Vec3 xm, vm, am, xp, vp, ap;
        state(ramped, t, x0, x, v, a);
        state(ramped, t - e, x0, xm, vm, am);
        state(ramped, t + e, x0, xp, vp, ap);
        EXPECT_LT((v - (xp - xm) / (2 * e)).norm(), 1e-7) << "t = " << t;
        if (std::abs(t - c.rampTime) > 2 * e) {
            EXPECT_LT((a - (vp - vm) / (2 * e)).norm(), 1e-5) << "t = " << t;
        }
    }
    // Half way, the displacement and angle are half the full motion's.
    const RigidPose half = ramped.pose(0.65), whole = full.pose(0.65);
    EXPECT_NEAR((half.displacement - 0.5 * whole.displacement).norm(), 0.0, 1e-15);
    EXPECT_NEAR(half.angle, 0.5 * whole.angle, 1e-15);
    // From the ramp time on, exactly the full motion.
    for (double t : {1.3, 1.7, 5.0}) {
        const RigidPose p = ramped.pose(t), q = full.pose(t);
        EXPECT_EQ(p.displacement, q.displacement) << t;
        EXPECT_EQ(p.velocity, q.velocity) << t;
        EXPECT_EQ(p.angle, q.angle) << t;
        EXPECT_EQ(p.angularAcceleration, q.angularAcceleration) << t;
    }
}

namespace {
/// A small tank of water rolled by a wall motion, with the given integrator.
CaseConfig rolledTank(const std::string& integrator) {
    CaseConfig c;
    c.control.endTime = 1.0;
    c.control.deltaT = 1e-4;
    c.particles.dimension = 2;
    c.particles.spacing = 0.02;
    c.particles.supportRadius = 0.06;
    c.schemes.integrator = integrator;
    c.physics.eos.stiffness = EquationOfState::stiffnessFor("tait", 1000.0, 20.0, 7.0);
    c.physics.g = Vec3(0.0, -9.81, 0.0);
    ParticleSetSpec water;
    water.name = "water";
    water.positions = fillBox(Vec3(0, 0, 0), Vec3(0.4, 0.2, 0), 0.02, 2);
    ParticleSetSpec tank;
    tank.name = "tank";
    tank.kind = ParticleKind::wall;
    tank.positions =
        boxWalls(Vec3(0, 0, 0), Vec3(0.4, 0.4, 0), 0.02, 3, {true, true, true, false}, 2);
    RigidMotionConfig roll;
    roll.origin = Vec3(0.2, 0.2, 0.0);
    roll.rotation = SinusoidalRotation{0.2, 5.0, 0.0};
    tank.motion = roll;
    c.sets = {water, tank};
    return c;
}
} // namespace

// After a step to t1 the moving walls stand where the motion puts them at t1, with its
// velocity; with leapfrog, the step's closing kick saw the walls at t1 (before the fix its
// evaluation moved them back to t0, the time not yet advanced).
TEST(MovingWalls, AStepLeavesTheWallsAtTheNewTime) {
    for (const std::string integrator : {"symplecticEuler", "leapfrog"}) {
        SCOPED_TRACE(integrator);
        const CaseConfig c = rolledTank(integrator);
        Simulation sim(c);
        const RigidMotion motion(*c.sets[1].motion);
        const auto firstId = static_cast<std::int64_t>(c.sets[0].positions.size());
        const double dt = 2e-4;
        for (int k = 0; k < 3; ++k) sim.step(dt);
        const double t1 = sim.time();
        EXPECT_NEAR(t1, 3 * dt, 1e-15);
        const RigidPose pose = motion.pose(t1);
        const ParticleSet& tank = sim.sets()[1];
        double worst = 0.0, worstV = 0.0;
        for (std::size_t i = 0; i < tank.size(); ++i) {
            Vec3 x, v, a;
            motion.move(pose, c.sets[1].positions[tank.id[i] - firstId], x, v, a);
            worst = std::max(worst, (tank.position(i) - x).norm());
            worstV = std::max(worstV, (tank.velocity(i) - v).norm());
        }
        EXPECT_LT(worst, 1e-15);
        EXPECT_LT(worstV, 1e-15);
        if (integrator != "leapfrog") continue;
        // The closing kick's evaluation was at t1: the wall pressures it extrapolated (from the
        // wall positions and accelerations and the fluid's pressure, not from velocities) are
        // those of a fresh evaluation at t1, bit for bit.
        const std::vector<double> wallPressure = sim.sets()[1].p, density = sim.sets()[0].rho;
        sim.start(t1);
        EXPECT_EQ(sim.sets()[0].rho, density);
        EXPECT_EQ(sim.sets()[1].p, wallPressure);
    }
}
