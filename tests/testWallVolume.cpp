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
    const WallVolume v(tankWalls(), {}, dp, 3);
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

TEST(WallVolume, StartsAtAFaceThatIsNotOnTheLattice) {
    // boxWalls lays the layers beyond a max face from the face: a tank 1.03 long has them at
    // 1.03 + (l + 1/2) dp, off the case's lattice; the volume is theirs, from x = 1.03 on.
    const WallVolume v(boxWalls(Vec3::Zero(), Vec3(1.03, 1.0, 1.0), dp, 2,
                                {true, true, true, true, true, false}, 3),
                       {}, dp, 3);
    EXPECT_EQ(v.lattices(), 2u);
    EXPECT_FALSE(v.contains(Vec3(1.0299, 0.5, 0.5)));
    EXPECT_TRUE(v.contains(Vec3(1.0301, 0.5, 0.5)));
    EXPECT_TRUE(v.contains(Vec3(1.2299, 0.5, 0.5)));
    EXPECT_FALSE(v.contains(Vec3(1.2301, 0.5, 0.5)));
    EXPECT_TRUE(v.contains(Vec3(1.1, 0.5, -0.05))) << "the floor's corner beyond the face";
    const auto out = v.nearestOutside(Vec3(1.04, 0.5, 0.5), 2);
    ASSERT_TRUE(out);
    EXPECT_NEAR(out->x(), 1.03, 1e-6);
    EXPECT_LT(out->x(), 1.03);
}

TEST(WallVolume, HasNoSlotWhereTheLatticeLeavesOne) {
    // A tank 1.03 long at dp = 0.1: the back wall's particles along x stop at the lattice's
    // tenth cell (x = 1.0), the far wall's layers start at its face (1.03): their cubes leave a
    // slot 0.03 wide at the corner, through which water could leave. The boxWalls' solid closes
    // it at the geometry's faces.
    const Vec3 max(1.03, 1.0, 1.0);
    const BoxFaces faces = {true, true, true, true, true, false};
    const std::vector<Vec3> walls = boxWalls(Vec3::Zero(), max, dp, 2, faces, 3);
    const Vec3 inSlot(1.015, 1.05, 0.5);
    EXPECT_FALSE(WallVolume(walls, {}, dp, 3).contains(inSlot)) << "the cubes alone";
    const WallVolume v(walls, {boxWallsSolid(Vec3::Zero(), max, dp, 2, faces, 3)}, dp, 3);
    EXPECT_TRUE(v.contains(inSlot));
    EXPECT_TRUE(v.contains(Vec3(1.015, 1.19, 0.5)));
    EXPECT_FALSE(v.contains(Vec3(1.015, 1.21, 0.5))) << "beyond the two layers";
    EXPECT_FALSE(v.contains(Vec3(1.015, 0.99, 0.5))) << "inside the tank";
    EXPECT_FALSE(v.contains(Vec3(1.015, 1.05, 1.01))) << "above the open top";
    const auto out = v.nearestOutside(inSlot, 2);
    ASSERT_TRUE(out);
    EXPECT_NEAR((*out - Vec3(1.015, 1.0, 0.5)).norm(), 0.0, 1e-6) << "back across the face";
    // A box wall whose top is not on the lattice (0.148 at dp = 0.1: its cubes reach 0.1) is
    // the box.
    const WallVolume box(fillBox(Vec3(0.3, 0.0, 0.0), Vec3(0.5, 0.2, 0.148), dp, 3),
                         {boxSolid(Vec3(0.3, 0.0, 0.0), Vec3(0.5, 0.2, 0.148))}, dp, 3);
    EXPECT_TRUE(box.contains(Vec3(0.4, 0.1, 0.147)));
    EXPECT_FALSE(box.contains(Vec3(0.4, 0.1, 0.149)));
}

TEST(WallVolume, TheWayOutIsTheNearestPointOutside) {
    const WallVolume v(tankWalls(), {}, dp, 3);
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
        boxWalls(Vec3::Zero(), Vec3::Ones(), dp, 8, {true, true, true, true, true, true}, 3), {},
        dp, 3);
    EXPECT_FALSE(thick.nearestOutside(Vec3(0.5, 0.5, -0.45), 2));
}

TEST(WallVolume, FarApartParticlesKeepTheirCellsInASparseSet) {
    const std::vector<Vec3> walls = {Vec3(0.05, 0.05, 0.05), Vec3(1000.05, 0.05, 0.05)};
    const WallVolume v(walls, {}, dp, 3);
    EXPECT_TRUE(v.contains(Vec3(1000.01, 0.09, 0.01)));
    EXPECT_TRUE(v.contains(Vec3(0.01, 0.01, 0.01)));
    EXPECT_FALSE(v.contains(Vec3(500.0, 0.05, 0.05)));
    EXPECT_LT(v.bytes(), 1000u) << "two cells, not a bitmap of the 10 001 between them";
}

