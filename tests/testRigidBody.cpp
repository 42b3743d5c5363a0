// Rigid bodies moved by the fluid (motion: {rigidBody: ...}, motion/RigidBody.hpp), end to end:
// sphFoam runs of short, coarse 2D cases, each check with its reference and tolerance.
//   - no fluid near the body: free fall with g exactly, and a linear spring at sqrt(k/m);
//   - every degree of freedom constrained: the body does not move, bit for bit;
//   - a box of density 500 floating in water: its draft, and its heave's period;
//   - a neutrally buoyant body at rest in water at rest stays at rest;
//   - a restart continues bitwise;
//   - 3D: a spring pendulum's energy, the principal axes' orientation; a tuned liquid damper.
// The contact with the walls: testRigidBodyContact.cpp.

#include "DampedSineFit.hpp"
#include "RigidBodyCases.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sph;
using namespace sph::test; // the rigid-body cases' helpers (RigidBodyCases.hpp) and CaseFixture's

// The body falls in vacuum (the water 1 m away): y = y0 - g t^2 / 2 exactly, but for round-off,
// with leapfrog and verlet (both exact for a constant acceleration); symplectic Euler
// (v += dt a, then x += dt v) gives y0 - g t (t + dt) / 2 at fixed dt, also exactly.
// Tolerance 1e-12 m: 1500 steps of round-off on 0.55 m (1e-16 each). A second body beside it
// (its mass, centre and inertia given, thrown at 0.5 m/s along x) falls alike and flies on
// along x at its speed: several bodies, each its own wall set.
TEST(RigidBodyNoFluid, FreeFallIsExact) {
    const std::string body = "body:\n"
                             "  type: wall\n"
                             "  motion:\n"
                             "    rigidBody:\n"
                             "      density: 500\n"
                             "  shapes:\n"
                             "    - box: {min: [1.0, 0.5], max: [1.1, 0.6]}\n"
                             "thrown:\n"
                             "  type: wall\n"
                             "  motion:\n"
                             "    rigidBody:\n"
                             "      mass: 9\n"
                             "      centreOfMass: [1.25, 0.3]\n"
                             "      momentOfInertia: 0.1\n"
                             "      velocity: [0.5, 0]\n"
                             "  shapes:\n"
                             "    - box: {min: [1.2, 0.25], max: [1.3, 0.35]}\n";
    const double dt = 2e-4;
    for (const std::string integrator : {"leapfrog", "verlet", "symplecticEuler"}) {
        const fs::path dir = makeCase("rigidFall", farWater + body,
                                      "startTime: 0\nendTime: 0.3\ndeltaT: 2.0e-4\n"
                                      "adjustTimeStep: no\nwriteControl: adjustableRunTime\n"
                                      "writeInterval: 0.1\n",
                                      integrator, "domain: {min: [-0.2, -1], max: [1.5, 1]}\n");
        ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
        for (const std::string time : {"0.1", "0.2", "0.3"}) {
            const double t = std::stod(time);
            const double exact = integrator == "symplecticEuler" ? 0.55 - g * t * (t + dt) / 2
                                                                 : 0.55 - g * t * t / 2;
            const Vec3 x = stateVector(dir / time / "rigidBodies", "centre");
            EXPECT_NEAR(x.y(), exact, 1e-12) << integrator << " at " << time;
            EXPECT_EQ(x.x(), 1.05) << integrator; // exactly: no horizontal force
            const Vec3 v = stateVector(dir / time / "rigidBodies", "velocity");
            EXPECT_NEAR(v.y(), -g * t, 1e-12) << integrator;
            const Vec3 x2 = stateVector(dir / time / "rigidBodies", "centre", "thrown");
            EXPECT_NEAR(x2.y(), exact - 0.25, 1e-12) << integrator;
            EXPECT_NEAR(x2.x(), 1.25 + 0.5 * t, 1e-12) << integrator;
        }
        EXPECT_TRUE(fs::exists(dir / "postProcessing/thrown/0/rigidBody.dat"));
        fs::remove_all(dir);
    }
}

