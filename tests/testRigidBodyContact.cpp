// Rigid bodies' contact with the walls (motion/Contact.hpp), end to end: sphFoam runs of short,
// coarse 2D cases, each check with its reference and tolerance: a dropped box's rebound and
// rest, a sliding box's stopping distance, a box dragged by a moving belt, two boxes stacked, a
// bad contact entry, the dam-break tutorial's box against the far wall, and a restart in
// contact.

#include "RigidBodyCases.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sph;
using namespace sph::test;

// Contact with the walls (motion/Contact.hpp), no fluid near: a floor of wall particles 3
// layers deep, its face at y = 0, on the case's lattice as the bodies' particles are.
namespace {
const std::string contactFloor = "floor:\n"
                                 "  type: wall\n"
                                 "  shapes:\n"
                                 "    - box: {min: [0.8, -0.03], max: [1.6, 0]}\n";
std::string contactControl(const std::string& endTime) {
    return "startTime: 0\nendTime: " + endTime +
           "\ndeltaT: 1.0e-4\nadjustTimeStep: yes\nmaxCo: 0.25\n"
           "writeControl: adjustableRunTime\nwriteInterval: " +
           endTime + "\n";
}
const std::string contactDomain = "domain: {min: [-0.2, -0.5], max: [1.7, 1]}\n";

std::string contactBody(const std::string& name, const std::string& box, double restitution,
                        double friction, const std::string& velocity = "[0, 0]") {
    return name +
           ":\n  type: wall\n  motion:\n    rigidBody:\n      density: 500\n"
           "      velocity: " +
           velocity + "\n      contact: {restitution: " + std::to_string(restitution) +
           ", friction: " + std::to_string(friction) + "}\n  shapes:\n    - box: " + box + "\n";
}
} // namespace

// Two boxes 0.1 m x 0.1 m (10 x 10 particles, 5 kg/m) dropped from rest 0.05 m above the
// floor (h0, of their bottom faces), restitution 0.5 and 0.8, side by side 0.1 m apart.
//  - The first rebound's height h1 over h0 is e^2 (the normal speed after the impact e times
//    that before, 0.99 m/s): within 10 % of e^2. The law's dashpot gives e exactly for a
//    continuous contact; here it is resolved in pi / alpha = 13 steps (omega dt = 1/4), and
//    gravity acts during it: a 1D model of the same symplectic Euler steps gives h1/h0 = 0.93
//    to 0.97 e^2 (e = 0.5) and 0.98 to 1.01 e^2 (e = 0.8), with where in a step the impact
//    falls; measured 0.960 and 1.004 (0.955 to 0.963 and 0.994 to 1.007 over three sequences
//    of steps: other writeIntervals).
//  - Never deeper in the floor than 0.1 dp: the deepest overlap of a contact of frequency
//    alpha / dt at 0.99 m/s is at most v dt / alpha = 0.08 dp (dt = 2e-4 s); measured 0.054 dp
//    (e = 0.5) and 0.070 dp (e = 0.8).
//  - At rest at 1.2 s (the bounces of e = 0.8 last t0 (1 + 2 e / (1 - e)) = 0.91 s) on the
//    floor, their centres H/2 = 0.05 m above its face, within 0.01 dp: they sink by the
//    overlap at rest, g dt^2 / alpha^2 = 6e-6 m; speed below 1e-6 m/s.
TEST(RigidBodyContact, DroppedBoxReboundsWithItsRestitutionAndComesToRestOnTheFloor) {
    const fs::path dir =
        makeCase("rigidDrop",
                 farWater + contactFloor +
                     contactBody("soft", "{min: [0.9, 0.05], max: [1.0, 0.15]}", 0.5, 0.3) +
                     contactBody("lively", "{min: [1.1, 0.05], max: [1.2, 0.15]}", 0.8, 0.3),
                 contactControl("1.2"), "", contactDomain);
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const double dp = 0.01, h0 = 0.05, rest = 0.05;
    for (const auto& [body, e] : {std::pair<std::string, double>{"soft", 0.5}, {"lively", 0.8}}) {
        SCOPED_TRACE(body);
        const auto rows = bodyRows(dir, body);
        ASSERT_GT(rows.size(), 1000u);
        double deepest = 0.0;
        for (const auto& r : rows) deepest = std::min(deepest, r[2] - rest);
        EXPECT_GT(deepest, -0.1 * dp);
        // The first apex after the first impact: where the upward speed turns down again.
        std::size_t k = 0;
        while (k < rows.size() && !(rows[k][9] > 0.0)) ++k;
        while (k < rows.size() && rows[k][9] > 0.0) ++k;
        ASSERT_LT(k, rows.size());
        const double h1 = rows[k][2] - rest;
        EXPECT_NEAR(h1 / h0, e * e, 0.1 * e * e) << "h1 = " << h1;
        EXPECT_NEAR(rows.back()[2], rest, 0.01 * dp);
        EXPECT_LT(std::hypot(rows.back()[8], rows.back()[9]), 1e-6);
        // Dropped straight: round-off in the moments of its symmetric contacts turns it by a
        // hair, which the bounces grow (measured 0.02 dp for e = 0.8, 1e-16 m for e = 0.5).
        EXPECT_NEAR(rows.back()[1], body == "soft" ? 0.95 : 1.15, 0.05 * dp);
    }
    fs::remove_all(dir);
}