TEST(WallVolume, ATanksWallsTakeTheBlocksTheyLieInNotABitmapOfTheTank) {
    // A 4 m cube tank, 3 layers at dp = 0.02: 741 816 wall particles in a box of 206^3 = 8.7
    // million cells, whose bitmap took 1.09 MB (a bit a cell of the water's space too). Blocks
    // of 8^3 cells: a bit a cell of the shell's blocks (3 layers in 8: some 3 bits a wall
    // particle) and 4 bytes a block of the box: 0.31 MB here. At 10^9 particles the bitmap of
    // damBreak3D's tank would take 0.6 GB on every process, the blocks some 50 MB.
    const double spacing = 0.02;
    const std::vector<Vec3> walls = boxWalls(Vec3::Zero(), Vec3::Constant(4.0), spacing, 3,
                                             {true, true, true, true, true, true}, 3);
    const WallVolume v(walls, {}, spacing, 3);
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) cells *= 4.0 / spacing + 6.0;
    const double n = static_cast<double>(walls.size());
    EXPECT_LT(static_cast<double>(v.bytes()), 4.0 / 8.0 * n + 4.0 * cells / 512.0);
    EXPECT_LT(static_cast<double>(v.bytes()), 0.3 * cells / 8.0);
    // Every wall particle's cell is in, the water's and the air's out.
    for (std::size_t k = 0; k < walls.size(); k += 97) EXPECT_TRUE(v.contains(walls[k]));
    EXPECT_FALSE(v.contains(Vec3(2.0, 2.0, 2.0)));
    EXPECT_FALSE(v.contains(Vec3(0.001, 2.0, 2.0)));
    EXPECT_TRUE(v.contains(Vec3(-0.001, 2.0, 2.0)));
    EXPECT_FALSE(v.contains(Vec3(-0.061, 2.0, 2.0)));
}

TEST(NoPenetration, StopsAParticleAtAFixedFloorAndTakesItsVelocityIntoIt) {
    std::vector<WallBody> walls;
    walls.push_back(
        {std::make_shared<const WallVolume>(tankWalls(), std::vector<WallSolid>{}, dp, 3), nullptr,
         Vec3::Zero()});
    NoPenetration np(std::move(walls));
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
    walls.push_back(
        {std::make_shared<const WallVolume>(tankWalls(), std::vector<WallSolid>{}, dp, 3), nullptr,
         Vec3(0.0, 0.0, -1.0)});
    NoPenetration np(std::move(walls));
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
    walls.push_back(
        {std::make_shared<const WallVolume>(tankWalls(), std::vector<WallSolid>{}, dp, 3), &motion,
         Vec3::Zero()});
    NoPenetration np(std::move(walls));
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

TEST(NoPenetration, PutsAParticleOutOfAnObstacleOnTheFloorIntoTheWater) {
    // A block [0.4, 0.6]^2 x [0, 0.2] standing on the tank's floor, a wall set of its own: a
    // particle 5 mm into its bottom corner is nearest the block's underside, but that is the
    // floor; it goes out through the block's side (1 cm) instead.
    std::vector<WallBody> walls;
    walls.push_back(
        {std::make_shared<const WallVolume>(tankWalls(), std::vector<WallSolid>{}, dp, 3), nullptr,
         Vec3::Zero()});
    walls.push_back({std::make_shared<const WallVolume>(
                         fillBox(Vec3(0.4, 0.4, 0.0), Vec3(0.6, 0.6, 0.2), dp, 3),
                         std::vector<WallSolid>{}, dp, 3),
                     nullptr, Vec3::Zero()});
    NoPenetration np(std::move(walls));
    std::vector<ParticleSet> sets;
    sets.push_back(oneFluidParticle(Vec3(0.41, 0.5, 0.005), Vec3(1.0, 0.0, -1.0)));
    np.apply(sets, 0.0);
    EXPECT_EQ(np.countInside(sets, 0.0), 0u);
    EXPECT_NEAR(sets[0].x[0], 0.4, 1e-6);
    EXPECT_LT(sets[0].x[0], 0.4);
    EXPECT_EQ(sets[0].z[0], 0.005);
    EXPECT_EQ(sets[0].velocity(0), Vec3(0.0, 0.0, -1.0)) << "its velocity into the block gone";
}

// A rigid body's contact (motion/Contact.hpp) takes the signed distance to the wall's surface:
// the tank's floor is the plane z = 0, flat between its particles (not the bumps of their
// spheres), its side wall the plane x = 0, and the nearest point of the corner its edge.
TEST(WallVolume, NearestSurfaceIsTheFlatFaceWithItsSignedDistance) {
    const WallVolume v(tankWalls(), {}, dp, 3);
    for (const double x : {0.5, 0.55, 0.537}) { // above a particle, between two, anywhere
        const auto above = v.nearestSurface(Vec3(x, 0.5, 0.03));
        ASSERT_TRUE(above);
        EXPECT_NEAR(above->distance, 0.03, 1e-12) << x;
        EXPECT_NEAR((above->point - Vec3(x, 0.5, 0.0)).norm(), 0.0, 1e-12) << x;
        const auto below = v.nearestSurface(Vec3(x, 0.5, -0.02));
        ASSERT_TRUE(below);
        EXPECT_NEAR(below->distance, -0.02, 1e-5) << x; // the way out is a hair outside
        EXPECT_NEAR(below->point.z(), 0.0, 1e-5) << x;
    }
    const auto corner = v.nearestSurface(Vec3(0.03, 0.5, 0.04));
    ASSERT_TRUE(corner);
    EXPECT_NEAR(corner->distance, 0.03, 1e-12) << "the side wall, nearer than the floor";
    const auto top = v.nearestSurface(Vec3(0.5, -0.03, 1.04)); // above a side wall
    ASSERT_TRUE(top);
    EXPECT_NEAR(top->distance, 0.04, 1e-12) << "its top face, z = 1";
    EXPECT_FALSE(v.nearestSurface(Vec3(0.5, 0.5, 0.5))) << "more than a spacing from any wall";
}