// A linear spring (linearSpring restraint, k = 500 N/m, restLength 0.5 m) pulls the body
// (m = 5 kg, from density 500 and its 0.1 m x 0.1 m box), released 0.05 m from the spring's
// rest, along x only (a line constraint: gravity taken out). Reference: the damped oscillator
// m x'' = -k x - c x', x(0) = A, x'(0) = 0:
//   x = A exp(-l t) (cos(w t) + l / w sin(w t)),  l = c / (2 m),  w = sqrt(k/m - l^2)
// Undamped w = sqrt(k/m) = 10 rad/s. Tolerance over 2 periods (w t = 13 rad, dt = 2e-4 s):
// undamped 1e-6 m, leapfrog's phase error (w dt)^2 w t / 24 = 2e-6 rad (1e-7 m on 0.05 m);
// damped 2e-5 m: the damper reads the velocity half a step old (the loads are taken before
// leapfrog's closing kick, as the fluid's viscous forces are), an effective mass m - c dt / 2,
// a phase error c dt w t / (4 m) = 2.6e-4 rad, 1.3e-5 m (measured 8.9e-6 m).
TEST(RigidBodyNoFluid, LinearSpringOscillatesAtSqrtKOverM) {
    for (const double c : {0.0, 2.0}) {
        const std::string body =
            "body:\n"
            "  type: wall\n"
            "  motion:\n"
            "    rigidBody:\n"
            "      density: 500\n"
            "      constraints:\n"
            "        alongX: {sixDoFRigidBodyMotionConstraint: line, direction: [1, 0]}\n"
            "      restraints:\n"
            "        spring:\n"
            "          sixDoFRigidBodyMotionRestraint: linearSpring\n"
            "          anchor: [0.5, 0.55]\n"
            "          refAttachmentPt: [1.05, 0.55]\n"
            "          stiffness: 500\n"
            "          damping: " +
            std::to_string(c) +
            "\n"
            "          restLength: 0.5\n"
            "  shapes:\n"
            "    - box: {min: [1.0, 0.5], max: [1.1, 0.6]}\n";
        // the spring is 0.55 m long at t = 0, 0.05 m beyond its rest length
        const fs::path dir = makeCase("rigidSpring", farWater + body,
                                      "startTime: 0\nendTime: 1.3\ndeltaT: 2.0e-4\n"
                                      "adjustTimeStep: no\nwriteControl: adjustableRunTime\n"
                                      "writeInterval: 1.3\n",
                                      "leapfrog");
        ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
        const auto rows = bodyRows(dir, "body");
        ASSERT_GT(rows.size(), 6000u);
        const double m = 5.0, k = 500.0, A = 0.05, l = c / (2 * m), w = std::sqrt(k / m - l * l);
        double worst = 0.0;
        for (const auto& r : rows) {
            const double t = r[0];
            const double x =
                1.0 + A * std::exp(-l * t) * (std::cos(w * t) + l / w * std::sin(w * t));
            worst = std::max(worst, std::abs(r[1] - x));
            ASSERT_EQ(r[2], 0.55); // the line constraint: no vertical motion at all
        }
        EXPECT_LT(worst, c == 0.0 ? 1e-6 : 2e-5) << "damping " << c;
        std::cout << "damping " << c << ": largest error " << worst << " m\n";
        fs::remove_all(dir);
    }
}

// The spring's anchor shaken (anchorMotion: a prescribed translation, y = Y sin(w t), Y = 1 cm,
// w = 8 rad/s) under the body of the spring test (m = 5 kg, k = 500 N/m, c = 5 N s/m: w_n = 10
// rad/s, damping ratio 0.05), its damper on the velocity relative to the anchor. Reference:
// the steady response of a base-excited oscillator, amplitude X = Y sqrt(1 + (2 z r)^2) /
// sqrt((1 - r^2)^2 + (2 z r)^2), r = w / w_n: 2.7204 Y. Its amplitude at w fitted over 12 to
// 16 s (sin and cos at w and at w_n, what is left of the start, e^-6 of it), within 0.5 %:
// the damper's velocity half a step old (c dt / (4 m) = 1.3e-4 of the frequency, a shift of
// 1.7e-3 in X at r = 0.8 where dX/dr X = 4.4) and leapfrog's (w dt)^2 / 24 = 1e-6.
TEST(RigidBodyNoFluid, ShakenAnchorGivesTheBaseExcitedResponse) {
    const std::string body = "body:\n"
                             "  type: wall\n"
                             "  motion:\n"
                             "    rigidBody:\n"
                             "      density: 500\n"
                             "      constraints:\n"
                             "        alongX: {sixDoFRigidBodyMotionConstraint: line, direction: "
                             "[1, 0]}\n"
                             "      restraints:\n"
                             "        spring:\n"
                             "          sixDoFRigidBodyMotionRestraint: linearSpring\n"
                             "          anchor: [0.5, 0.55]\n"
                             "          refAttachmentPt: [1.05, 0.55]\n"
                             "          stiffness: 500\n"
                             "          damping: 5\n"
                             "          restLength: 0.55\n"
                             "          anchorMotion: {translation: {amplitude: [0.01, 0], omega: "
                             "8}}\n"
                             "  shapes:\n"
                             "    - box: {min: [1.0, 0.5], max: [1.1, 0.6]}\n";
    const fs::path dir = makeCase("rigidShaken", farWater + body,
                                  "startTime: 0\nendTime: 16\ndeltaT: 5.0e-4\n"
                                  "adjustTimeStep: no\nwriteControl: adjustableRunTime\n"
                                  "writeInterval: 16\n",
                                  "leapfrog");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const double w = 8.0, wn = 10.0, Y = 0.01, z = 5.0 / (2.0 * std::sqrt(500.0 * 5.0)), r = w / wn;
    const double X = Y * std::sqrt(1 + std::pow(2 * z * r, 2)) /
                     std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * z * r, 2));
    Eigen::Matrix<double, 5, 5> normal = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
    for (const auto& row : bodyRows(dir, "body")) {
        const double t = row[0];
        if (t < 12.0) continue;
        Eigen::Matrix<double, 5, 1> basis;
        basis << 1.0, std::sin(w * t), std::cos(w * t), std::sin(wn * t), std::cos(wn * t);
        normal += basis * basis.transpose();
        rhs += basis * row[1];
    }
    const Eigen::Matrix<double, 5, 1> c = normal.ldlt().solve(rhs);
    const double amplitude = std::hypot(c[1], c[2]);
    EXPECT_NEAR(c[0], 1.05, 1e-4); // about the spring's rest
    EXPECT_NEAR(amplitude / X, 1.0, 0.005) << amplitude << " against " << X;
    std::cout << "response " << amplitude / Y << " Y against " << X / Y << " Y\n";
    fs::remove_all(dir);
}

