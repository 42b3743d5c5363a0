// The sets function object (line sampling, as OpenFOAM's `sets`) on cases/hydrostaticTank: the
// pressure along a vertical line against rho0 g (H - y), nan above the free surface, the
// files' layout and header, the same bytes from sphFoam -postProcess, the same values after a
// restart, and what bad input says.

#include "CaseReadingFixture.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sph::test::copyCaseForThisTest;
using sph::test::filesUnder;
using sph::test::readColumns;
using sph::test::readText;
using sph::test::replaceInFile;
using sph::test::runSolver;

namespace {

// A vertical line through the middle of the tank, from the floor to 5 cm above the water
// (H = 0.3 m), every 1 cm; a line along the floor, 5 mm above it.
const char* const midLine =
    "functions:\n"
    "  midLine:\n"
    "    type: sets\n"
    "    writeControl: writeTime\n"
    "    fields: [p, rho, U]\n"
    "    sets:\n"
    "      vertical:\n"
    "        type: lineUniform\n"
    "        axis: y\n"
    "        start: [0.2, 0]\n"
    "        end: [0.2, 0.35]\n"
    "        nPoints: 36\n"
    "      floor: {type: uniform, start: [0.05, 0.005], end: [0.35, 0.005], nPoints: 4}\n";

/// The hydrostatic tank with the sets above, to `endTime`, written every 0.1 s.
fs::path tankWithSets(const std::string& tag, const std::string& endTime) {
    const fs::path dir = copyCaseForThisTest(SPH_SOURCE_DIR "/cases/hydrostaticTank", tag);
    replaceInFile(dir / "system/controlDict.yaml", "endTime: 6", "endTime: " + endTime);
    replaceInFile(dir / "system/controlDict.yaml", "application: sphFoam",
                  "application: sphFoam\nstartFrom: latestTime");
    replaceInFile(dir / "system/controlDict.yaml", "functions:\n", midLine);
    return dir;
}

} // namespace

TEST(Sets, HydrostaticTankAlongAVerticalLine) {
    const fs::path dir = tankWithSets("sets", "1");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const fs::path out = dir / "postProcessing/midLine";

    // OpenFOAM's layout: a directory per sample time (here the write times), the scalar
    // fields of a line in one file, joined by _, the vector U in another.
    std::set<std::string> expected;
    for (const char* t : {"0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"})
        for (const char* f : {"vertical_p_rho.xy", "vertical_U.xy", "floor_p_rho.xy", "floor_U.xy"})
            expected.insert(std::string(t) + "/" + f);
    ASSERT_EQ(filesUnder(out), expected);
    const std::string header = readText(out / "0.5/vertical_p_rho.xy");
    EXPECT_EQ(header.substr(0, header.find("\n#", 1)),
              "# sets midLine: line vertical from (0.2 0 0) to (0.2 0.35 0), 36 points");
    std::istringstream columns(header.substr(header.find("\n#", 1) + 1));
    std::vector<std::string> names;
    for (std::string w; columns >> w && names.size() < 4;) names.push_back(w);
    EXPECT_EQ(names, (std::vector<std::string>{"#", "y", "p", "rho"}));
    EXPECT_NE(readText(out / "0.5/floor_U.xy").find("#       distance             U_x"),
              std::string::npos);

    // Below one support radius h under the surface (y <= H - h), p against rho0 g (H - y)
    // within 1 % of the floor's rho0 g H, the probe's bound in RecommendedSetup. Measured at
    // most 0.27 % (0.23 % at t = 0): p is rho0 g (H - xi), xi the height a point at y had
    // before the start compressed the column by its own weight; the surface sits
    // int (rho/rho0 - 1) dy ~ g H^2 / (2 c0^2) = 0.7 mm low, 0.24 % of rho0 g H (the acoustic
    // noise adds under 0.6 % at 2 s, RecommendedSetup). Above it the one-sided support smears
    // the surface; from y >= H + h no fluid is within the support: nan. U at rest: below 1 % of
    // sqrt(g H).
    const double rho0 = 1000.0, g = 9.81, H = 0.3, h = 0.04;
    double worst = 0.0;
    for (const auto& t :
         {"0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"}) {
        const auto p = readColumns(out / t / "vertical_p_rho.xy");
        const auto U = readColumns(out / t / "vertical_U.xy");
        ASSERT_EQ(p.size(), 36u) << t;
        ASSERT_EQ(U.size(), 36u) << t;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double y = p[i].at(0);
            EXPECT_NEAR(y, 0.01 * static_cast<double>(i), 1e-12);
            if (y <= H - h + 1e-9) {
                const double error = (p[i].at(1) - rho0 * g * (H - y)) / (rho0 * g * H);
                worst = std::max(worst, std::abs(error));
                EXPECT_LT(std::abs(error), 0.01) << "t = " << t << ", y = " << y;
                EXPECT_NEAR(p[i].at(2) / rho0, 1.0, 0.01) << "t = " << t << ", y = " << y;
                EXPECT_LT(std::hypot(U[i].at(1), U[i].at(2)), 0.01 * std::sqrt(g * H));
            }
            if (y >= H + h - 1e-9) {
                EXPECT_TRUE(std::isnan(p[i].at(1)) && std::isnan(U[i].at(1))) << "y = " << y;
            } else {
                EXPECT_TRUE(std::isfinite(p[i].at(1))) << "t = " << t << ", y = " << y;
            }
        }
        const auto floor = readColumns(out / t / "floor_p_rho.xy");
        ASSERT_EQ(floor.size(), 4u);
        for (std::size_t i = 0; i < floor.size(); ++i) {
            EXPECT_NEAR(floor[i].at(0), 0.1 * static_cast<double>(i), 1e-12); // distance
            EXPECT_NEAR(floor[i].at(1) / (rho0 * g * (H - 0.005)), 1.0, 0.01) << t;
        }
    }
    std::cout << "sets: p along the vertical line within " << worst * 100
              << " % of rho0 g H of rho0 g (H - y)\n";

    // sphFoam -postProcess writes the same bytes from the time directories.
    fs::rename(dir / "postProcessing", dir / "duringTheRun");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log.post", " -postProcess"), 0)
        << readText(dir / "log.post");
    ASSERT_EQ(filesUnder(out), expected);
    for (const std::string& f : expected)
        EXPECT_EQ(readText(out / f), readText(dir / "duringTheRun/midLine" / f)) << f;

    // A run stopped at 0.5 s and restarted (startFrom latestTime) to 1 s writes the same files,
    // the same values to rounding (the restart sorts its particles at other steps, so the
    // kernel sums add in another order).
    const fs::path parts = tankWithSets("parts", "0.5");
    ASSERT_EQ(runSolver(SPH_SOLVER, parts, parts / "log"), 0) << readText(parts / "log");
    replaceInFile(parts / "system/controlDict.yaml", "endTime: 0.5", "endTime: 1");
    ASSERT_EQ(runSolver(SPH_SOLVER, parts, parts / "log2"), 0) << readText(parts / "log2");
    ASSERT_EQ(filesUnder(parts / "postProcessing/midLine"), expected);
    for (const std::string& f : expected) {
        const auto a = readColumns(out / f), b = readColumns(parts / "postProcessing/midLine" / f);
        ASSERT_EQ(a.size(), b.size()) << f;
        for (std::size_t i = 0; i < a.size(); ++i)
            for (std::size_t k = 0; k < a[i].size(); ++k) {
                if (std::isnan(a[i][k])) continue;
                EXPECT_NEAR(b[i].at(k), a[i][k], 1e-9 * std::max(1.0, std::abs(a[i][k])))
                    << f << " row " << i;
            }
    }
    fs::remove_all(parts);
    fs::remove_all(dir);
}

