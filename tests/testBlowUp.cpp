// A run that blows up stops with exit status 2 and a message naming the time, the step, a
// particle's id and position and the likely cause, and leaves every time directory written
// before it complete and readable, the series file listing only those, and no temporary file.

#include "CaseFixture.hpp"
#include "io/VtkParticleIO.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <regex>
#include <set>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using sph::test::copyCaseForThisTest;
using sph::test::readText;
using sph::test::replaceInFile;
using sph::test::runSolver;

namespace {

class BlowUp : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = copyCaseForThisTest(SPH_SOURCE_DIR "/tutorials/damBreak", "blowup");
        // Write often, so that several time directories are there before the blow-up.
        replaceInFile(control(), "\nwriteInterval: [0-9.eE+-]+", "\nwriteInterval: 0.01");
        replaceInFile(control(), "\nendTime: 1", "\nendTime: 0.5");
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir_);
    }
    fs::path control() const { return dir_ / "system/controlDict.yaml"; }

    /// Run the solver; expect exit status 2 and return the log.
    std::string runAndExpectBlowUp() {
        const int status = runSolver(SPH_SOLVER, dir_, dir_ / "log");
        const std::string log = readText(dir_ / "log");
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << "status " << status << "\n"
                                                                   << log;
        EXPECT_NE(log.find("FOAM FATAL ERROR"), std::string::npos) << log;
        EXPECT_EQ(log.find("\nEnd\n"), std::string::npos) << log;
        return log;
    }

    /// The message's time, step, particle id and position; checks they are there and plausible.
    double checkMessage(const std::string& log, const std::string& what) {
        std::smatch m;
        const std::regex re(what + R"( at time ([0-9.eE+-]+) s \(step ([0-9]+)\): particle )"
                                   R"(([0-9]+) near \(([^)]*)\))");
        EXPECT_TRUE(std::regex_search(log, m, re)) << "no '" << what << "' message in\n" << log;
        if (m.empty()) return 0.0;
        const double time = std::stod(m[1]);
        EXPECT_GT(time, 0.0);
        EXPECT_GT(std::stoul(m[2]), 0u);
        EXPECT_LT(std::stoul(m[3]), 3200u) << "a water particle (ids 0..3199)";
        EXPECT_FALSE(m[4].str().empty());
        EXPECT_NE(log.find("Likely causes: the time step is too large"), std::string::npos) << log;
        EXPECT_NE(log.find("The time directories written so far are intact."), std::string::npos)
            << log;
        return time;
    }

    /// Every time directory on disk is complete, readable and listed in the series file, which
    /// lists nothing else and nothing at or after the blow-up; no temporary file is left.
    void checkOutputIntact(double blowUpTime, std::size_t atLeast) {
        const fs::path pvd = dir_ / (dir_.filename().string() + ".pvd");
        const std::string series = readText(pvd);
        EXPECT_NE(series.find("</VTKFile>"), std::string::npos) << series;
        std::set<std::string> listed;
        const std::regex entry(
            R"re(timestep="([^"]+)" part="[0-9]+" name="[a-z]+" file="([^"]+)")re");
        for (auto it = std::sregex_iterator(series.begin(), series.end(), entry);
             it != std::sregex_iterator(); ++it) {
            EXPECT_LT(std::stod((*it)[1]), blowUpTime) << series;
            const std::string file = (*it)[2];
            listed.insert(file);
            ASSERT_TRUE(fs::is_regular_file(dir_ / file)) << file;
            const sph::VtpParticles p = sph::readVtp(dir_ / file);
            const std::size_t expected = file.ends_with("walls.vtp") ? 2043 : 3200;
            EXPECT_LE(p.points.size(), expected) << file;
            EXPECT_GT(p.points.size(), expected - 50) << file;
            EXPECT_EQ(p.id.size(), p.points.size()) << file;
        }
        std::size_t directories = 0;
        for (const auto& e : fs::recursive_directory_iterator(dir_)) {
            EXPECT_NE(e.path().extension(), ".tmp") << "a temporary file was left: " << e.path();
            if (e.path().extension() == ".vtp") {
                EXPECT_TRUE(listed.count(fs::relative(e.path(), dir_).string()))
                    << e.path() << " is not in the series file";
            }
        }
        for (const auto& e : fs::directory_iterator(dir_))
            if (e.is_directory() && fs::exists(e.path() / "water.vtp")) ++directories;
        EXPECT_GE(directories, atLeast) << "time directories written before the blow-up";
        EXPECT_EQ(listed.size(), 2 * directories);
    }

    fs::path dir_;
};

TEST_F(BlowUp, DensityBeyondMaxDensityErrorStops) {
    // A speed of sound of 3 m/s (the tutorial's 25 / 8): the column compresses by more than
    // the default bound of 10 % as it falls.
    replaceInFile(dir_ / "constant/physicalProperties.yaml", "c0: 25", "c0: 3");
    const std::string log = runAndExpectBlowUp();
    const double t = checkMessage(log, "the density error exceeded maxDensityError = 0.3");
    EXPECT_NE(log.find("speed of sound c0 = 3 m/s"), std::string::npos) << log;
    EXPECT_NE(log.find("is compressed by rho/rho0 - 1 = "), std::string::npos) << log;
    checkOutputIntact(t, 3);
}

TEST_F(BlowUp, NonFiniteValueStops) {
    // A sound run to 0.02 s, then a restart from it with an absurd stiffness (k1 = 1e308 Pa)
    // and the density bound out of the way: the first step's accelerations overflow.
    replaceInFile(control(), "\nendTime: 0.5", "\nendTime: 0.02");
    ASSERT_EQ(runSolver(SPH_SOLVER, dir_, dir_ / "log.first"), 0) << readText(dir_ / "log.first");
    replaceInFile(control(), "\nendTime: 0.02", "\nendTime: 0.5");
    replaceInFile(control(), "startFrom: startTime", "startFrom: latestTime");
    replaceInFile(control(), "adjustTimeStep: yes", "adjustTimeStep: no");
    replaceInFile(control(), "deltaT: 1.0e-5", "deltaT: 1.0e-5\nmaxDensityError: 1.0e300");
    replaceInFile(dir_ / "constant/physicalProperties.yaml", "c0: 25", "stiffness: 1.0e308");
    const std::string log = runAndExpectBlowUp();
    const double t = checkMessage(log, "the solution blew up");
    EXPECT_GT(t, 0.02);
    EXPECT_NE(log.find("has a non-finite value"), std::string::npos) << log;
    checkOutputIntact(t, 3);
}

} // namespace