// A dam break hits a box held by constraints in every degree of freedom (point: no
// translation; orientation: no rotation): it must not move at all, bit for bit, while the
// water's force on it is far from zero.
TEST(RigidBodyConstrained, FixedBodyDoesNotMove) {
    const std::string particles =
        "water:\n"
        "  type: fluid\n"
        "  initialPressure: hydrostatic\n"
        "  shapes:\n"
        "    - box: {min: [0, 0], max: [0.2, 0.2]}\n"
        "tank:\n"
        "  type: wall\n"
        "  shapes:\n"
        "    - boxWalls: {min: [0, 0], max: [0.6, 0.4], faces: [xMin, xMax, yMin]}\n"
        "body:\n"
        "  type: wall\n"
        "  motion:\n"
        "    rigidBody:\n"
        "      density: 500\n"
        "      constraints:\n"
        "        fixed: {sixDoFRigidBodyMotionConstraint: point}\n"
        "        noTurn: {sixDoFRigidBodyMotionConstraint: orientation}\n"
        "  shapes:\n"
        "    - box: {min: [0.35, 0.03], max: [0.45, 0.08]}\n";
    const fs::path dir =
        makeCase("rigidFixed", particles,
                 "startTime: 0\nendTime: 0.4\ndeltaT: 1.0e-5\nadjustTimeStep: yes\nmaxCo: 0.25\n"
                 "writeControl: adjustableRunTime\nwriteInterval: 0.2\n");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const std::vector<double> at0 = kinematics(fieldsById(dir / "0", "body"));
    ASSERT_FALSE(at0.empty());
    for (const std::string time : {"0.2", "0.4"}) {
        EXPECT_TRUE(bitwiseEqual(kinematics(fieldsById(dir / time, "body")), at0)) << time;
        for (const std::string key : {"centre", "orientation", "velocity", "angularVelocity"})
            EXPECT_EQ(stateLine(dir / time / "rigidBodies", key),
                      stateLine(dir / "0" / "rigidBodies", key))
                << time;
    }
    // The surge reached it: the water's force on it (the restart file's fluidForce) is not
    // nothing, the weight of 1 mm of water on it at least.
    EXPECT_GT(stateVector(dir / "0.4" / "rigidBodies", "fluidForce").norm(), 1.0);
    fs::remove_all(dir);
}

// tutorials/floatingBox: a box 0.1 m x 0.1 m (B x H) of density 500 released at rest with its
// bottom on water 0.3 m deep, in a tank 2 m long, heave only. Run once for both tests (4 s).
class FloatingBox : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new fs::path(copyCaseForThisTestSuite());
        ok_ = runSolver(SPH_SOLVER, *dir_, *dir_ / "log") == 0;
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
    }
    static fs::path copyCaseForThisTestSuite() {
        const fs::path dir =
            fs::temp_directory_path() / ("sphFoam-floatingBox-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        sph::test::copyCase(SPH_SOURCE_DIR "/tutorials/floatingBox", dir);
        return dir;
    }
    static inline fs::path* dir_ = nullptr;
    static inline bool ok_ = false;
    static constexpr double rho = 1000.0, B = 0.1, H = 0.1, m = 500.0 * B * H; // kg per m
};

// It settles with half its height immersed. Its draft d is the water level less the mean
// height of its bottom over 1 to 4 s (after the first swings, 4.5 cm at release, are below
// 1 cm); the level from the water's volume, which the box displaces: L h = L h0 + B d, h0 the
// level at t = 0 (the gauges', after the hydrostatic start's compression), so d = (h0 - bottom)
// / (1 - B / L). (The gauges near the tank's ends, at the antinodes of the sloshing the drop
// sets off, give the same within 0.5 % of H, less steadily.) Reference: Archimedes, rho B d = m,
// d = H/2; tolerance 2 % of H, the issue's. Measured -0.94 %: the mean over 3 s of what still
// swings (the box's heave and the tank's sloshing), from -1.8 % to -0.2 % with the window.
TEST_F(FloatingBox, SettlesWithHalfItsHeightImmersed) {
    ASSERT_TRUE(ok_) << readText(*dir_ / "log");
    const auto rows = bodyRows(*dir_, "box");
    const auto gauges = readColumns(*dir_ / "postProcessing/gauges/0/height");
    ASSERT_FALSE(gauges.empty());
    ASSERT_EQ(gauges[0][0], 0.0);
    const double h0 = 0.5 * (gauges[0][1] + gauges[0][2]), L = 2.0;
    double y = 0.0;
    int n = 0;
    for (const auto& r : rows)
        if (r[0] > 1.0) y += r[2], ++n;
    ASSERT_GT(n, 1000);
    const double draft = (h0 - (y / n - H / 2)) / (1.0 - B / L);
    EXPECT_NEAR(draft, H / 2, 0.02 * H) << "draft " << draft;
    std::cout << "draft " << draft << " m: " << 100 * (draft - H / 2) / H << " % of H\n";
}