// A box 0.1 m x 0.05 m resting on the floor, thrown along it at v0 = 1 m/s with friction
// mu = 0.3, stops after Coulomb's v0^2 / (2 mu g) = 0.1699 m (its weight on the floor, the
// friction mu M g against its slip). Tolerance 1 % of it: the body sinks by the overlap at
// rest (6e-6 m) and the friction stops the slip's last 2 mm/s viscously, in some steps
// (motion/Contact.hpp); measured -0.06 %. It stays upright and on the floor: the floor is the
// faces of its particles' cubes (boundary/WallVolume.hpp), flat, not their bumps.
TEST(RigidBodyContact, SlidingBoxStopsAfterTheCoulombFrictionDistance) {
    const double mu = 0.3, v0 = 1.0;
    const fs::path dir =
        makeCase("rigidSlide",
                 farWater + contactFloor +
                     contactBody("slider", "{min: [0.9, 0], max: [1.0, 0.05]}", 0.5, mu, "[1, 0]"),
                 contactControl("0.5"), "", contactDomain);
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const auto rows = bodyRows(dir, "slider");
    ASSERT_GT(rows.size(), 1000u);
    const double distance = v0 * v0 / (2.0 * mu * g);
    EXPECT_NEAR(rows.back()[1] - 0.95, distance, 0.01 * distance);
    EXPECT_LT(std::abs(rows.back()[8]), 1e-6); // stopped (at 0.34 s, v0 / (mu g))
    for (const auto& r : rows) {
        EXPECT_NEAR(r[2], 0.025, 0.01 * 0.01) << "at " << r[0];
        ASSERT_LT(std::abs(r[13]), 0.1) << "at " << r[0]; // no tumbling [rad/s]
    }
    fs::remove_all(dir);
}

// A bad contact entry stops sphFoam before it starts: a non-zero exit and one message naming
// 0/particles.yaml, the line and the key.
TEST(RigidBodyContact, BadContactEntryFailsNamingTheFileAndLine) {
    for (const auto& [entry, what] :
         {std::pair<std::string, std::string>{"{restitution: 1.5}", "must lie between 0"},
          {"{restitution: 0.5, friction: -1}", "friction"},
          {"{restitution: high}", "restitution"},
          {"{restitution: 0.5, kfric: 0.3}", "friction is expected"}}) {
        SCOPED_TRACE(entry);
        const fs::path dir =
            makeCase("rigidBadContact",
                     farWater +
                         "body:\n  type: wall\n  motion:\n    rigidBody:\n      density: 500\n"
                         "      contact: " +
                         entry + "\n  shapes:\n    - box: {min: [1.0, 0.5], max: [1.1, 0.6]}\n",
                     contactControl("0.1"), "", contactDomain);
        EXPECT_NE(runSolver(SPH_SOLVER, dir, dir / "log"), 0);
        const std::string log = readText(dir / "log");
        EXPECT_NE(log.find("particles.yaml:15"), std::string::npos) << log;
        EXPECT_NE(log.find(what), std::string::npos) << log;
        fs::remove_all(dir);
    }
}

