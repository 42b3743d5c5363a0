#pragma once
// What the rigid-body tests share (testRigidBody.cpp, testRigidBodyContact.cpp): a case from
// cases/hydrostaticTank with given particles, a small tank of water far from the bodies, a
// body's rigidBody.dat and restart file, a set's fields by id, and a stopped and restarted
// run expected bitwise the whole one.

#include "CaseFixture.hpp"
#include "io/PvtpFile.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <string>
#include <vector>

namespace sph::test {

namespace fs = std::filesystem;

inline constexpr double g = 9.81;

/// A case from cases/hydrostaticTank's physics (water, c0 = 25 m/s, dp = 0.01 m, Wendland C2
/// at 4 dp, continuity with Fourtakas diffusion) with these particles and controlDict.
inline fs::path makeCase(const std::string& tag, const std::string& particles,
                         const std::string& controlDict, const std::string& integrator = "",
                         const std::string& domain = "") {
    const fs::path dir = copyCaseForThisTest(SPH_SOURCE_DIR "/cases/hydrostaticTank", tag);
    std::ofstream(dir / "0/particles.yaml") << particles;
    std::ofstream(dir / "system/controlDict.yaml") << "application: sphFoam\n" << controlDict;
    if (!integrator.empty())
        replaceInFile(dir / "system/sphSchemes.yaml", "integrator: symplecticEuler",
                      "integrator: " + integrator);
    if (!domain.empty())
        std::ofstream(dir / "constant/particleProperties.yaml", std::ios::app) << domain;
    return dir;
}

/// A small tank of water at rest, far (1 m) from anything else: the case needs a fluid.
inline const std::string farWater = "water:\n"
                                    "  type: fluid\n"
                                    "  initialPressure: hydrostatic\n"
                                    "  shapes:\n"
                                    "    - box: {min: [0, 0], max: [0.1, 0.05]}\n"
                                    "tank:\n"
                                    "  type: wall\n"
                                    "  shapes:\n"
                                    "    - boxWalls: {min: [0, 0], max: [0.1, 0.1], faces: [xMin, "
                                    "xMax, yMin]}\n";

/// A vector of a rigidBodies restart file (every number with 17 digits): the first body's key,
/// or that of the body named.
inline Vec3 stateVector(const fs::path& file, const std::string& key,
                        const std::string& body = "") {
    std::string text = readText(file);
    if (!body.empty()) text = text.substr(std::min(text.size(), text.find("\n" + body + ":\n")));
    std::smatch m;
    const std::regex re("\n  " + key + ": \\[([^,]+), ([^,]+), ([^\\]]+)\\]");
    if (!std::regex_search(text, m, re)) return Vec3::Constant(std::nan(""));
    return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
}

/// The rows of postProcessing/<body>/0/rigidBody.dat: time, x y z, qw qx qy qz, U, omega, F,
/// M, fluid F (columns 0, 1-3, 4-7, 8-10, 11-13, 14-16, 17-19, 20-22).
inline std::vector<std::vector<double>> bodyRows(const fs::path& dir, const std::string& body) {
    return readColumns(dir / "postProcessing" / body / "0" / "rigidBody.dat");
}

/// A set at a written time, by id: position and velocity (6 a particle).
inline std::vector<double> fieldsById(const fs::path& timeDir, const std::string& set) {
    const VtpParticles in = readTimeDirectorySet(timeDir, set);
    std::vector<std::size_t> order(in.id.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return in.id[a] < in.id[b]; });
    std::vector<double> out;
    for (const std::size_t i : order)
        for (const double v : {static_cast<double>(in.id[i]), in.points[i].x(), in.points[i].y(),
                               in.points[i].z(), in.velocity[i].x(), in.velocity[i].y(),
                               in.velocity[i].z(), in.density[i], in.pressure[i]})
            out.push_back(v);
    return out;
}

/// Of fieldsById's: the ids, positions and velocities alone (not the extrapolated pressure).
inline std::vector<double> kinematics(const std::vector<double>& fields) {
    std::vector<double> out;
    for (std::size_t k = 0; k + 8 < fields.size(); k += 9)
        out.insert(out.end(), fields.begin() + static_cast<std::ptrdiff_t>(k),
                   fields.begin() + static_cast<std::ptrdiff_t>(k + 7));
    return out;
}

inline bool bitwiseEqual(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

/// The lines of a rigidBodies file that start with `key`.
inline std::string stateLine(const fs::path& file, const std::string& key) {
    std::smatch m;
    const std::string text = readText(file);
    return std::regex_search(text, m, std::regex("\n  " + key + ": [^\n]*")) ? m.str() : "";
}

/// Runs `whole` to `end`, and its copy `part` to `stop` and then on to `end` from there
/// (startFrom latestTime), and expects the restart's time `end` bitwise the whole run's: the
/// bodies' file (every number to 17 digits) and every field of the water and the box.
inline void expectRestartBitwise(const fs::path& whole, const fs::path& part,
                                 const std::string& stop, const std::string& end) {
    const auto endAt = [](const fs::path& c, const std::string& t) {
        replaceInFile(c / "system/controlDict.yaml", "\nendTime: [^ \n]+", "\nendTime: " + t);
    };
    endAt(whole, end);
    fs::remove_all(part);
    sph::test::copyCase(whole, part);
    ASSERT_EQ(runSolver(SPH_SOLVER, whole, whole / "log"), 0) << readText(whole / "log");
    endAt(part, stop);
    ASSERT_EQ(runSolver(SPH_SOLVER, part, part / "log"), 0) << readText(part / "log");
    endAt(part, end);
    replaceInFile(part / "system/controlDict.yaml", "startFrom: startTime",
                  "startFrom: latestTime");
    ASSERT_EQ(runSolver(SPH_SOLVER, part, part / "log2"), 0) << readText(part / "log2");
    ASSERT_NE(readText(part / "log2").find("restarting from time " + stop), std::string::npos)
        << readText(part / "log2");
    EXPECT_EQ(readText(part / end / "rigidBodies"), readText(whole / end / "rigidBodies"));
    for (const std::string set : {"water", "box"})
        EXPECT_TRUE(bitwiseEqual(fieldsById(part / end, set), fieldsById(whole / end, set))) << set;
}

} // namespace sph::test
