// The wall particles' extrapolated state (Adami, Hu & Adams 2012, eqs. 27-28): the pressure a
// wall particle takes from the fluid around it, and that a wall pushes but never pulls.

#include "boundary/AdamiWall.hpp"
#include "neighbors/CellList.hpp"

#include <gtest/gtest.h>

using namespace sph;

namespace {

/// One wall particle at the origin under a 5 x 5 block of water in 2D (spacing dp, the block's
/// lowest row dp above the wall), every water particle at pressure `p`; no gravity. Returns
/// the wall particle's pressure after extrapolateWallState.
double wallPressureUnder(double p, bool clamp) {
    const double dp = 0.01, h = 4 * dp;
    EquationOfStateConfig c;
    c.rho0 = 1000.0;
    c.stiffness = EquationOfState::stiffnessFor("tait", 1000.0, 25.0, 7.0);
    c.clampNegativePressure = clamp;
    const EquationOfState eos(c);
    ParticleSet wall("wall", ParticleKind::wall), water("water", ParticleKind::fluid);
    wall.add(Vec3::Zero(), Vec3::Zero(), 1000.0 * dp * dp, 1000.0, 0);
    std::int64_t id = 0;
    for (int j = 1; j <= 5; ++j)
        for (int i = -2; i <= 2; ++i)
            water.add(Vec3(i * dp, j * dp, 0.0), Vec3::Zero(), 1000.0 * dp * dp, eos.density(p),
                      id++);
    for (double& pf : water.p) pf = p;
    const CellGrid grid(Vec3(-0.1, -0.1, 0.0), Vec3(0.1, 0.1, 0.0), h, 2, 1000);
    CellList cells, wallCells;
    cells.build(water, grid);
    wallCells.build(wall, grid);
    NeighbourLists lists;
    const Kernel kernel = makeKernel("wendlandC2", 2, h);
    ClusterPairs clusters;
    std::vector<const CellList*> fluidCells;
    extrapolateWallState(
        wall, wallCells,
        {Interaction{water, Neighbourhood(wall, water, lists, 0), water.mass.data(),
                     water.vx.data(), water.vy.data(), water.vz.data(), true, &cells}},
        kernel, eos, Vec3::Zero(), clusters, fluidCells);
    return wall.p[0];
}

TEST(AdamiWall, TakesTheFluidsPressureWithoutGravity) {
    // eq. 27 with g = 0: the W-weighted mean of the fluid's pressure, here uniform.
    EXPECT_NEAR(wallPressureUnder(2500.0, true), 2500.0, 1e-9);
    EXPECT_NEAR(wallPressureUnder(2500.0, false), 2500.0, 1e-9);
}

TEST(AdamiWall, PushesButNeverPulls) {
    // Water in tension (allowed when clampNegativePressure is off) leaves the wall at p_w = 0:
    // a wall at -3 kPa would draw the water into it (it drew a jet through the damBreak
    // tutorial's far wall).
    EXPECT_EQ(wallPressureUnder(-3000.0, false), 0.0);
    EXPECT_EQ(wallPressureUnder(-3000.0, true), 0.0);
}

} // namespace