// tutorials/damBreakFloatingBox at dp = 0.01 m (its own 0.005 m halved: 3 s here) to 0.7 s,
// through the solver's own time loop: the surge pushes the box (0.1 m, standing on the floor
// at x = 0.5 to 0.6) into the far wall (x = 1.2), where it stays pressed, centre at 1.15 m
// within 0.1 dp (measured 1.1500 from 0.6 s; 1.081 at 0.5 s, 1.096 at the tutorial's dp). Its
// corners never enter the floor or the far wall by more than 0.25 dp: it hits the wall at
// about 2 m/s, an overlap of v dt / alpha = 0.14 dp (motion/Contact.hpp); measured 0.036 dp
// into the floor and 0.122 dp into the wall.
TEST(RigidBodyContact, DamBreakPushesTheBoxIntoTheFarWallAndNotThroughIt) {
    const fs::path dir =
        copyCaseForThisTest(SPH_SOURCE_DIR "/tutorials/damBreakFloatingBox", "dbfb");
    const double dp = 0.01, wall = 1.2, B = 0.1, H = 0.1;
    replaceInFile(dir / "constant/particleProperties.yaml", "\nspacing: [^ \n]+",
                  "\nspacing: 0.01");
    replaceInFile(dir / "system/controlDict.yaml", "\nendTime: [^ \n]+", "\nendTime: 0.7");
    replaceInFile(dir / "system/controlDict.yaml", "\nwriteInterval: 0.05",
                  "\nwriteInterval: 0.35");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const auto rows = bodyRows(dir, "box");
    ASSERT_GT(rows.size(), 1000u);
    ASSERT_NEAR(rows.back()[0], 0.7, 1e-9);
    EXPECT_NEAR(rows.front()[1], 0.55, 1e-12);
    EXPECT_NEAR(rows.back()[1], wall - B / 2, 0.1 * dp); // downstream, against the far wall
    double floorDepth = 0.0, wallDepth = 0.0;
    for (const auto& r : rows) {
        const double angle = 2.0 * std::atan2(r[7], r[4]); // about z
        for (const double sx : {-0.5, 0.5})
            for (const double sy : {-0.5, 0.5}) {
                const Vec3 corner(r[1] + std::cos(angle) * sx * B - std::sin(angle) * sy * H,
                                  r[2] + std::sin(angle) * sx * B + std::cos(angle) * sy * H, 0.0);
                floorDepth = std::max(floorDepth, -corner.y());
                wallDepth = std::max(wallDepth, corner.x() - wall);
            }
    }
    EXPECT_LT(floorDepth, 0.25 * dp);
    EXPECT_LT(wallDepth, 0.25 * dp);
    EXPECT_GT(wallDepth, 0.0); // it did hit the wall
    fs::remove_all(dir);
}

// The contact has no state of its own (its force comes from the body's state and the step
// just taken, both in a restart): tutorials/damBreakFloatingBox at dp = 0.01 m, the box on
// the floor at 0.3 s and pressed into the far wall at 0.6 s, stopped at 0.3 s and restarted,
// goes on bitwise as the uninterrupted run.
TEST(RigidBodyContact, RestartInContactContinuesBitwise) {
    const fs::path whole =
        copyCaseForThisTest(SPH_SOURCE_DIR "/tutorials/damBreakFloatingBox", "whole");
    replaceInFile(whole / "constant/particleProperties.yaml", "\nspacing: [^ \n]+",
                  "\nspacing: 0.01");
    replaceInFile(whole / "system/controlDict.yaml", "\nwriteInterval: 0.05",
                  "\nwriteInterval: 0.3");
    const fs::path part = whole.string() + "-restarted";
    ASSERT_NO_FATAL_FAILURE(expectRestartBitwise(whole, part, "0.3", "0.6"));
    // In contact in the steps after the restart: the floor or the wall bore it (rigidBody.dat's
    // contact force) within 0.05 s of it.
    std::size_t touching = 0;
    for (const auto& r : bodyRows(whole, "box"))
        if (r[0] > 0.3 && r[0] < 0.35 && std::hypot(r[23], r[24]) > 1.0) ++touching;
    EXPECT_GT(touching, 10u);
    fs::remove_all(whole);
    fs::remove_all(part);
}

