// A wall's volume (boundary/WallVolume.hpp) is the union of its particles' lattice cells: for a
// tank's box walls exactly the layers outside the box's faces. The no-penetration condition
// puts a particle found inside back at the nearest point outside and removes its velocity into
// the wall relative to the wall's, for a fixed, a sliding and a rotating wall.

#include "boundary/WallVolume.hpp"
#include "geometry/Shapes.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace sph;

namespace {

constexpr double dp = 0.1;

/// A tank [0, 1]^3 open at the top, two layers of walls.
std::vector<Vec3> tankWalls() {
    return boxWalls(Vec3::Zero(), Vec3::Ones(), dp, 2, {true, true, true, true, true, false}, 3);
}

ParticleSet oneFluidParticle(const Vec3& x, const Vec3& v) {
    ParticleSet s("water", ParticleKind::fluid);
    s.add(x, v, 1.0, 1000.0, 0);
    s.vxPrev = {v.x()};
    s.vyPrev = {v.y()};
    s.vzPrev = {v.z()};
    return s;
}

} // namespace

TEST(WallVolume, IsTheLayersOutsideATanksFaces) {
    const WallVolume v(tankWalls(), dp, 3);
    EXPECT_FALSE(v.contains(Vec3(0.5, 0.5, 0.001))) << "the water's side of the floor";
    EXPECT_TRUE(v.contains(Vec3(0.5, 0.5, -0.001))) << "just under the floor";
    EXPECT_TRUE(v.contains(Vec3(0.5, 0.5, -0.199)));
    EXPECT_FALSE(v.contains(Vec3(0.5, 0.5, -0.201))) << "beyond the two layers";
    EXPECT_TRUE(v.contains(Vec3(-0.15, 0.5, 0.95))) << "a side wall";
    EXPECT_TRUE(v.contains(Vec3(-0.15, -0.15, -0.15))) << "the corner";
    EXPECT_FALSE(v.contains(Vec3(0.5, 0.5, 1.5))) << "the open top";
    EXPECT_FALSE(v.contains(Vec3(0.5, 0.5, std::nan("")))) << "not a number: not inside";
    EXPECT_FALSE(v.contains(Vec3(1e300, 0.5, 0.5)));
}

TEST(WallVolume, TheWayOutIsTheNearestPointOutside) {
    const WallVolume v(tankWalls(), dp, 3);
    // Under the floor: straight up through it.
    auto out = v.nearestOutside(Vec3(0.33, 0.44, -0.01), 2);
    ASSERT_TRUE(out);
    EXPECT_NEAR((*out - Vec3(0.33, 0.44, 0.0)).norm(), 0.0, 1e-6);
    EXPECT_FALSE(v.contains(*out));
    // In the corner of two walls and the floor: back into the tank along all three.
    out = v.nearestOutside(Vec3(-0.01, -0.02, -0.005), 2);
    ASSERT_TRUE(out);
    EXPECT_NEAR((*out - Vec3(0.0, 0.0, 0.0)).norm(), 0.0, 1e-6);
    EXPECT_FALSE(v.contains(*out));
    // Deep in a thick wall, nothing outside within reach.
    const WallVolume thick(
        boxWalls(Vec3::Zero(), Vec3::Ones(), dp, 8, {true, true, true, true, true, true}, 3), dp,
        3);
    EXPECT_FALSE(thick.nearestOutside(Vec3(0.5, 0.5, -0.45), 2));
}

TEST(WallVolume, FarApartParticlesKeepTheirCellsInASparseSet) {
    const std::vector<Vec3> walls = {Vec3(0.05, 0.05, 0.05), Vec3(1000.05, 0.05, 0.05)};
    const WallVolume v(walls, dp, 3);
    EXPECT_TRUE(v.contains(Vec3(1000.01, 0.09, 0.01)));
    EXPECT_TRUE(v.contains(Vec3(0.01, 0.01, 0.01)));
    EXPECT_FALSE(v.contains(Vec3(500.0, 0.05, 0.05)));
    EXPECT_LT(v.bytes(), 1000u) << "two cells, not a bitmap of the 10 001 between them";
}