// Its heave decays with the period of the linear spring-mass system
//   (m + a33) z'' + b z' + k z = 0,  k = rho g B (the buoyancy's stiffness per m of depth)
//   w_d = sqrt(w_n^2 - l^2),  w_n = sqrt(k / (m + a33)),  l = b / (2 (m + a33))
// with the added mass a33 and damping b measured consistently: the same box forced in heave
// (z = A sin(w t), A = 1 cm) at the frequency of the decay, in the same tank, by a prescribed
// motion; the water's force on it (the forces function object's) has the part in phase with z,
// (a33 w^2 - k) A, and the part in phase with z', -b w A. The decay's w_d is the damped sine
// fitted to the box's height over its first two periods (0.05 to 1.3 s, before the waves it
// radiates come back from the tank's ends). Tolerance 5 %, the issue's. For comparison, the
// high-frequency limit a33 = 1.51 rho pi B^2 / 8 (half the square double body's, DNV-RP-C205)
// gives a period 10 % longer than measured: a heaving section's added mass depends on the
// frequency, and the forced run finds it below that limit here (0.85 rho B T at w^2 B / (2 g)
// = 0.55).
TEST_F(FloatingBox, HeaveDecaysWithTheSpringMassPeriod) {
    ASSERT_TRUE(ok_) << readText(*dir_ / "log");
    const double k = rho * g * B;
    std::vector<double> tFit, yFit;
    for (const auto& r : bodyRows(*dir_, "box"))
        if (r[0] > 0.05 && r[0] < 1.3) {
            tFit.push_back(r[0]);
            yFit.push_back(r[2]);
        }
    const sph::test::DampedSine decay = sph::test::fitDampedSine(tFit, yFit, 10.0, 0.05);

    // The forced run: the box at its draft (bottom at 0.25 m, the water around it), moved by
    // z = A sin(w t) after a ramp of 0.3 s; the force sampled every 10 steps, fitted from 0.6 s.
    const fs::path forced = *dir_ / "forced";
    fs::remove_all(forced);
    sph::test::copyCase(*dir_, forced);
    const double A = 0.01, w = decay.omega;
    std::ofstream(forced / "0/particles.yaml")
        << "water:\n"
           "  type: fluid\n"
           "  initialPressure: hydrostatic\n"
           "  shapes:\n"
           "    - fill:\n"
           "        inside: [box: {min: [0, 0], max: [2.0, 0.3]}]\n"
           "        subtract: [box: {min: [0.95, 0.25], max: [1.05, 0.35]}]\n"
           "tank:\n"
           "  type: wall\n"
           "  shapes:\n"
           "    - boxWalls: {min: [0, 0], max: [2.0, 0.6], faces: [xMin, xMax, yMin]}\n"
           "box:\n"
           "  type: wall\n"
           "  motion:\n"
           "    translation: {amplitude: [0, "
        << A << "], omega: " << w
        << "}\n"
           "    rampTime: 0.3\n"
           "  shapes:\n"
           "    - box: {min: [0.95, 0.25], max: [1.05, 0.35]}\n";
    replaceInFile(forced / "system/controlDict.yaml", "\nendTime: [^ \n]+", "\nendTime: 2");
    replaceInFile(forced / "system/controlDict.yaml", "\nwriteInterval: 0.1", "\nwriteInterval: 1");
    ASSERT_EQ(runSolver(SPH_SOLVER, forced, forced / "log"), 0) << readText(forced / "log");
    // F_y = c0 + c1 t + Fs sin(w t) + Fc cos(w t), least squares over whole periods from 0.6 s
    const auto force = readColumns(forced / "postProcessing/boxForce/0/force.dat");
    const double t0 = 0.6, periods = std::floor((2.0 - t0) * w / (2 * std::numbers::pi));
    const double t1 = t0 + periods * 2 * std::numbers::pi / w;
    Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for (const auto& r : force) {
        if (r[0] < t0 || r[0] > t1) continue;
        const Eigen::Vector4d basis(1.0, r[0], std::sin(w * r[0]), std::cos(w * r[0]));
        normal += basis * basis.transpose();
        rhs += basis * r[2];
    }
    const Eigen::Vector4d c = normal.ldlt().solve(rhs);
    const double a33 = (c[2] / A + k) / (w * w), b = -c[3] / (w * A);
    const double wn = std::sqrt(k / (m + a33)), l = b / (2 * (m + a33));
    const double wd = std::sqrt(wn * wn - l * l);
    std::cout << "free decay: w_d " << decay.omega << " rad/s, decay rate " << decay.lambda
              << " 1/s; forced at it: a33 " << a33 << " kg/m (" << a33 / (rho * B * H / 2)
              << " rho B T), b " << b << " kg/(m s): w_d " << wd << " rad/s, decay rate " << l
              << " 1/s\n";
    EXPECT_GT(a33, 0.0);
    EXPECT_NEAR(decay.omega / wd, 1.0, 0.05);
}

