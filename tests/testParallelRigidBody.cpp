// A rigid body in a parallel run (mpirun -np 2 and 4 sphFoam -parallel) against the serial run:
// tutorials/floatingBox to 0.2 s, the box astride the cut between subdomains. Its loads are
// gathered in the order of its particles' ids on every process (simulation/FloatingBodies.hpp),
// so every process moves it alike and bitwise as the serial run does: the tolerance is zero,
// for the water, the box's particles and its state (each time directory's rigidBodies).

#include "ParallelFixture.hpp"

#include <algorithm>
#include <gtest/gtest.h>

namespace sph {
namespace {

namespace fs = std::filesystem;
using test::bitwiseEqualFields;
using test::readText;
using test::runParallel;
using test::runSolver;
using test::writeDecomposeParDict;

TEST(ParallelRigidBody, FloatingBoxOnTwoAndFourProcessesIsBitwiseTheSerialRun) {
    const fs::path serial = test::shortCopy("floatingBox", "rbSerial", "0.2", "0.1");
    const fs::path two = test::shortCopy("floatingBox", "rbP2", "0.2", "0.1");
    const fs::path four = test::shortCopy("floatingBox", "rbP4", "0.2", "0.1");
    writeDecomposeParDict(two, 2, "simple", "[2, 1, 1]"); // the cut at x = 1, through the box
    writeDecomposeParDict(four, 4, "simple", "[4, 1, 1]");
    ASSERT_EQ(runSolver(SPH_SOLVER, serial, serial / "log"), 0) << readText(serial / "log");
    ASSERT_EQ(runParallel(2, two, two / "log"), 0) << readText(two / "log");
    ASSERT_EQ(runParallel(4, four, four / "log"), 0) << readText(four / "log");
    for (const fs::path& run : {two, four}) {
        SCOPED_TRACE(run.string());
        for (const std::string time : {"0.1", "0.2"}) {
            for (const std::string set : {"water", "tank", "box"})
                EXPECT_TRUE(bitwiseEqualFields(serial / time, run / time, set)) << time;
            EXPECT_EQ(readText(run / time / "rigidBodies"), readText(serial / time / "rigidBodies"))
                << time;
        }
        EXPECT_EQ(readText(run / "postProcessing/box/0/rigidBody.dat"),
                  readText(serial / "postProcessing/box/0/rigidBody.dat"));
    }
    // It moved: 0.2 s after its release its centre has fallen (the first swing's bottom is at
    // 0.3 s, 7.6 cm down).
    EXPECT_NE(readText(serial / "0.2/rigidBodies"), readText(serial / "0/rigidBodies"));
    for (const fs::path& dir : {serial, two, four}) fs::remove_all(dir);
}

// A parallel restart (each process reading its share of the time directory, and the bodies'
// state from its rigidBodies) goes on bitwise as the uninterrupted serial run does.
TEST(ParallelRigidBody, RestartOnTwoProcessesIsBitwiseTheSerialRun) {
    const fs::path serial = test::shortCopy("floatingBox", "rbRestartSerial", "0.2", "0.1");
    const fs::path two = test::shortCopy("floatingBox", "rbRestartP2", "0.1", "0.1");
    writeDecomposeParDict(two, 2, "simple", "[2, 1, 1]");
    ASSERT_EQ(runSolver(SPH_SOLVER, serial, serial / "log"), 0) << readText(serial / "log");
    ASSERT_EQ(runParallel(2, two, two / "log"), 0) << readText(two / "log");
    test::replaceInFile(two / "system/controlDict.yaml", "\nendTime: [^ \n]+", "\nendTime: 0.2");
    test::replaceInFile(two / "system/controlDict.yaml", "startFrom: startTime",
                        "startFrom: latestTime");
    ASSERT_EQ(runParallel(2, two, two / "log2"), 0) << readText(two / "log2");
    ASSERT_NE(readText(two / "log2").find("restarting from time 0.1"), std::string::npos)
        << readText(two / "log2");
    for (const std::string set : {"water", "tank", "box"})
        EXPECT_TRUE(bitwiseEqualFields(serial / "0.2", two / "0.2", set)) << set;
    EXPECT_EQ(readText(two / "0.2/rigidBodies"), readText(serial / "0.2/rigidBodies"));
    for (const fs::path& dir : {serial, two}) fs::remove_all(dir);
}

// The contact with the walls in parallel: tutorials/damBreakFloatingBox at dp = 0.01 m to 0.6 s
// on 2 processes, the box pushed across the cut into the far wall. Each particle's contacts
// are found on its owner from the walls' volumes (every process holds them whole) and summed
// with its fluid force in the order of the ids: bitwise the serial run.
TEST(ParallelRigidBody, BoxPushedIntoTheWallOnTwoProcessesIsBitwiseTheSerialRun) {
    const fs::path serial = test::shortCopy("damBreakFloatingBox", "rbContactSerial", "0.6", "0.3");
    const fs::path two = test::shortCopy("damBreakFloatingBox", "rbContactP2", "0.6", "0.3");
    for (const fs::path& dir : {serial, two})
        test::replaceInFile(dir / "constant/particleProperties.yaml", "\nspacing: [^ \n]+",
                            "\nspacing: 0.01");
    writeDecomposeParDict(two, 2, "simple", "[2, 1, 1]");
    ASSERT_EQ(runSolver(SPH_SOLVER, serial, serial / "log"), 0) << readText(serial / "log");
    ASSERT_EQ(runParallel(2, two, two / "log"), 0) << readText(two / "log");
    for (const std::string time : {"0.3", "0.6"}) {
        for (const std::string set : {"water", "tank", "box"})
            EXPECT_TRUE(bitwiseEqualFields(serial / time, two / time, set)) << time;
        EXPECT_EQ(readText(two / time / "rigidBodies"), readText(serial / time / "rigidBodies"))
            << time;
    }
    EXPECT_EQ(readText(two / "postProcessing/box/0/rigidBody.dat"),
              readText(serial / "postProcessing/box/0/rigidBody.dat"));
    // The far wall stopped it: the contacts' force (rigidBody.dat's contactFx) pushed it back.
    double hardest = 0.0;
    for (const auto& r : test::readColumns(serial / "postProcessing/box/0/rigidBody.dat"))
        if (r.size() == 26) hardest = std::min(hardest, r[23]);
    EXPECT_LT(hardest, -100.0); // [N/m]: it hit the wall at about 2 m/s
    for (const fs::path& dir : {serial, two}) fs::remove_all(dir);
}

} // namespace
} // namespace sph
