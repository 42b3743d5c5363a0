// pressureSensors in the solver's own runs: area means on the floor and a side wall of the
// hydrostatic tank against rho0 g (H - y), and the time filter of an impact on the damBreak
// tutorial's far wall against the trailing mean of the sensor's every-step signal.

#include "CaseFixture.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace fs = std::filesystem;
using sph::test::copyCaseForThisTest;
using sph::test::readColumns;
using sph::test::readText;
using sph::test::replaceInFile;
using sph::test::runSolver;

TEST(PressureSensorRuns, HydrostaticTankFloorAndWall) {
    // cases/hydrostaticTank (H = 0.3 m, dp = 0.01, h = 0.04, hydrostatic start), 1 s: a 10 cm
    // sensor (in 2D a segment) on the floor mid-tank and one on the right wall centred 0.1 m
    // up. The pressure is linear over each, so its area mean is rho0 g (H - y) at the
    // centre: within 1 % of rho0 g H, the probe's bound in RecommendedSetup and Sets (the
    // surface sits g H^2 / (2 c0^2) low, 0.24 %, and the acoustic noise adds under 0.6 %);
    // the 0.05 s mean too.
    const fs::path dir = copyCaseForThisTest(SPH_SOURCE_DIR "/cases/hydrostaticTank", "ps");
    replaceInFile(dir / "system/controlDict.yaml", "endTime: 6", "endTime: 1");
    replaceInFile(dir / "system/controlDict.yaml", "functions:\n",
                  "functions:\n"
                  "  transducers:\n"
                  "    type: pressureSensors\n"
                  "    writeControl: runTime\n"
                  "    writeInterval: 0.01\n"
                  "    timeFilter: 0.05\n"
                  "    sensors:\n"
                  "      floor: {centre: [0.2, 0], normal: [0, 1], side: 0.1}\n"
                  "      wall: {centre: [0.4, 0.1], normal: [-1, 0], diameter: 0.1}\n");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const double rho0 = 1000.0, g = 9.81, H = 0.3;
    for (const char* file : {"p", "pFiltered"}) {
        SCOPED_TRACE(file);
        const auto rows = readColumns(dir / "postProcessing/transducers/0" / file);
        ASSERT_GE(rows.size(), 100u);
        for (const auto& r : rows) {
            EXPECT_NEAR(r.at(1), rho0 * g * H, 0.01 * rho0 * g * H) << "t = " << r[0];
            EXPECT_NEAR(r.at(2), rho0 * g * (H - 0.1), 0.01 * rho0 * g * H) << "t = " << r[0];
        }
    }
    const std::string header = readText(dir / "postProcessing/transducers/0/pFiltered");
    EXPECT_NE(header.find("# Each sensor's mean over the last 0.05 s"), std::string::npos);
    EXPECT_NE(header.find("Sensor 0 floor at (0.2 0 0), normal (0 1 0), a segment 0.1 m: the "
                          "mean of 20 points"),
              std::string::npos)
        << header;
    fs::remove_all(dir);
}

TEST(PressureSensorRuns, TimeFilterIsTheTrailingMeanOfEveryStep) {
    // The damBreak tutorial's surge hits the far wall at about 0.3 s and runs up it. A 2 cm
    // sensor on that wall, 1 cm up, written every 2 ms with its 5 ms filter, and the same
    // sensor unfiltered at every step: the filter, integrated at every step (not only at its
    // own samples, which would alias the impact's ringing), is the trapezoidal trailing mean of
    // the every-step signal, up to the bin that the window's start cuts (counted in proportion
    // to its part: an error of at most the window's largest |p| over the 64 bins) and the
    // written digits.
    const fs::path dir = copyCaseForThisTest(SPH_SOURCE_DIR "/tutorials/damBreak", "ps");
    replaceInFile(dir / "system/controlDict.yaml", "endTime: 1", "endTime: 0.45");
    const std::string sensor =
        "    sensors:\n      farWall: {centre: [0.584, 0.01], normal: [-1, 0], side: 0.02}\n";
    replaceInFile(dir / "system/controlDict.yaml", "functions:\n",
                  "functions:\n"
                  "  transducer:\n    type: pressureSensors\n    writeControl: runTime\n"
                  "    writeInterval: 0.002\n    timeFilter: 0.005\n" +
                      sensor +
                      "  everyStep:\n    type: pressureSensors\n    writeControl: timeStep\n"
                      "    writeInterval: 1\n" +
                      sensor);
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    const auto raw = readColumns(dir / "postProcessing/everyStep/0/p");
    const auto filtered = readColumns(dir / "postProcessing/transducer/0/pFiltered");
    ASSERT_GT(raw.size(), 1000u);
    ASSERT_GT(filtered.size(), 200u);
    const double window = 0.005;
    double peak = 0.0;
    std::size_t checked = 0, i = 0;
    for (const auto& row : filtered) {
        const double t = row[0];
        while (i + 1 < raw.size() && raw[i][0] < t) ++i;
        ASSERT_EQ(raw[i][0], t) << "the filter's samples are steps";
        if (t < 0.2) continue;
        // The trapezoids of the every-step signal from t - window to t, the first cut.
        double integral = 0.0, largest = 0.0;
        std::size_t k = i;
        for (; k > 0 && raw[k - 1][0] > t - window; --k) {
            integral += 0.5 * (raw[k][0] - raw[k - 1][0]) * (raw[k][1] + raw[k - 1][1]);
            largest = std::max(largest, std::abs(raw[k][1]));
        }
        ASSERT_GT(k, 0u);
        const double a = t - window, t0 = raw[k - 1][0], t1 = raw[k][0];
        const double pa = raw[k - 1][1] + (raw[k][1] - raw[k - 1][1]) * (a - t0) / (t1 - t0);
        integral += 0.5 * (t1 - a) * (pa + raw[k][1]);
        largest = std::max({largest, std::abs(raw[k - 1][1]), std::abs(raw[i][1])});
        peak = std::max(peak, largest);
        EXPECT_NEAR(row[1], integral / window, largest / 64.0 + 1e-6 * largest + 1e-3)
            << "t = " << t;
        ++checked;
    }
    EXPECT_GT(checked, 100u);
    EXPECT_GT(peak, 500.0) << "the surge reached the sensor";
    fs::remove_all(dir);
}
