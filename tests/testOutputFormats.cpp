// End to end: sphFoam writes each writeFormat and writeCompression that controlDict names, and
// a run written by an earlier sphFoam in raw appended binary (tests/data/appendedFormatRun,
// commit 4280ff8) restarts and goes on in today's default format, in one series.

#include "CaseFixture.hpp"
#include "io/VtkParticleIO.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using sph::test::readText;
using sph::test::replaceInFile;
using sph::test::runSolver;

namespace {

const fs::path oldRun = fs::path(SPH_REFERENCE_DIR) / "appendedFormatRun";

/// A copy of the whole old run, written files included, named as the original (the series
/// file is <case>.pvd).
fs::path copyOldRun(const std::string& test) {
    const fs::path dir = fs::temp_directory_path() /
                         ("sphFoam-outputFormats-" + std::to_string(::getpid()) + "-" + test) /
                         "appendedFormatRun";
    fs::remove_all(dir.parent_path());
    fs::create_directories(dir.parent_path());
    fs::copy(oldRun, dir, fs::copy_options::recursive);
    return dir;
}

TEST(RestartFromEarlierVersions, GoesOnFromRawAppendedTimeDirectories) {
    const fs::path dir = copyOldRun("restart");
    ASSERT_NE(readText(dir / "0.02/water.vtp").find("<AppendedData encoding=\"raw\">"),
              std::string::npos);
    const sph::VtpParticles before = sph::readVtp(dir / "0.02/water.vtp");

    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log.restart"), 0) << readText(dir / "log.restart");
    EXPECT_NE(readText(dir / "log.restart").find("restarting from time 0.02"), std::string::npos)
        << readText(dir / "log.restart");

    // The new time directory is in today's default: inline binary, no appended section.
    const std::string text = readText(dir / "0.04/water.vtp");
    EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
    EXPECT_EQ(text.find("<AppendedData"), std::string::npos);
    const sph::VtpParticles after = sph::readVtp(dir / "0.04/water.vtp");
    EXPECT_DOUBLE_EQ(after.time, 0.04);
    ASSERT_EQ(after.points.size(), before.points.size());
    EXPECT_EQ(sph::readVtp(dir / "0.04/walls.vtp").points.size(), 228u);
    std::vector<std::int64_t> a = before.id, b = after.id;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << "the same particles go on";
    // Water settling at rest (spacing 0.02 m): it moved, by far less than a spacing.
    double moved = 0.0;
    for (std::size_t i = 0; i < after.points.size(); ++i) {
        const auto k = static_cast<std::size_t>(
            std::find(before.id.begin(), before.id.end(), after.id[i]) - before.id.begin());
        moved = std::max(moved, (after.points[i] - before.points[k]).norm());
    }
    EXPECT_GT(moved, 0.0);
    EXPECT_LT(moved, 0.01);

    // One series: the old files and the new.
    const std::string pvd = readText(dir / "appendedFormatRun.pvd");
    for (const char* t : {"timestep=\"0\"", "timestep=\"0.02\"", "timestep=\"0.04\""})
        EXPECT_NE(pvd.find(t), std::string::npos) << t << "\n" << pvd;
    fs::remove_all(dir.parent_path());
}

struct ControlDictFormat {
    const char* name;
    const char* lines; ///< appended to controlDict.yaml
    const char* format;
    bool compressed;
};

class WriteFormats : public ::testing::TestWithParam<ControlDictFormat> {};

TEST_P(WriteFormats, WritesWhatControlDictNames) {
    const ControlDictFormat& f = GetParam();
    const fs::path dir = sph::test::copyCaseForThisTest(oldRun, "writeFormats");
    const fs::path control = dir / "system/controlDict.yaml";
    replaceInFile(control, "startFrom: latestTime", "startFrom: startTime");
    replaceInFile(control, "endTime: 0.04", "endTime: 0.02");
    std::ofstream(control, std::ios::app) << f.lines;
    ASSERT_EQ(runSolver(SPH_SOLVER, dir, dir / "log"), 0) << readText(dir / "log");
    for (const char* file : {"0/water.vtp", "0.02/water.vtp", "0.02/walls.vtp"}) {
        const std::string text = readText(dir / file);
        EXPECT_NE(text.find(std::string("format=\"") + f.format + "\""), std::string::npos) << file;
        EXPECT_EQ(text.find("vtkZLibDataCompressor") != std::string::npos, f.compressed) << file;
        const sph::VtpParticles p = sph::readVtp(dir / file);
        EXPECT_EQ(p.points.size(),
                  std::string(file).find("walls") != std::string::npos ? 228u : 300u)
            << file;
    }
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    EveryWriteFormat, WriteFormats,
    ::testing::Values(ControlDictFormat{"defaultBinaryCompressed", "", "binary", true},
                      ControlDictFormat{"ascii", "writeFormat: ascii\n", "ascii", false},
                      ControlDictFormat{"binary", "writeFormat: binary\nwriteCompression: off\n",
                                        "binary", false},
                      ControlDictFormat{"appended",
                                        "writeFormat: appended\nwriteCompression: off\n",
                                        "appended", false},
                      ControlDictFormat{"appendedCompressed",
                                        "writeFormat: appended\nwriteCompression: yes\n",
                                        "appended", true}),
    [](const auto& info) { return std::string(info.param.name); });

} // namespace
