// Faults a long run survives: killed outright (SIGKILL) at any moment, it leaves only complete
// files and a series file that opens, and restarts from its last complete time; fluid that
// leaves the domain is removed, counted and logged, never a crash.

#include "CaseFixture.hpp"
#include "io/VtkParticleIO.hpp"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using sph::test::copyCaseForThisTest;
using sph::test::readText;
using sph::test::replaceInFile;
using sph::test::runSolver;

namespace {

class Faults : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = copyCaseForThisTest(SPH_SOURCE_DIR "/tutorials/damBreak", "faults");
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir_);
    }
    fs::path control() const { return dir_ / "system/controlDict.yaml"; }
    fs::path series() const { return dir_ / (dir_.filename().string() + ".pvd"); }

    /// How many time directories the series lists now (0 when there is no series yet).
    std::size_t countListed() const {
        const std::string pvd = readText(series());
        std::size_t n = 0;
        for (std::size_t at = pvd.find("walls.vtp\""); at != std::string::npos;
             at = pvd.find("walls.vtp\"", at + 1))
            ++n;
        return n;
    }

    /// Every file the series lists reads back whole; returns how many time directories it lists.
    std::size_t expectSeriesReadable() {
        const std::string pvd = readText(series());
        EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos) << "the series file is cut:\n" << pvd;
        const std::regex entry("file=\"([^\"]+)\"");
        std::size_t files = 0;
        for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry);
             it != std::sregex_iterator(); ++it, ++files) {
            const std::string file = (*it)[1];
            sph::VtpParticles p;
            EXPECT_NO_THROW(p = sph::readVtp(dir_ / file)) << file;
            EXPECT_EQ(p.points.size(), file.ends_with("walls.vtp") ? 2043u : 3200u) << file;
        }
        return files / 2;
    }

    fs::path dir_;
};

TEST_F(Faults, KilledOutrightLeavesCompleteFilesAndRestarts) {
    // Write every 5 steps, so that a kill often lands in a write; restart from the latest
    // complete time each time.
    replaceInFile(control(), "writeControl: adjustableRunTime", "writeControl: timeStep");
    replaceInFile(control(), "\nwriteInterval: [0-9.eE+-]+", "\nwriteInterval: 5");
    replaceInFile(control(), "startFrom: startTime", "startFrom: latestTime");
    std::size_t listed = 0;
    for (int k = 0; k < 5; ++k) {
        const pid_t pid = fork();
        if (pid == 0) {
            const std::string log = (dir_ / ("log." + std::to_string(k))).string();
            freopen(log.c_str(), "w", stdout);
            freopen(log.c_str(), "a", stderr);
            execl(SPH_SOLVER, SPH_SOLVER, "-case", dir_.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        // Once the run has written something new, kill it a moment later (in mid-run, often
        // in a write).
        for (int wait = 0; wait < 1200 && countListed() <= listed; ++wait)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        std::this_thread::sleep_for(std::chrono::milliseconds(50 + 97 * k));
        ASSERT_EQ(kill(pid, SIGKILL), 0);
        int status = 0;
        waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before the kill:\n"
                                         << readText(dir_ / ("log." + std::to_string(k)));
        SCOPED_TRACE("after kill " + std::to_string(k));
        const std::size_t now = expectSeriesReadable();
        EXPECT_GE(now, listed) << "a restart keeps what was written before";
        listed = now;
        if (k > 0) {
            EXPECT_NE(readText(dir_ / ("log." + std::to_string(k))).find("restarting from time"),
                      std::string::npos);
        }
    }
    EXPECT_GT(listed, 3u);
    // The last restart runs on to its end.
    const std::string pvd = readText(series());
    const std::regex timestep("timestep=\"([^\"]+)\"");
    std::string last;
    for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), timestep);
         it != std::sregex_iterator(); ++it)
        last = (*it)[1];
    replaceInFile(control(), "\nendTime: [0-9.eE+-]+",
                  "\nendTime: " + std::to_string(std::stod(last) + 0.001));
    ASSERT_EQ(runSolver(SPH_SOLVER, dir_, dir_ / "log.end"), 0) << readText(dir_ / "log.end");
    EXPECT_NE(readText(dir_ / "log.end").find("restarting from time"), std::string::npos);
    EXPECT_GT(expectSeriesReadable(), listed);
}

TEST_F(Faults, TheLogReachesTheFileLineByLine) {
    // One write, at the end of a 1 s run: killed in mid-run, the log file must already hold
    // the banner and the counts (tail -f follows a run from its start), not wait in a buffer.
    replaceInFile(control(), "\nwriteInterval: [0-9.eE+-]+", "\nwriteInterval: 1");
    const fs::path log = dir_ / "log";
    const pid_t pid = fork();
    if (pid == 0) {
        freopen(log.c_str(), "w", stdout);
        freopen(log.c_str(), "a", stderr);
        execl(SPH_SOLVER, SPH_SOLVER, "-case", dir_.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    bool started = false;
    for (int wait = 0; wait < 600 && !started; ++wait) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        started = readText(log).find("Particles: 3200 fluid") != std::string::npos;
    }
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(started) << "no banner in the log within 30 s of the start:\n" << readText(log);
    EXPECT_TRUE(WIFSIGNALED(status)) << "the run ended before the kill:\n" << readText(log);
    EXPECT_NE(readText(log).find("Exec   :"), std::string::npos) << readText(log);
}

TEST_F(Faults, FluidLeavingTheDomainIsRemovedCountedAndLogged) {
    // The column is thrown upwards at 6 m/s out of a domain that ends 1.6 cm above the walls.
    replaceInFile(dir_ / "0/particles.yaml", "velocity: \\[0, 0\\]", "velocity: [0, 6]");
    replaceInFile(dir_ / "constant/particleProperties.yaml", "dimension: 2",
                  "dimension: 2\ndomain: {min: [-0.1, -0.1], max: [0.7, 0.6]}");
    replaceInFile(control(), "\nendTime: [0-9.eE+-]+", "\nendTime: 0.08");
    replaceInFile(control(), "\nwriteInterval: [0-9.eE+-]+", "\nwriteInterval: 0.04");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir_, dir_ / "log"), 0) << readText(dir_ / "log");
    const std::string log = readText(dir_ / "log");
    EXPECT_TRUE(
        std::regex_search(log, std::regex("--> [0-9]+ fluid particle\\(s\\) left the domain "
                                          "at time [0-9.e-]+ and were removed \\(particle "
                                          "[0-9]+ at \\(")))
        << log;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("([0-9]+) particles left the domain\nEnd")))
        << log;
    const std::size_t removed = std::stoul(m[1]);
    EXPECT_GT(removed, 100u);
    EXPECT_EQ(sph::readVtp(dir_ / "0.08/water.vtp").points.size(), 3200 - removed);
    // The integrals function object counts them too: particles + removed = 3200 in every row.
    std::ifstream in(dir_ / "postProcessing/integrals/0/integrals");
    double lastRemoved = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        double t, mass, ke, pe, n, r;
        std::istringstream(line) >> t >> mass >> ke >> pe >> n >> r;
        EXPECT_EQ(n + r, 3200) << line;
        lastRemoved = r;
    }
    EXPECT_GT(lastRemoved, 0);
}

} // namespace