// A box of the water's density (1000 kg/m^3) in the middle of a tank of water at rest, with the
// hydrostatic start, free in all three degrees of freedom: it stays at rest, its speed below
// 1 mm/s over 2 s (the bound; measured 0.65 mm/s at most, the tank's own acoustic and
// sloshing motion about it). c0 = 50 m/s: the hydrostatic start compresses each column of water
// by g H / c0^2 (0.5 % at c0 = 25 m/s), the gap the body fills with it, which sets the water
// above the body 0.24 mm into it at c0 = 25 m/s: a start-up push that reaches 1.2 mm/s in the
// first 3 ms there (0.16 mm/s at c0 = 50 m/s), before the pressure relaxes.
TEST(RigidBodyInWater, NeutrallyBuoyantBodyStaysAtRest) {
    const std::string particles = "water:\n"
                                  "  type: fluid\n"
                                  "  initialPressure: hydrostatic\n"
                                  "  shapes:\n"
                                  "    - fill:\n"
                                  "        inside: [box: {min: [0, 0], max: [0.6, 0.3]}]\n"
                                  "        subtract: [box: {min: [0.25, 0.1], max: [0.35, 0.2]}]\n"
                                  "tank:\n"
                                  "  type: wall\n"
                                  "  shapes:\n"
                                  "    - boxWalls: {min: [0, 0], max: [0.6, 0.5], faces: [xMin, "
                                  "xMax, yMin]}\n"
                                  "body:\n"
                                  "  type: wall\n"
                                  "  motion:\n"
                                  "    rigidBody:\n"
                                  "      density: 1000\n"
                                  "  shapes:\n"
                                  "    - box: {min: [0.25, 0.1], max: [0.35, 0.2]}\n";
    const fs::path dir = makeCase("rigidNeutral", particles,
                                  "startTime: 0\nendTime: 2\ndeltaT: 1.0e-5\nadjustTimeStep: yes\n"
                                  "maxCo: 0.25\nwriteControl: adjustableRunTime\n"
                                  "writeInterval: 1\n");
    replaceInFile(dir / "constant/physicalProperties.yaml", "c0: 25", "c0: 50");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const auto rows = bodyRows(dir, "body");
    ASSERT_GT(rows.size(), 1000u);
    EXPECT_NEAR(rows.back()[0], 2.0, 1e-9);
    double fastest = 0.0, turning = 0.0;
    for (const auto& r : rows) {
        fastest = std::max(fastest, std::hypot(r[8], r[9]));
        turning = std::max(turning, std::abs(r[13]));
    }
    EXPECT_LT(fastest, 1e-3);
    // its rotation too: a point on its corner, 7 cm from its centre, below 1 mm/s
    EXPECT_LT(turning * 0.0707, 1e-3);
    std::cout << "fastest " << fastest << " m/s, turning at most " << turning << " rad/s\n";
    fs::remove_all(dir);
}

// A restart from a written time continues bitwise: tutorials/floatingBox to 0.2 s, and the
// same stopped at 0.1 s and restarted (startFrom latestTime): at 0.2 s the water, the box's
// particles and the box's state (its rigidBodies file, every number to 17 digits) are the same.
TEST(RigidBodyRestart, ContinuesBitwise) {
    const fs::path whole = copyCaseForThisTest(SPH_SOURCE_DIR "/tutorials/floatingBox", "whole");
    const fs::path part = whole.string() + "-restarted";
    ASSERT_NO_FATAL_FAILURE(expectRestartBitwise(whole, part, "0.1", "0.2"));
    // A time directory without the bodies' file is skipped, the log naming it and why, as one
    // with a set's file missing: the restart goes on from the one before.
    fs::remove(part / "0.2/rigidBodies");
    replaceInFile(part / "system/controlDict.yaml", "\nendTime: [^ \n]+", "\nendTime: 0.2");
    ASSERT_EQ(runSolver(SPH_SOLVER, part, part / "log3"), 0) << readText(part / "log3");
    const std::string log3 = readText(part / "log3");
    EXPECT_NE(log3.find("skipping time directory 0.2: "), std::string::npos) << log3;
    EXPECT_NE(log3.find("0.2/rigidBodies: missing"), std::string::npos) << log3;
    EXPECT_NE(log3.find("restarting from time 0.1\n"), std::string::npos) << log3;
    EXPECT_EQ(readText(part / "0.2/rigidBodies"), readText(whole / "0.2/rigidBodies"));
    fs::remove_all(whole);
    fs::remove_all(part);
}