// The walls' own velocity enters the contact: a box (0.1 m x 0.05 m) set at rest on a belt, a
// floor whose own velocity is u = 1 m/s (`velocity`, as a sliding lid's), is dragged by its
// friction mu = 0.3 at mu g until it moves with the belt, at t = u / (mu g) = 0.340 s, after
// u^2 / (2 mu g) = 0.170 m; then it rides along at u. Tolerances: 1 % on u at 0.5 s, 2 % on the
// time it first reaches 0.99 u (0.99 u / (mu g) = 0.3364 s; measured 0.3365 s).
TEST(RigidBodyContact, BoxOnAMovingBeltIsDraggedUpToItsSpeed) {
    const double mu = 0.3, u = 1.0;
    const std::string belt = "belt:\n"
                             "  type: wall\n"
                             "  velocity: [1, 0]\n"
                             "  shapes:\n"
                             "    - box: {min: [0.8, -0.03], max: [1.6, 0]}\n";
    const fs::path dir =
        makeCase("rigidBelt",
                 farWater + belt +
                     contactBody("parcel", "{min: [0.9, 0], max: [1.0, 0.05]}", 0.5, mu, "[0, 0]"),
                 contactControl("0.5"), "", contactDomain);
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const auto rows = bodyRows(dir, "parcel");
    ASSERT_GT(rows.size(), 1000u);
    EXPECT_NEAR(rows.back()[8], u, 0.01 * u);
    const auto caught =
        std::find_if(rows.begin(), rows.end(), [&](const auto& r) { return r[8] >= 0.99 * u; });
    ASSERT_NE(caught, rows.end());
    const double expected = 0.99 * u / (mu * g);
    EXPECT_NEAR((*caught)[0], expected, 0.02 * expected);
    fs::remove_all(dir);
}

// Two like boxes (0.1 m, density 500) stacked on the floor, released at rest touching: the
// lower bears the upper through their contact, each with its own share of its own mass, equal
// and opposite for like bodies (motion/Contact.hpp). At rest at 0.5 s their centres at H/2 and
// 3H/2 within 0.01 dp, upright and still: the overlaps at rest are g dt^2 / alpha^2 = 6.3e-6 m
// between them and twice that under the lower, which bears both (measured: 1.25e-5 m and
// 1.88e-5 m below H/2 and 3H/2).
TEST(RigidBodyContact, StackedBoxesRestOnEachOther) {
    const fs::path dir =
        makeCase("rigidStack",
                 farWater + contactFloor +
                     contactBody("lower", "{min: [0.9, 0], max: [1.0, 0.1]}", 0.5, 0.3) +
                     contactBody("upper", "{min: [0.9, 0.1], max: [1.0, 0.2]}", 0.5, 0.3),
                 contactControl("0.5"), "", contactDomain);
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const double dp = 0.01;
    for (const auto& [body, height] :
         {std::pair<std::string, double>{"lower", 0.05}, {"upper", 0.15}}) {
        SCOPED_TRACE(body);
        const auto rows = bodyRows(dir, body);
        ASSERT_GT(rows.size(), 1000u);
        EXPECT_NEAR(rows.back()[2], height, 0.01 * dp);
        EXPECT_NEAR(rows.back()[1], 0.95, 1e-9);
        EXPECT_LT(std::hypot(rows.back()[8], rows.back()[9]), 1e-6);
        EXPECT_LT(std::abs(rows.back()[13]), 1e-6);
    }
    fs::remove_all(dir);
}
