// forces, end to end: cases/hydrostaticTank with its walls split into a floor and two side
// walls (each side wall with its corner column), run by sphFoam for 1 s from its hydrostatic
// start. The water rests on the walls: the vertical force on all of them is its weight, the
// force on a side wall rho0 g H^2 / 2 per unit depth, its moment about the floor corner
// rho0 g H^3 / 6 (the pressure's line of action at H/3).

#include "CaseFixture.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sph::test::copyCaseForThisTest;
using sph::test::readColumns;
using sph::test::readText;
using sph::test::replaceInFile;
using sph::test::runSolver;

TEST(Forces, HydrostaticTankWeightSideWallForceAndMoment) {
    const fs::path dir = copyCaseForThisTest(SPH_SOURCE_DIR "/cases/hydrostaticTank", "forces");
    std::ofstream(dir / "0/particles.yaml") << "water:\n"
                                               "  type: fluid\n"
                                               "  initialPressure: hydrostatic\n"
                                               "  shapes:\n"
                                               "    - box: {min: [0, 0], max: [0.4, 0.3]}\n"
                                               "floor:\n"
                                               "  type: wall\n"
                                               "  shapes:\n"
                                               "    - box: {min: [0, -0.04], max: [0.4, 0]}\n"
                                               "left:\n"
                                               "  type: wall\n"
                                               "  shapes:\n"
                                               "    - box: {min: [-0.04, -0.04], max: [0, 0.5]}\n"
                                               "right:\n"
                                               "  type: wall\n"
                                               "  shapes:\n"
                                               "    - box: {min: [0.4, -0.04], max: [0.44, 0.5]}\n";
    replaceInFile(dir / "system/controlDict.yaml", "endTime: [0-9.]+", "endTime: 1");
    replaceInFile(dir / "system/controlDict.yaml", "\nfunctions:",
                  "\nfunctions:\n"
                  "  allWalls:\n"
                  "    type: forces\n"
                  "    writeControl: runTime\n"
                  "    writeInterval: 0.1\n"
                  "    patches: [floor, left, right]\n"
                  "    CofR: [0.2, 0]\n"
                  "  leftWall:\n"
                  "    type: forces\n"
                  "    writeControl: runTime\n"
                  "    writeInterval: 0.1\n"
                  "    patches: [left]\n"
                  "    CofR: [0, 0]");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");

    const double rho0 = 1000.0, g = 9.81, H = 0.3, L = 0.4;
    const double weight = rho0 * L * H * g, side = rho0 * g * H * H / 2,
                 moment = rho0 * g * H * H * H / 6;
    const auto all = readColumns(dir / "postProcessing/allWalls/0/force.dat");
    const auto left = readColumns(dir / "postProcessing/leftWall/0/force.dat");
    const auto leftMoment = readColumns(dir / "postProcessing/leftWall/0/moment.dat");
    ASSERT_EQ(all.size(), 11u); // 0, 0.1, ..., 1
    ASSERT_EQ(left.size(), 11u);
    ASSERT_EQ(leftMoment.size(), 11u);
    for (std::size_t k = 0; k < all.size(); ++k) {
        ASSERT_EQ(all[k].size(), 10u); // time, total, pressure, viscous
        // Tolerances: the weight 1 % and the side wall 2 %, the issue's; the pressure at the
        // walls is within 0.6 % of rho0 g (H - y) from the start (RecommendedSetup), and the
        // side wall's force sums a wall whose support reaches 4 dp into the corner.
        // Measured: -0.22 %, -0.34 %, -0.5 % at 1 s.
        EXPECT_NEAR(-all[k][2] / weight, 1.0, 0.01) << "t = " << all[k][0];
        EXPECT_NEAR(all[k][1] / weight, 0.0, 1e-6) << "the side walls' forces cancel";
        EXPECT_NEAR(-left[k][1] / side, 1.0, 0.02) << "t = " << left[k][0];
        EXPECT_NEAR(leftMoment[k][3] / moment, 1.0, 0.02) << "t = " << leftMoment[k][0];
        // Water at rest: the viscous part is nothing beside the pressure's.
        EXPECT_LT(std::abs(all[k][8]), 1e-4 * weight);
    }
    std::cout << "forces at 1 s: weight " << -all.back()[2] / weight - 1 << ", side wall "
              << -left.back()[1] / side - 1 << ", moment " << leftMoment.back()[3] / moment - 1
              << " (relative errors)\n";
    fs::remove_all(dir);
}