namespace {
/// cases/hydrostaticTank3D's small tank of water and, 1 m from it, a 0.1 m box (set `body`,
/// its rigidBody's mass and inertia the lines `rigidBody`) hung from (1.05, 1.05, 1.0) by a
/// linearSpring (k = 100 N/m, L0 = 0.3 m, no damping) at its point `attachment`; run at
/// dt = 1e-4 s to `endTime`, written there. Its directory.
fs::path hungBox3D(const std::string& tag, const std::string& rigidBody,
                   const std::string& attachment, const std::string& endTime,
                   const std::string& integrator = "") {
    const fs::path dir = copyCaseForThisTest(SPH_SOURCE_DIR "/cases/hydrostaticTank3D", tag);
    std::ofstream(dir / "0/particles.yaml")
        << "water:\n"
           "  type: fluid\n"
           "  initialPressure: hydrostatic\n"
           "  shapes:\n"
           "    - box: {min: [0, 0, 0], max: [0.1, 0.1, 0.06]}\n"
           "tank:\n"
           "  type: wall\n"
           "  shapes:\n"
           "    - boxWalls: {min: [0, 0, 0], max: [0.1, 0.1, 0.1], faces: [xMin, xMax, yMin, "
           "yMax, zMin]}\n"
           "body:\n"
           "  type: wall\n"
           "  motion:\n"
           "    rigidBody:\n" +
               rigidBody +
               "      restraints:\n"
               "        spring:\n"
               "          sixDoFRigidBodyMotionRestraint: linearSpring\n"
               "          anchor: [1.05, 1.05, 1.0]\n"
               "          refAttachmentPt: " +
               attachment +
               "\n"
               "          stiffness: 100\n"
               "          restLength: 0.3\n"
               "  shapes:\n"
               "    - box: {min: [1.0, 1.0, 0.5], max: [1.1, 1.1, 0.6]}\n";
    std::ofstream(dir / "system/controlDict.yaml")
        << "application: sphFoam\nstartTime: 0\nendTime: " << endTime
        << "\ndeltaT: 1.0e-4\nadjustTimeStep: no\nwriteControl: adjustableRunTime\n"
           "writeInterval: "
        << endTime << "\n";
    if (!integrator.empty())
        replaceInFile(dir / "system/sphSchemes.yaml", "integrator: symplecticEuler",
                      "integrator: " + integrator);
    std::ofstream(dir / "constant/particleProperties.yaml", std::ios::app)
        << "domain: {min: [-0.5, -0.5, -1], max: [2, 2, 2]}\n";
    EXPECT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    return dir;
}
} // namespace

// 3D, no fluid near it: a box (0.1 m, density 500: m = 0.5 kg, I = m (0.1^2 + 0.1^2) / 12 about
// each axis) hangs from a linear spring (k = 100 N/m, no damping) fixed to one of its top
// corners, released 0.106 m beyond the spring's rest length off its line of action: it bounces,
// swings and turns about all three axes. Reference: its energy, 1/2 m V^2 + 1/2 w . I w + m g z
// + 1/2 k (L - L0)^2, is conserved (a spring's moment of the wrong sign or arm, a rotation
// applied about the wrong axes or a quaternion product in the wrong order break it at once);
// tolerance 1e-5 of the spring's energy at release over 1 s (leapfrog's energy error stays
// within (w dt)^2 = 2e-6 of it at dt = 1e-4 s, w = sqrt(k/m) = 14 rad/s; the file's 10 digits).
TEST(RigidBodyNoFluid, ThreeDimensionalSpringPendulumKeepsItsEnergy) {
    const fs::path dir =
        hungBox3D("rb3D", "      density: 500\n", "[1.1, 1.1, 0.6]", "1", "leapfrog");
    const auto rows = bodyRows(dir, "body");
    ASSERT_GT(rows.size(), 9000u);
    const double m = 0.5, I = m * 0.02 / 12.0, k = 100.0, L0 = 0.3;
    const Vec3 anchor(1.05, 1.05, 1.0), ref(1.1, 1.1, 0.6), X0(1.05, 1.05, 0.55);
    const auto energy = [&](const std::vector<double>& r) {
        const Vec3 X(r[1], r[2], r[3]), V(r[8], r[9], r[10]), w(r[11], r[12], r[13]);
        const Eigen::Quaterniond q(r[4], r[5], r[6], r[7]);
        const double L = (X + q.normalized() * (ref - X0) - anchor).norm();
        return 0.5 * m * V.squaredNorm() + 0.5 * I * w.squaredNorm() + m * g * X.z() +
               0.5 * k * (L - L0) * (L - L0);
    };
    const double E0 = energy(rows.front()), spring0 = 0.5 * k * std::pow(0.406202 - L0, 2);
    double worst = 0.0, turned = 0.0;
    for (const auto& r : rows) {
        worst = std::max(worst, std::abs(energy(r) - E0));
        turned = std::max(turned, std::abs(r[4]) < 1.0 ? 2.0 * std::acos(std::abs(r[4])) : 0.0);
    }
    EXPECT_LT(worst, 1e-5 * spring0);
    EXPECT_GT(turned, 0.1); // it did turn, by more than 0.1 rad
    std::cout << "energy kept within " << worst / spring0 << " of the spring's at release; "
              << "turned by up to " << turned << " rad\n";
    fs::remove_all(dir);
}