TEST(Sets, BadInputNamesTheFileTheLineAndTheKey) {
    sph::test::TempCase c("sets");
    sph::test::writeMinimalCase(c);
    const std::string head = std::string(sph::test::minimalControlDict) + // lines 1-3
                             "functions:\n"                               // 4
                             "  midLine:\n"                               // 5
                             "    type: sets\n"                           // 6
                             "    sets:\n"                                // 7
                             "      vertical:\n"                          // 8
                             "        type: lineUniform\n"                // 9
                             "        start: [0.02, 0]\n";                // 10
    auto check = [&](const std::string& rest, int line, const std::string& key,
                     std::initializer_list<std::string> texts) {
        c.write("system/controlDict.yaml", head + rest);
        sph::test::checkInputError([&] { sph::readCase(c.dir()); }, "system/controlDict.yaml", line,
                                   key, texts);
    };
    check("        end: [0.02, 0.1]\n        nPoints: 1\n", 12,
          "functions.midLine.sets.vertical.nPoints", {"must be 2 (start and end) to 100000"});
    check("        end: [0.02, 0]\n        nPoints: 11\n", 11,
          "functions.midLine.sets.vertical.end", {"must differ from start"});
    check("        end: [0.02, 0.1]\n        nPoint: 11\n", 12,
          "functions.midLine.sets.vertical.nPoint", {"did you mean 'nPoints'?"});
    check("        end: [0.02, 0.1]\n        nPoints: 11\n        axis: distanse\n", 13,
          "functions.midLine.sets.vertical.axis",
          {"did you mean 'distance'?", "distance x y z xyz"});
    check("        end: [0.02, 0.1]\n        nPoints: 11\n        axis: x\n", 13,
          "functions.midLine.sets.vertical.axis", {"the line does not change x"});
    check("        end: [0.02, 0.1]\n        nPoints: 11\n    frame: water\n", 6,
          "functions.midLine.frame", {"'water' is not a wall set", "Wall sets: walls"});
    check("        end: [0.02, 0.1]\n        nPoints: 11\n    fields: [p, U, p]\n", 13,
          "functions.midLine.fields", {"'p' is listed twice"});
}
