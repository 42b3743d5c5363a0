// Faults in a parallel run behave as in a serial one (docs/reliability.md): a blow-up on any
// process stops every process with one message, naming the particle, and keeps every time
// written before; a full disk on any process stops them all with exit status 4, leaving only
// whole time directories; SIGTERM writes a last time directory and stops every process at
// the same step. Nothing is left waiting in a collective, nothing half-written is listed.

#include "ParallelFixture.hpp"
#include "io/VtkParticleIO.hpp"
#include "simulation/TimeLoop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <gtest/gtest.h>
#include <regex>
#include <sys/wait.h>
#include <thread>

namespace sph {
namespace {

namespace fs = std::filesystem;
using test::readText;
using test::runParallel;
using test::writeDecomposeParDict;

fs::path damBreakOnTwo(const std::string& tag, const std::string& endTime,
                       const std::string& writeInterval) {
    const fs::path dir = test::shortCopy("damBreak", tag, endTime, writeInterval);
    writeDecomposeParDict(dir, 2, "simple", "[2, 1, 1]");
    return dir;
}

/// The times the series lists, each of which must be whole (its .pvtp and every piece).
std::vector<std::string> listedTimes(const fs::path& dir) {
    const std::string series = readText(dir / (dir.filename().string() + ".pvd"));
    std::vector<std::string> times;
    const std::regex entry("file=\"([^/\"]+)/water\\.pvtp\"");
    for (auto it = std::sregex_iterator(series.begin(), series.end(), entry);
         it != std::sregex_iterator(); ++it)
        times.push_back((*it)[1]);
    return times;
}

void expectWhole(const fs::path& dir, const std::vector<std::string>& times) {
    std::vector<std::string> whole;
    for (const auto& [t, name] : listTimeDirectories(dir, {"water", "walls"}))
        whole.push_back(name);
    for (const std::string& t : times)
        EXPECT_NE(std::find(whole.begin(), whole.end(), t), whole.end()) << t << " is listed";
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

TEST(ParallelFaults, ABlowUpStopsEveryProcessWithOneMessage) {
    // c0 = 3 m/s (the tutorial's 25 / 8): the falling column compresses beyond 30 %.
    const fs::path dir = damBreakOnTwo("blowup", "0.5", "0.01");
    test::replaceInFile(dir / "constant/physicalProperties.yaml", "c0: 25", "c0: 3");
    const int status = runParallel(2, dir, dir / "log");
    const std::string log = readText(dir / "log");
    EXPECT_EQ(WEXITSTATUS(status), 2) << log;
    EXPECT_EQ(count(log, "FOAM FATAL ERROR"), 1u) << log;
    EXPECT_TRUE(std::regex_search(
        log, std::regex(R"(the density error exceeded maxDensityError = 0.3 at time [0-9.e+-]+ s )"
                        R"(\(step [0-9]+\): particle [0-9]+ near \([^)]*\) is compressed by)")))
        << log;
    const auto times = listedTimes(dir);
    EXPECT_GE(times.size(), 2u);
    expectWhole(dir, times);
    fs::remove_all(dir);
}

TEST(ParallelFaults, ARestartFileWrongInOneProcessesShareIsSkippedByEvery) {
    // A parallel restart's checks are each process's for its share of a set's ids
    // (Simulation::shareOf): a NaN density on the last id (rank 1's share on 2 processes), or
    // on the first (rank 0's), is found by one process only. Every process must still skip the
    // time together, with its message, and restart from the one before, not wait forever for
    // the one that stopped.
    for (const bool last : {true, false}) {
        SCOPED_TRACE(last ? "the last id" : "the first id");
        const fs::path dir = damBreakOnTwo(last ? "nanlast" : "nanfirst", "0.02", "0.01");
        ASSERT_EQ(test::runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
        const fs::path file = dir / "0.02" / "water.vtp";
        const VtpParticles in = readVtp(file);
        ParticleSet s("water", ParticleKind::fluid);
        for (std::size_t i = 0; i < in.points.size(); ++i)
            s.add(in.points[i], in.velocity[i], in.mass[i], in.density[i], in.id[i]);
        const auto [lo, hi] = std::minmax_element(s.id.begin(), s.id.end());
        s.rho[static_cast<std::size_t>((last ? hi : lo) - s.id.begin())] = NAN;
        writeVtp(s, file, in.time, VtpEncoding{});
        test::replaceInFile(dir / "system/controlDict.yaml", "startFrom: startTime",
                            "startFrom: latestTime");
        test::replaceInFile(dir / "system/controlDict.yaml", "\nendTime: [^ \n]+",
                            "\nendTime: 0.03");
        ASSERT_EQ(runParallel(2, dir, dir / "log2"), 0) << readText(dir / "log2");
        const std::string log = readText(dir / "log2");
        EXPECT_NE(log.find("skipping time directory 0.02: "), std::string::npos) << log;
        EXPECT_NE(log.find("has the density nan"), std::string::npos) << log;
        EXPECT_NE(log.find("restarting from time 0.01\n"), std::string::npos) << log;
        EXPECT_EQ(listedTimes(dir).back(), "0.03");
        fs::remove_all(dir);
    }
}

TEST(ParallelFaults, ACaseFaultInOneProcessesPartIsAnErrorOfEveryProcess) {
    // Each process checks the part of the fluid it keeps as the case is read: water inside the
    // obstacle (a second box of it, three particles wide, at x = 0.29-0.3 m) is an error of
    // every process, exit 1, one message, the serial run's but for the particle it names (the
    // lowest rank's first: each process checks every second particle first).
    const fs::path dir = damBreakOnTwo("faultInAPart", "0.01", "0.01");
    test::replaceInFile(dir / "0/particles.yaml", "max: \\[0.1461, 0.292\\]\\}",
                        "max: [0.1461, 0.292]}\n    - box: {min: [0.29, 0.0], max: [0.3, 0.01]}");
    const int serial = test::runSolver(SPH_SOLVER, dir, dir / "log");
    const int parallel = runParallel(2, dir, dir / "log2");
    const std::string one = readText(dir / "log"), two = readText(dir / "log2");
    EXPECT_EQ(WEXITSTATUS(serial), 1) << one;
    EXPECT_EQ(WEXITSTATUS(parallel), 1) << two;
    const std::regex what(R"(particles.yaml: 'water': the fluid overlaps the wall set 'walls': )"
                          R"(a fluid particle at \(0.29[0-9]* 0.00[0-9]* 0\) is closer than dp/2 )"
                          R"(to a wall particle)");
    EXPECT_TRUE(std::regex_search(one, what)) << one;
    EXPECT_TRUE(std::regex_search(two, what)) << two;
    EXPECT_EQ(count(two, "FOAM FATAL IO ERROR"), 1u) << two;
    fs::remove_all(dir);
}

TEST(ParallelFaults, AnIdInTwoPiecesReadByTwoProcessesIsFound) {
    // Each process reads and checks its own pieces of a time (rank r the pieces k = r mod P);
    // an id given twice, once in each process's piece, is found where the set's share of ids
    // meets (uniqueIds), and the time is skipped by every process.
    const fs::path dir = damBreakOnTwo("twicePieces", "0.02", "0.01");
    ASSERT_EQ(runParallel(2, dir, dir / "log"), 0) << readText(dir / "log");
    const fs::path first = dir / "processor0" / "0.02" / "water.vtp",
                   second = dir / "processor1" / "0.02" / "water.vtp";
    const VtpParticles a = readVtp(first), b = readVtp(second);
    ASSERT_FALSE(a.id.empty());
    ASSERT_FALSE(b.id.empty());
    ParticleSet s("water", ParticleKind::fluid);
    for (std::size_t i = 0; i < b.points.size(); ++i)
        s.add(b.points[i], b.velocity[i], b.mass[i], b.density[i], i == 0 ? a.id[0] : b.id[i]);
    writeVtp(s, second, b.time, VtpEncoding{});
    test::replaceInFile(dir / "system/controlDict.yaml", "startFrom: startTime",
                        "startFrom: latestTime");
    ASSERT_EQ(runParallel(2, dir, dir / "log2"), 0) << readText(dir / "log2");
    const std::string log = readText(dir / "log2");
    EXPECT_NE(log.find("skipping time directory 0.02: "), std::string::npos) << log;
    EXPECT_NE(log.find("(id " + std::to_string(a.id[0]) +
                       ") has the id of another particle of this time"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("restarting from time 0.01\n"), std::string::npos) << log;
    fs::remove_all(dir);
}

TEST(ParallelFaults, ARestartThatCanReadNoTimeStartsEveryProcessAsAFreshRunWould) {
    // Every process frees its initial particles before a restart reads a time; when every time
    // is refused (rho0 changed: every mass is another case's), each makes its own again from
    // the case, and the run is the fresh serial run's, bit for bit.
    const fs::path dir = damBreakOnTwo("refusedAll", "0.02", "0.01");
    ASSERT_EQ(runParallel(2, dir, dir / "log"), 0) << readText(dir / "log");
    test::replaceInFile(dir / "constant/physicalProperties.yaml", "rho0: 1000", "rho0: 1100");
    test::replaceInFile(dir / "system/controlDict.yaml", "startFrom: startTime",
                        "startFrom: latestTime");
    ASSERT_EQ(runParallel(2, dir, dir / "log2"), 0) << readText(dir / "log2");
    const std::string log = readText(dir / "log2");
    EXPECT_EQ(count(log, "skipping time directory "), 3u) << log;
    EXPECT_NE(log.find("no complete time directory written yet, starting from 0"),
              std::string::npos)
        << log;
    const fs::path serial = test::shortCopy("damBreak", "refusedSerial", "0.02", "0.01");
    test::replaceInFile(serial / "constant/physicalProperties.yaml", "rho0: 1000", "rho0: 1100");
    ASSERT_EQ(test::runSolver(SPH_SOLVER, serial, serial / "log"), 0) << readText(serial / "log");
    for (const char* set : {"water", "walls"})
        EXPECT_TRUE(test::bitwiseEqualFields(dir / "0.02", serial / "0.02", set));
    fs::remove_all(dir);
    fs::remove_all(serial);
}

TEST(ParallelFaults, AFullDiskStopsEveryProcessAndKeepsEveryCompleteTime) {
    // A file-size limit (as testDataSafety's) on every process: time 0's pieces (20 kB) fit,
    // 0.01's (100 kB) not.
    const fs::path dir = damBreakOnTwo("fulldisk", "0.03", "0.01");
    // mpirun gives its processes the default signal handlers: each ignores SIGXFSZ itself.
    const std::string cmd =
        "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " SPH_MPIEXEC
        " --oversubscribe -np 2 bash -c 'ulimit -f 100; trap \"\" XFSZ; exec " SPH_SOLVER
        " -parallel -case " +
        dir.string() + "' > " + (dir / "log").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    const std::string log = readText(dir / "log");
    EXPECT_EQ(WEXITSTATUS(status), 4) << log;
    EXPECT_EQ(count(log, "FOAM FATAL ERROR"), 1u) << log;
    EXPECT_TRUE(std::regex_search(log, std::regex(R"(cannot write .*processor[01]/0\.01/)")))
        << log;
    EXPECT_EQ(listedTimes(dir), std::vector<std::string>{"0"});
    expectWhole(dir, {"0"});
    // Space freed: the run restarts from 0 and reaches the end.
    test::replaceInFile(dir / "system/controlDict.yaml", "startFrom: startTime",
                        "startFrom: latestTime");
    ASSERT_EQ(runParallel(2, dir, dir / "log2"), 0) << readText(dir / "log2");
    EXPECT_EQ(listedTimes(dir), (std::vector<std::string>{"0", "0.01", "0.02", "0.03"}));
    fs::remove_all(dir);
}

TEST(ParallelFaults, SigtermWritesAndStopsEveryProcessAtOneStep) {
    const fs::path dir = damBreakOnTwo("sigterm", "1", "0.05");
    const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 exec " +
                            std::string(SPH_MPIEXEC) +
                            " --oversubscribe -np 2 " SPH_SOLVER " -parallel -case " +
                            dir.string() + " > " + (dir / "log").string() + " 2>&1";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    // Once the run has written its first time after 0, stop it as a batch system would.
    for (int i = 0; i < 600 && !fs::exists(dir / "0.05" / "water.pvtp"); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    kill(pid, SIGTERM); // mpirun passes it to every process
    int status = 0;
    waitpid(pid, &status, 0);
    const std::string log = readText(dir / "log");
    EXPECT_NE(log.find("SIGTERM received, time directory written"), std::string::npos) << log;
    EXPECT_NE(log.find("\nEnd\n"), std::string::npos) << log;
    const auto times = listedTimes(dir);
    ASSERT_GE(times.size(), 3u) << log; // 0, 0.05 and the stop's own
    expectWhole(dir, times);
    // The last time restarts.
    test::replaceInFile(dir / "system/controlDict.yaml", "startFrom: startTime",
                        "startFrom: latestTime");
    test::replaceInFile(dir / "system/controlDict.yaml", "\nendTime: [^ \n]+", "\nendTime: 0.3");
    ASSERT_EQ(runParallel(2, dir, dir / "log2"), 0) << readText(dir / "log2");
    EXPECT_NE(readText(dir / "log2").find("restarting from time " + times.back()),
              std::string::npos);
    fs::remove_all(dir);
}

} // namespace
} // namespace sph