// OpenFOAM's orientation gives the principal axes of momentOfInertia: a body whose axes are
// turned a quarter about z (its x along global y) with moments [Ia, Ib, Ic] is the body with
// moments [Ib, Ia, Ic] along the global axes. The hung box, its spring off the corner so that
// it tumbles, in both to the last bit (the inertia Q I_b Q^T is exact for this Q).
TEST(RigidBodyNoFluid, OrientationTurnsThePrincipalAxesOfTheMomentsOfInertia) {
    const std::string given = "      mass: 0.5\n      centreOfMass: [1.05, 1.05, 0.55]\n";
    const auto run = [&](const std::string& tag, const std::string& inertia) {
        return hungBox3D("orientation-" + tag, given + inertia, "[1.1, 1.08, 0.6]", "0.3");
    };
    const fs::path turned = run("turned", "      momentOfInertia: [0.001, 0.002, 0.003]\n"
                                          "      orientation: [0, -1, 0, 1, 0, 0, 0, 0, 1]\n");
    const fs::path global = run("global", "      momentOfInertia: [0.002, 0.001, 0.003]\n");
    const auto a = bodyRows(turned, "body"), b = bodyRows(global, "body");
    ASSERT_GT(a.size(), 2900u);
    EXPECT_EQ(a, b); // every step, to the file's 10 digits
    EXPECT_EQ(readText(turned / "0.3/rigidBodies"), readText(global / "0.3/rigidBodies"))
        << "the state at 0.3 s to 17 digits";
    // And it tumbles: the spring at a corner turns it about more than one axis.
    const auto& last = a.back();
    EXPECT_GT(std::abs(last[11]) + std::abs(last[12]), 0.1) << "omega x, y [rad/s]";
    const fs::path unturned = run("unturned", "      momentOfInertia: [0.001, 0.002, 0.003]\n");
    EXPECT_NE(bodyRows(unturned, "body"), a) << "the orientation changes the motion";
    for (const fs::path& d : {turned, global, unturned}) fs::remove_all(d);
}

namespace {
/// The frequencies and decay rates [rad/s, 1/s] of the two damped sines that best make up
/// x(t) (Prony's method): x resampled every `dt`, its mean taken out, the linear prediction
/// u_n = a1 u_n-1 + ... + a4 u_n-4 fitted by least squares, and the roots z = exp((-l + i w)
/// dt) of z^4 - a1 z^3 - ... - a4.
std::vector<std::pair<double, double>> twoDampedSines(const std::vector<double>& t,
                                                      const std::vector<double>& x, double dt) {
    std::vector<double> u;
    for (double s = t.front(); s <= t.back(); s += dt) {
        const auto k = std::upper_bound(t.begin(), t.end(), s) - t.begin();
        const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(k), 1, t.size() - 1);
        const double f = (s - t[i - 1]) / (t[i] - t[i - 1]);
        u.push_back((1 - f) * x[i - 1] + f * x[i]);
    }
    double mean = 0.0;
    for (const double v : u) mean += v / static_cast<double>(u.size());
    for (double& v : u) v -= mean;
    Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for (std::size_t n = 4; n < u.size(); ++n) {
        const Eigen::Vector4d past(u[n - 1], u[n - 2], u[n - 3], u[n - 4]);
        normal += past * past.transpose();
        rhs += past * u[n];
    }
    const Eigen::Vector4d a = normal.ldlt().solve(rhs);
    // the roots of p(z) = z^4 - a1 z^3 - a2 z^2 - a3 z - a4 (Durand-Kerner iteration)
    const auto p = [&](std::complex<double> z) {
        return (((z - a[0]) * z - a[1]) * z - a[2]) * z - a[3];
    };
    std::array<std::complex<double>, 4> z;
    for (std::size_t k = 0; k < 4; ++k) z[k] = std::pow(std::complex<double>(0.4, 0.9), k);
    for (int iteration = 0; iteration < 500; ++iteration)
        for (std::size_t k = 0; k < 4; ++k) {
            std::complex<double> d = 1.0;
            for (std::size_t j = 0; j < 4; ++j)
                if (j != k) d *= z[k] - z[j];
            z[k] -= p(z[k]) / d;
        }
    std::vector<std::pair<double, double>> out;
    for (const std::complex<double> zk : z)
        if (std::arg(zk) > 0.0) out.emplace_back(std::arg(zk) / dt, -std::log(std::abs(zk)) / dt);
    std::sort(out.begin(), out.end());
    return out;
}
} // namespace