TEST(NoPenetration, StopsAParticleAtAFixedFloorAndTakesItsVelocityIntoIt) {
    std::vector<WallBody> walls;
    walls.push_back({WallVolume(tankWalls(), dp, 3), nullptr, Vec3::Zero()});
    const NoPenetration np(std::move(walls));
    std::vector<ParticleSet> sets;
    sets.push_back(oneFluidParticle(Vec3(0.3, 0.4, -0.01), Vec3(1.0, 0.5, -2.0)));
    sets.push_back(oneFluidParticle(Vec3(0.3, 0.4, -0.01), Vec3(1.0, 0.5, 2.0)));
    sets.push_back(oneFluidParticle(Vec3(0.3, 0.4, 0.01), Vec3(1.0, 0.5, -2.0)));
    EXPECT_EQ(np.countInside(sets, 0.0), 2u);
    const WallContacts c = np.apply(sets, 0.0);
    EXPECT_EQ(c.stopped, 2u);
    EXPECT_EQ(c.inside, 0u);
    EXPECT_EQ(np.countInside(sets, 0.0), 0u);
    // Put back on the floor, its tangential velocity kept, its velocity into the floor gone.
    EXPECT_NEAR(sets[0].z[0], 0.0, 1e-6);
    EXPECT_GT(sets[0].z[0], 0.0);
    EXPECT_DOUBLE_EQ(sets[0].x[0], 0.3);
    EXPECT_DOUBLE_EQ(sets[0].y[0], 0.4);
    EXPECT_EQ(sets[0].velocity(0), Vec3(1.0, 0.5, 0.0));
    EXPECT_EQ(Vec3(sets[0].vxPrev[0], sets[0].vyPrev[0], sets[0].vzPrev[0]), Vec3(1.0, 0.5, 0.0))
        << "and the leapfrog's velocity a step back";
    // Already leaving the floor: put back, its velocity kept.
    EXPECT_EQ(sets[1].velocity(0), Vec3(1.0, 0.5, 2.0));
    // Outside: untouched.
    EXPECT_EQ(sets[2].position(0), Vec3(0.3, 0.4, 0.01));
    EXPECT_EQ(sets[2].velocity(0), Vec3(1.0, 0.5, -2.0));
}

TEST(NoPenetration, AWallsOwnVelocityIsWhatTheParticleKeeps) {
    // A floor sliding down at 1 m/s (a wall's own velocity): a particle under it going down at
    // 2 m/s keeps going down with it, at 1 m/s.
    std::vector<WallBody> walls;
    walls.push_back({WallVolume(tankWalls(), dp, 3), nullptr, Vec3(0.0, 0.0, -1.0)});
    const NoPenetration np(std::move(walls));
    std::vector<ParticleSet> sets;
    sets.push_back(oneFluidParticle(Vec3(0.3, 0.4, -0.01), Vec3(0.0, 0.0, -2.0)));
    np.apply(sets, 0.0);
    EXPECT_NEAR(sets[0].vz[0], -1.0, 1e-15);
}

TEST(NoPenetration, FollowsARotatingTank) {
    // The tank turned by 90 degrees about the z axis through (0.5, 0.5) at t = 1, turning at
    // pi/2 rad/s: its floor is still z = 0, its wall x = 0 now lies at y = 0, and a particle just
    // beyond it is put back into the tank across it, keeping the wall's velocity there.
    RigidMotionConfig m;
    m.origin = Vec3(0.5, 0.5, 0.0);
    m.axis = Vec3(0.0, 0.0, 1.0);
    m.table = MotionTable{{0.0, 2.0}, {Vec3::Zero(), Vec3::Zero()}, {0.0, std::numbers::pi}, {}};
    const RigidMotion motion(m);
    std::vector<WallBody> walls;
    walls.push_back({WallVolume(tankWalls(), dp, 3), &motion, Vec3::Zero()});
    const NoPenetration np(std::move(walls));
    std::vector<ParticleSet> sets;
    sets.push_back(oneFluidParticle(Vec3(0.7, -0.01, 0.5), Vec3(0.0, -3.0, 0.0)));
    EXPECT_EQ(np.countInside(sets, 1.0), 1u);
    np.apply(sets, 1.0);
    EXPECT_NEAR(sets[0].x[0], 0.7, 1e-12);
    EXPECT_NEAR(sets[0].y[0], 0.0, 1e-6);
    EXPECT_GT(sets[0].y[0], 0.0);
    // The wall's velocity at (0.7, 0): w x r = (0, 0, pi/2) x (0.2, -0.5, 0) = (0.25 pi, 0.1 pi,
    // 0).
    EXPECT_NEAR(sets[0].vy[0], 0.1 * std::numbers::pi, 1e-9);
    EXPECT_NEAR(sets[0].vx[0], 0.0, 1e-12) << "the tangential velocity kept";
    EXPECT_EQ(np.countInside(sets, 1.0), 0u);
}