// tutorials/tunedLiquidDamper: a tank (0.4 m, water 0.1 m deep, m_w = 40 kg/m) on a structure
// of 140 kg/m and a spring tuned to the first sloshing mode, released 5 mm out: the motion has
// the two frequencies of a structure with a tuned absorber. Reference: linear theory, the
// tank's equivalent mechanical model (Graham & Rodriguez 1952; Ibrahim, Liquid sloshing
// dynamics, 2005, ch. 4): each odd sloshing mode n a mass m_n = m_w 8 tanh(k_n h) / (n^3 pi^3
// h / L) on a spring m_n w_n^2 (w_n^2 = g k_n tanh(k_n h), k_n = n pi / L) fixed to the tank,
// the rest of the water rigid with it; n = 1, 3, 5. Its two lowest frequencies, 6.03 and 9.07
// rad/s, against the two damped sines of the tank's x(t) over 10 s. Tolerance 10 % in frequency,
// the (measured +0.9 % and +0.5 %: the sloshing at h/dp = 10 runs a little fast).
TEST(RigidBodyInWater, TunedLiquidDamperHasTheTwoFrequenciesOfLinearTheory) {
    const fs::path dir = copyCaseForThisTest(SPH_SOURCE_DIR "/tutorials/tunedLiquidDamper", "tld");
    replaceInFile(dir / "system/controlDict.yaml", "\nwriteInterval: [^ \n]+",
                  "\nwriteInterval: 5");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    std::vector<double> t, x;
    for (const auto& r : bodyRows(dir, "tank")) {
        t.push_back(r[0]);
        x.push_back(r[1]);
    }
    ASSERT_NEAR(t.back(), 10.0, 1e-9);
    const auto measured = twoDampedSines(t, x, 0.02);
    ASSERT_EQ(measured.size(), 2u);

    const double L = 0.4, h = 0.1, rho = 1000.0, mw = rho * L * h, Ms = 140.0, ks = 9094.92;
    // With the sloshing masses' motions eliminated, the frequencies w^2 = q are the roots of
    //   f(q) = ks - q (Ms + m_w - sum m_n) - q sum m_n w_n^2 / (w_n^2 - q)
    // one below w_1^2 and one between w_1^2 and w_3^2 (f falls from each pole to the next).
    std::array<double, 3> mn{}, wn2{};
    for (std::size_t i = 0; i < 3; ++i) {
        const int n = 2 * static_cast<int>(i) + 1;
        const double kn = n * std::numbers::pi / L, th = std::tanh(kn * h);
        mn[i] = mw * 8.0 * th / (n * n * n * std::pow(std::numbers::pi, 3) * h / L);
        wn2[i] = g * kn * th;
    }
    const auto f = [&](double q) {
        double v = ks - q * (Ms + mw - mn[0] - mn[1] - mn[2]);
        for (std::size_t i = 0; i < 3; ++i) v -= q * mn[i] * wn2[i] / (wn2[i] - q);
        return v;
    };
    const auto root = [&](double lo, double hi) { // f(lo) > 0 > f(hi)
        for (int k = 0; k < 200; ++k) {
            const double mid = 0.5 * (lo + hi);
            (f(mid) > 0.0 ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    };
    const double eps = 1e-9 * wn2[0];
    const double wa = std::sqrt(root(0.0, wn2[0] - eps)),
                 wb = std::sqrt(root(wn2[0] + eps, wn2[1] - eps));
    std::cout << "measured " << measured[0].first << " and " << measured[1].first
              << " rad/s (decay rates " << measured[0].second << ", " << measured[1].second
              << " 1/s); linear theory " << wa << " and " << wb << " rad/s\n";
    EXPECT_NEAR(measured[0].first / wa, 1.0, 0.10);
    EXPECT_NEAR(measured[1].first / wb, 1.0, 0.10);

    // The forces function object in the tank's frame (CofR moving with it) measures what moves
    // the tank: its force and its moment about the tank's centre of mass are the body's (its
    // spring pulls at the centre, so the body's moment is the water's), to the files' digits
    // (8 and 10; the sums run in another order). About the centre where it was at t = 0, the
    // moment would be off by the sway times the water's weight, 5 mm x 392 N = 2 N m.
    const auto force = readColumns(dir / "postProcessing/tankForce/0/force.dat");
    const auto moment = readColumns(dir / "postProcessing/tankForce/0/moment.dat");
    const auto body = bodyRows(dir, "tank");
    ASSERT_EQ(force.size(), moment.size());
    ASSERT_GT(force.size(), 1000u);
    std::size_t k = 0, compared = 0;
    for (std::size_t i = 0; i < force.size(); ++i) {
        while (k < body.size() && body[k][0] < force[i][0] - 1e-7) ++k;
        ASSERT_LT(k, body.size());
        ASSERT_NEAR(body[k][0], force[i][0], 1e-7);
        EXPECT_NEAR(force[i][1], body[k][20], 1e-6 * std::abs(body[k][21]) + 1e-6) << force[i][0];
        EXPECT_NEAR(force[i][2], body[k][21], 1e-6 * std::abs(body[k][21]) + 1e-6) << force[i][0];
        EXPECT_NEAR(moment[i][3], body[k][19], 1e-6 * std::abs(body[k][21]) + 1e-6) << force[i][0];
        ++compared;
    }
    EXPECT_EQ(compared, force.size());
    fs::remove_all(dir);
}
