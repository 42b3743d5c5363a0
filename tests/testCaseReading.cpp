// Reading and validating a case: the defaults of every file, the damBreak tutorial, and the
// errors, each naming the file, the 1-based line, the key and what is wrong with it.

#include "CaseFixture.hpp"
#include "case/CaseConfig.hpp"
#include "core/Error.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "io/VtkParticleIO.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <functional>
#include <gtest/gtest.h>
#include <initializer_list>
#include <string>

namespace sph {
namespace {

using test::TempCase;

// ---------------------------------------------------------------------------------------------
// Helpers

constexpr const char* minimalControlDict = "endTime: 1\n"
                                           "deltaT: 1.0e-4\n"
                                           "writeInterval: 0.1\n";
constexpr const char* minimalParticleProperties = "dimension: 2\n"
                                                  "spacing: 0.01\n";
constexpr const char* minimalPhysicalProperties = "rho0: 1000\n"
                                                  "equationOfState:\n"
                                                  "  c0: 20\n";
constexpr const char* minimalG = "value: [0, -9.81]\n";
// A 0.05 m x 0.1 m water column (5 x 10 particles) in a tank open at the top.
constexpr const char* minimalParticles =
    "water:\n"
    "  type: fluid\n"
    "  shapes:\n"
    "    - box: {min: [0, 0], max: [0.05, 0.1]}\n"
    "walls:\n"
    "  type: wall\n"
    "  shapes:\n"
    "    - boxWalls: {min: [0, 0], max: [0.1, 0.1], faces: [xMin, xMax, yMin]}\n";

/// A complete, valid, small case; a test then overwrites the file it is about.
void writeMinimalCase(const TempCase& c) {
    c.write("system/controlDict.yaml", minimalControlDict);
    c.write("system/sphSchemes.yaml", "{}\n");
    c.write("constant/particleProperties.yaml", minimalParticleProperties);
    c.write("constant/physicalProperties.yaml", minimalPhysicalProperties);
    c.write("constant/g.yaml", minimalG);
    c.write("0/particles.yaml", minimalParticles);
}

ParticleProperties twoD(double spacing = 0.01) {
    ParticleProperties p;
    p.dimension = 2;
    p.spacing = spacing;
    p.supportRadius = 2.0 * spacing;
    return p;
}

bool endsWith(const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

/// Run `f`, which must throw InputError, and check what the error names.
void checkInputError(const std::function<void()>& f, const std::string& fileEnd, int line,
                     const std::string& key, std::initializer_list<std::string> texts) {
    try {
        f();
    } catch (const InputError& e) {
        EXPECT_TRUE(endsWith(e.file(), fileEnd)) << "file() is '" << e.file() << "'";
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_EQ(e.key(), key) << e.what();
        for (const std::string& t : texts)
            EXPECT_NE(std::string(e.what()).find(t), std::string::npos)
                << "'" << e.what() << "' lacks '" << t << "'";
        return;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
        return;
    }
    ADD_FAILURE() << "expected InputError, nothing was thrown";
}

#define EXPECT_INPUT_ERROR(statement, fileEnd, line, key, ...)                                     \
    do {                                                                                           \
        SCOPED_TRACE(#statement);                                                                  \
        checkInputError([&] { statement; }, fileEnd, line, key, {__VA_ARGS__});                    \
    } while (0)

// ---------------------------------------------------------------------------------------------
// Each file read, defaults applied

TEST(CaseReading, ControlDictMinimalGetsDefaults) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", minimalControlDict);
    const ControlDict d = readControlDict(c.path("system/controlDict.yaml"));
    EXPECT_EQ(d.startFrom, StartFrom::startTime);
    EXPECT_DOUBLE_EQ(d.startTime, 0.0);
    EXPECT_DOUBLE_EQ(d.endTime, 1.0);
    EXPECT_DOUBLE_EQ(d.deltaT, 1.0e-4);
    EXPECT_TRUE(d.adjustTimeStep);
    EXPECT_DOUBLE_EQ(d.maxCo, 0.25);
    EXPECT_DOUBLE_EQ(d.maxDeltaT, 1.0);
    EXPECT_EQ(d.writeControl, WriteControl::adjustableRunTime);
    EXPECT_DOUBLE_EQ(d.writeInterval, 0.1);
    EXPECT_EQ(d.writeFormat, WriteFormat::binary);
    EXPECT_EQ(d.timePrecision, 6);
    EXPECT_DOUBLE_EQ(d.maxDensityError, 0.3);
}

TEST(CaseReading, ControlDictReadsEveryKey) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", "application: sphFoam\n"
                                       "startFrom: latestTime\n"
                                       "startTime: 0.5\n"
                                       "endTime: 2\n"
                                       "deltaT: 1.0e-5\n"
                                       "adjustTimeStep: no\n"
                                       "maxCo: 0.1\n"
                                       "maxDeltaT: 1.0e-3\n"
                                       "writeControl: timeStep\n"
                                       "writeInterval: 100\n"
                                       "writeFormat: ascii\n"
                                       "timePrecision: 8\n"
                                       "maxDensityError: 0.05\n");
    const ControlDict d = readControlDict(c.path("system/controlDict.yaml"));
    EXPECT_EQ(d.startFrom, StartFrom::latestTime);
    EXPECT_DOUBLE_EQ(d.startTime, 0.5);
    EXPECT_DOUBLE_EQ(d.endTime, 2.0);
    EXPECT_DOUBLE_EQ(d.deltaT, 1.0e-5);
    EXPECT_FALSE(d.adjustTimeStep);
    EXPECT_DOUBLE_EQ(d.maxCo, 0.1);
    EXPECT_DOUBLE_EQ(d.maxDeltaT, 1.0e-3);
    EXPECT_EQ(d.writeControl, WriteControl::timeStep);
    EXPECT_DOUBLE_EQ(d.writeInterval, 100.0);
    EXPECT_EQ(d.writeFormat, WriteFormat::ascii);
    EXPECT_EQ(d.timePrecision, 8);
    EXPECT_DOUBLE_EQ(d.maxDensityError, 0.05);
}

TEST(CaseReading, SphSchemesEmptyMappingGetsDefaults) {
    TempCase c("cr");
    c.write("system/sphSchemes.yaml", "# every model at its default\n{}\n");
    const SphSchemes s = readSphSchemes(c.path("system/sphSchemes.yaml"));
    EXPECT_EQ(s.kernel, "cubicSpline");
    EXPECT_EQ(s.integrator, "symplecticEuler");
    EXPECT_EQ(s.wallModel, "adami");
    EXPECT_EQ(s.viscosity.model, "artificial");
    EXPECT_DOUBLE_EQ(s.viscosity.alpha, 0.02);
}

TEST(CaseReading, SphSchemesChosenModels) {
    TempCase c("cr");
    c.write("system/sphSchemes.yaml", "viscosity: {model: artificial}\n");
    const SphSchemes a = readSphSchemes(c.path("system/sphSchemes.yaml"));
    EXPECT_EQ(a.viscosity.model, "artificial");
    EXPECT_DOUBLE_EQ(a.viscosity.alpha, 0.02);

    c.write("system/sphSchemes.yaml", "kernel: wendlandC2\n"
                                      "integrator: leapfrog\n"
                                      "wallModel: adami\n"
                                      "viscosity:\n"
                                      "  model: laplacian\n");
    const SphSchemes s = readSphSchemes(c.path("system/sphSchemes.yaml"));
    EXPECT_EQ(s.kernel, "wendlandC2");
    EXPECT_EQ(s.integrator, "leapfrog");
    EXPECT_EQ(s.viscosity.model, "laplacian");
}

TEST(CaseReading, ParticlePropertiesSupportRadiusDefaultsToTwiceSpacing) {
    TempCase c("cr");
    c.write("constant/particleProperties.yaml", minimalParticleProperties);
    const ParticleProperties p = readParticleProperties(c.path("constant/particleProperties.yaml"));
    EXPECT_EQ(p.dimension, 2);
    EXPECT_DOUBLE_EQ(p.spacing, 0.01);
    EXPECT_DOUBLE_EQ(p.supportRadius, 0.02);
    EXPECT_DOUBLE_EQ(p.smoothingLength(), 0.01);
    EXPECT_FALSE(p.domainMin.has_value());
    EXPECT_FALSE(p.domainMax.has_value());
}

TEST(CaseReading, ParticlePropertiesRatioRadiusAndDomain) {
    TempCase c("cr");
    c.write("constant/particleProperties.yaml", "dimension: 3\n"
                                                "spacing: 0.01\n"
                                                "supportRadiusRatio: 1.5\n"
                                                "domain:\n"
                                                "  min: [-1, -2, -3]\n"
                                                "  max: [1, 2, 3]\n");
    const ParticleProperties p = readParticleProperties(c.path("constant/particleProperties.yaml"));
    EXPECT_EQ(p.dimension, 3);
    EXPECT_DOUBLE_EQ(p.supportRadius, 0.015);
    ASSERT_TRUE(p.domainMin && p.domainMax);
    EXPECT_EQ(*p.domainMin, Vec3(-1, -2, -3));
    EXPECT_EQ(*p.domainMax, Vec3(1, 2, 3));

    c.write("constant/particleProperties.yaml", "dimension: 2\n"
                                                "spacing: 0.01\n"
                                                "supportRadius: 0.025\n");
    EXPECT_DOUBLE_EQ(
        readParticleProperties(c.path("constant/particleProperties.yaml")).supportRadius, 0.025);
}

TEST(CaseReading, PhysicalPropertiesC0GivesTaitStiffness) {
    TempCase c("cr");
    c.write("constant/physicalProperties.yaml", minimalPhysicalProperties);
    c.write("constant/g.yaml", minimalG);
    const PhysicalProperties p = readPhysicalProperties(c.path("constant/physicalProperties.yaml"),
                                                        c.path("constant/g.yaml"), 2);
    EXPECT_DOUBLE_EQ(p.rho0, 1000.0);
    EXPECT_DOUBLE_EQ(p.nu, 0.0);
    EXPECT_EQ(p.eos.model, "tait");
    EXPECT_DOUBLE_EQ(p.eos.rho0, 1000.0);
    EXPECT_DOUBLE_EQ(p.eos.exponent, 7.0);
    EXPECT_DOUBLE_EQ(p.eos.stiffness, 1000.0 * 20.0 * 20.0 / 7.0);
    EXPECT_TRUE(p.eos.clampNegativePressure);
    EXPECT_EQ(p.g, Vec3(0.0, -9.81, 0.0)); // 2D: padded with z = 0
}

TEST(CaseReading, PhysicalPropertiesLinearAndStiffness) {
    TempCase c("cr");
    c.write("constant/g.yaml", "value: [-9.81, 0, 0]\n"); // any axis can be vertical
    c.write("constant/physicalProperties.yaml", "rho0: 1000\n"
                                                "nu: 1.0e-6\n"
                                                "equationOfState:\n"
                                                "  model: linear\n"
                                                "  c0: 10\n"
                                                "  clampNegativePressure: no\n");
    const PhysicalProperties lin = readPhysicalProperties(
        c.path("constant/physicalProperties.yaml"), c.path("constant/g.yaml"), 3);
    EXPECT_EQ(lin.eos.model, "linear");
    EXPECT_DOUBLE_EQ(lin.nu, 1.0e-6);
    EXPECT_DOUBLE_EQ(lin.eos.stiffness, 1000.0 * 10.0 * 10.0);
    EXPECT_FALSE(lin.eos.clampNegativePressure);
    EXPECT_EQ(lin.g, Vec3(-9.81, 0.0, 0.0));

    c.write("constant/physicalProperties.yaml", "rho0: 998\n"
                                                "equationOfState:\n"
                                                "  stiffness: 5.0e4\n"
                                                "  exponent: 3\n");
    const PhysicalProperties k = readPhysicalProperties(c.path("constant/physicalProperties.yaml"),
                                                        c.path("constant/g.yaml"), 3);
    EXPECT_DOUBLE_EQ(k.eos.stiffness, 5.0e4);
    EXPECT_DOUBLE_EQ(k.eos.exponent, 3.0);
    EXPECT_DOUBLE_EQ(k.eos.rho0, 998.0);
}

TEST(CaseReading, ParticleSetsBoxAndBoxWalls) {
    TempCase c("cr");
    c.write("0/particles.yaml",
            "water:\n"
            "  type: fluid\n"
            "  velocity: [0.5, 0]\n"
            "  shapes:\n"
            "    - box: {min: [0, 0], max: [0.05, 0.1]}\n"
            "walls:\n"
            "  type: wall\n"
            "  shapes:\n"
            "    - boxWalls: {min: [0, 0], max: [0.1, 0.1], faces: [xMin, xMax, yMin]}\n"
            "lid:\n"
            "  type: wall\n"
            "  condition: slip\n"
            "  velocity: [1, 0]\n"
            "  shapes:\n"
            "    - boxWalls: {min: [0, 0], max: [0.1, 0.1], faces: [yMax], layers: 3}\n");
    const auto sets = readParticleSets(c.path("0/particles.yaml"), twoD());
    ASSERT_EQ(sets.size(), 3u);
    EXPECT_EQ(sets[0].name, "water");
    EXPECT_EQ(sets[0].kind, ParticleKind::fluid);
    EXPECT_EQ(sets[0].velocity, Vec3(0.5, 0, 0));
    EXPECT_EQ(sets[0].positions.size(), 5u * 10u);
    EXPECT_EQ(sets[0].positions.front(), Vec3(0.005, 0.005, 0.0));

    EXPECT_EQ(sets[1].name, "walls");
    EXPECT_EQ(sets[1].kind, ParticleKind::wall);
    EXPECT_EQ(sets[1].condition, WallCondition::noSlip);
    EXPECT_EQ(sets[1].velocity, Vec3::Zero());
    // Two layers (support radius 2 dp): (2 + 10 + 2) x (2 + 10) minus the 10 x 10 inside.
    EXPECT_EQ(sets[1].positions.size(), 14u * 12u - 100u);

    EXPECT_EQ(sets[2].condition, WallCondition::slip);
    EXPECT_EQ(sets[2].velocity, Vec3(1, 0, 0));
    EXPECT_EQ(sets[2].positions.size(), 3u * 10u);
    for (const auto& s : sets)
        for (const Vec3& x : s.positions) EXPECT_EQ(x.z(), 0.0);
}

TEST(CaseReading, ParticleSetsFromCsvAndVtpFiles) {
    TempCase c("cr");
    c.write("constant/fluid.csv", "x,y\n"
                                  "# a comment\n"
                                  "\n"
                                  "0.1, 0.2\n"
                                  "0.3,0.4\r\n");
    ParticleSet in("in", ParticleKind::fluid);
    in.add(Vec3(1, 2, 3), Vec3::Zero(), 1.0, 1000.0, 0);
    in.add(Vec3(4, 5, 6), Vec3::Zero(), 1.0, 1000.0, 1);
    writeVtp(in, c.path("constant/walls.vtp"), 0.0, WriteFormat::ascii);
    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - file: constant/fluid.csv\n"
                                "walls:\n"
                                "  type: wall\n"
                                "  shapes:\n"
                                "    - file: constant/walls.vtp\n");
    const auto sets = readParticleSets(c.path("0/particles.yaml"), twoD());
    ASSERT_EQ(sets.size(), 2u);
    ASSERT_EQ(sets[0].positions.size(), 2u);
    EXPECT_EQ(sets[0].positions[0], Vec3(0.1, 0.2, 0.0));
    EXPECT_EQ(sets[0].positions[1], Vec3(0.3, 0.4, 0.0));
    ASSERT_EQ(sets[1].positions.size(), 2u);
    EXPECT_EQ(sets[1].positions[1], Vec3(4, 5, 0)); // 2D: z dropped
}

TEST(CaseReading, DamBreakTutorial) {
    // Only what the tutorial is about (its geometry), not its tunable numbers.
    const CaseConfig c = readCase(std::filesystem::path(SPH_SOURCE_DIR) / "tutorials/damBreak");
    EXPECT_EQ(c.particles.dimension, 2);
    EXPECT_DOUBLE_EQ(c.particles.spacing, 0.00365);
    EXPECT_GT(c.particles.supportRadius, c.particles.spacing);
    EXPECT_EQ(c.physics.g, Vec3(0.0, -9.81, 0.0));
    EXPECT_GT(c.control.endTime, c.control.startTime);

    std::size_t fluid = 0, wall = 0;
    for (const ParticleSetSpec& s : c.sets) {
        (s.kind == ParticleKind::fluid ? fluid : wall) += s.positions.size();
        for (const Vec3& x : s.positions) EXPECT_EQ(x.z(), 0.0);
    }
    const auto water = std::find_if(c.sets.begin(), c.sets.end(),
                                    [](const ParticleSetSpec& s) { return s.name == "water"; });
    ASSERT_NE(water, c.sets.end());
    EXPECT_EQ(water->kind, ParticleKind::fluid);
    EXPECT_EQ(water->positions.size(), 40u * 80u); // 0.1461 m x 0.292 m at dp = 0.00365 m
    EXPECT_EQ(fluid, 3200u);
    EXPECT_GT(wall, 0u);
}

TEST(CaseReading, MinimalCaseReads) {
    TempCase c("cr");
    writeMinimalCase(c);
    const CaseConfig cfg = readCase(c.dir());
    EXPECT_EQ(cfg.caseDir, c.dir());
    ASSERT_EQ(cfg.sets.size(), 2u);
    EXPECT_EQ(cfg.sets[0].positions.size(), 50u);
    EXPECT_EQ(cfg.sets[1].positions.size(), 68u);
}

// ---------------------------------------------------------------------------------------------
// Files that cannot be read

TEST(CaseReading, MissingFile) {
    TempCase c("cr");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 0,
                       "", "file not found");

    writeMinimalCase(c);
    std::filesystem::remove(c.path("constant/g.yaml"));
    EXPECT_INPUT_ERROR(readCase(c.dir()), "constant/g.yaml", 0, "", "file not found");
}

TEST(CaseReading, MissingCaseDirectory) {
    TempCase c("cr");
    EXPECT_INPUT_ERROR(readCase(c.path("noSuchCase")), "noSuchCase", 0, "",
                       "case directory not found");
}

TEST(CaseReading, EmptyFile) {
    TempCase c("cr");
    c.write("system/sphSchemes.yaml", "");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 0, "",
                       "the file is empty");
    c.write("system/sphSchemes.yaml", "# only a comment\n\n");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 0, "",
                       "the file is empty");
}

TEST(CaseReading, BrokenYamlSyntax) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", "endTime: 1\n"
                                       "deltaT: 1.0e-4\n"
                                       "  writeInterval: 0.1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 3,
                       "", "YAML syntax error");
    c.write("system/controlDict.yaml", "endTime: 1\n"
                                       "\tdeltaT: 1.0e-4\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 2,
                       "", "YAML syntax error", "tab");
}

TEST(CaseReading, TopLevelNotAMapping) {
    TempCase c("cr");
    c.write("constant/g.yaml", "# gravity\n[0, -9.81]\n");
    c.write("constant/physicalProperties.yaml", minimalPhysicalProperties);
    EXPECT_INPUT_ERROR(readPhysicalProperties(c.path("constant/physicalProperties.yaml"),
                                              c.path("constant/g.yaml"), 2),
                       "g.yaml", 2, "", "expected a mapping");
}

// ---------------------------------------------------------------------------------------------
// Values of the wrong type or shape

TEST(CaseReading, TextWhereNumberBelongs) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", "endTime: 1\n"
                                       "deltaT: small\n"
                                       "writeInterval: 0.1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 2,
                       "deltaT", "expected a number, found 'small'");
}

TEST(CaseReading, WrongTypesOfOtherKinds) {
    TempCase c("cr");
    c.write("constant/particleProperties.yaml", "dimension: 2.5\nspacing: 0.01\n");
    EXPECT_INPUT_ERROR(readParticleProperties(c.path("constant/particleProperties.yaml")),
                       "particleProperties.yaml", 1, "dimension",
                       "expected an integer, found '2.5'");

    c.write("system/controlDict.yaml", std::string(minimalControlDict) + "adjustTimeStep: maybe\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "adjustTimeStep", "expected yes/no");

    c.write("system/controlDict.yaml", "endTime: [1, 2]\ndeltaT: 1\nwriteInterval: 1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 1,
                       "endTime", "expected a number, found a list");

    c.write("system/controlDict.yaml", "endTime:\ndeltaT: 1\nwriteInterval: 1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 1,
                       "endTime", "has no value");
}

TEST(CaseReading, ScalarWhereVectorBelongs) {
    TempCase c("cr");
    c.write("constant/physicalProperties.yaml", minimalPhysicalProperties);
    c.write("constant/g.yaml", "# gravity\nvalue: -9.81\n");
    EXPECT_INPUT_ERROR(readPhysicalProperties(c.path("constant/physicalProperties.yaml"),
                                              c.path("constant/g.yaml"), 2),
                       "g.yaml", 2, "value", "expected a vector of 2 numbers, such as [0, 0]");
}

TEST(CaseReading, VectorOfWrongLength) {
    TempCase c("cr");
    c.write("constant/physicalProperties.yaml", minimalPhysicalProperties);
    c.write("constant/g.yaml", "value: [0, 0, -9.81]\n");
    EXPECT_INPUT_ERROR(readPhysicalProperties(c.path("constant/physicalProperties.yaml"),
                                              c.path("constant/g.yaml"), 2),
                       "g.yaml", 1, "value", "(the case is 2D), found 3 components");

    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  velocity: [1, 0, 0]\n"
                                "  shapes:\n"
                                "    - box: {min: [0, 0], max: [0.05, 0.1]}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 3,
                       "water.velocity", "found 3 components");

    c.write("constant/g.yaml", "value: [0, g]\n");
    EXPECT_INPUT_ERROR(readPhysicalProperties(c.path("constant/physicalProperties.yaml"),
                                              c.path("constant/g.yaml"), 2),
                       "g.yaml", 1, "value", "component 2 is not a number");
}

// ---------------------------------------------------------------------------------------------
// Unknown keys and names

TEST(CaseReading, UnknownKeyDidYouMean) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", std::string(minimalControlDict) + "timePrecison: 8\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "timePrecison", "unknown key", "did you mean 'timePrecision'?",
                       "Valid keys here are:");

    c.write("system/sphSchemes.yaml", "viscosity:\n"
                                      "  model: artificial\n"
                                      "  alpah: 0.1\n");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 3,
                       "viscosity.alpah", "did you mean 'alpha'?");
}

TEST(CaseReading, MisspeltRequiredKey) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", "# run control\n"
                                       "endTme: 1\n"
                                       "deltaT: 1.0e-4\n"
                                       "writeInterval: 0.1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 2,
                       "endTme", "unknown key", "did you mean 'endTime'?");

    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - box: {mn: [0, 0], max: [0.05, 0.1]}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 4,
                       "water.shapes[0].box.mn", "did you mean 'min'?");
}

TEST(CaseReading, KeysOfAnotherModelAreUnknown) {
    TempCase c("cr");
    c.write("system/sphSchemes.yaml", "viscosity:\n"
                                      "  model: laplacian\n"
                                      "  alpha: 0.1\n");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 3,
                       "viscosity.alpha", "unknown key");

    c.write("constant/g.yaml", minimalG);
    c.write("constant/physicalProperties.yaml", "rho0: 1000\n"
                                                "equationOfState:\n"
                                                "  model: linear\n"
                                                "  c0: 20\n"
                                                "  exponent: 7\n");
    EXPECT_INPUT_ERROR(readPhysicalProperties(c.path("constant/physicalProperties.yaml"),
                                              c.path("constant/g.yaml"), 2),
                       "physicalProperties.yaml", 5, "equationOfState.exponent", "unknown key");
}

TEST(CaseReading, MissingRequiredKey) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", "endTime: 1\nwriteInterval: 0.1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 1,
                       "deltaT", "required key is missing");

    // 'max' is a key of its own, not a misspelt 'min'.
    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - box: {max: [0.05, 0.1]}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 4,
                       "water.shapes[0].box.min", "required key is missing");
}

TEST(CaseReading, UnknownModelNameListsValidOnes) {
    TempCase c("cr");
    c.write("system/sphSchemes.yaml", "# schemes\nkernel: cubic\n");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 2,
                       "kernel", "unknown value 'cubic'",
                       "Valid values are: cubicSpline wendlandC2");

    c.write("system/sphSchemes.yaml", "integrator: leapFrg\n");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 1,
                       "integrator", "did you mean 'leapfrog'?", "leapfrog symplecticEuler");

    c.write("constant/physicalProperties.yaml", "rho0: 1000\n"
                                                "equationOfState:\n"
                                                "  model: tate\n"
                                                "  c0: 20\n");
    c.write("constant/g.yaml", minimalG);
    EXPECT_INPUT_ERROR(readPhysicalProperties(c.path("constant/physicalProperties.yaml"),
                                              c.path("constant/g.yaml"), 2),
                       "physicalProperties.yaml", 3, "equationOfState.model",
                       "did you mean 'tait'?", "linear tait");
}

TEST(CaseReading, UnknownShapeAndFace) {
    TempCase c("cr");
    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - boxWall: {min: [0, 0], max: [0.05, 0.1]}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 4,
                       "water.shapes[0].boxWall", "box, boxWalls, file",
                       "did you mean 'boxWalls'?");

    // Two shapes in one entry: the second needs its own '- '.
    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - box: {min: [0, 0], max: [0.05, 0.1]}\n"
                                "      file: constant/more.csv\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 5,
                       "water.shapes[0].file", "holds one shape", "already has 'box'");

    c.write("0/particles.yaml",
            "water:\n"
            "  type: fluid\n"
            "  shapes:\n"
            "    - box: {min: [0, 0], max: [0.05, 0.1]}\n"
            "walls:\n"
            "  type: wall\n"
            "  shapes:\n"
            "    - boxWalls: {min: [0, 0], max: [0.1, 0.1], faces: [xMin, zMin]}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 8,
                       "walls.shapes[0].boxWalls.faces", "unknown value 'zMin'",
                       "Valid values are: xMin xMax yMin yMax");
}

// ---------------------------------------------------------------------------------------------
// Values out of range

TEST(CaseReading, NegativeSpacing) {
    TempCase c("cr");
    c.write("constant/particleProperties.yaml", "dimension: 2\nspacing: -0.01\n");
    EXPECT_INPUT_ERROR(readParticleProperties(c.path("constant/particleProperties.yaml")),
                       "particleProperties.yaml", 2, "spacing", "must be positive");
}

TEST(CaseReading, ZeroDeltaT) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", "endTime: 1\ndeltaT: 0\nwriteInterval: 0.1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 2,
                       "deltaT", "must be positive");
}

TEST(CaseReading, MaxDensityErrorMustBePositive) {
    TempCase c("cr");
    for (const char* bad : {"0", "-0.1"}) {
        c.write("system/controlDict.yaml",
                std::string(minimalControlDict) + "maxDensityError: " + bad + "\n");
        EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml",
                           4, "maxDensityError", "must be positive");
    }
    c.write("system/controlDict.yaml", std::string(minimalControlDict) + "maxDensityError: x\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "maxDensityError", "expected a number");
}

TEST(CaseReading, SupportRadiusNotAboveSpacing) {
    TempCase c("cr");
    c.write("constant/particleProperties.yaml", "dimension: 2\n"
                                                "spacing: 0.01\n"
                                                "supportRadius: 0.005\n");
    EXPECT_INPUT_ERROR(readParticleProperties(c.path("constant/particleProperties.yaml")),
                       "particleProperties.yaml", 3, "supportRadius",
                       "must be larger than the spacing");

    c.write("constant/particleProperties.yaml", "dimension: 2\n"
                                                "spacing: 0.01\n"
                                                "supportRadiusRatio: 1\n");
    EXPECT_INPUT_ERROR(readParticleProperties(c.path("constant/particleProperties.yaml")),
                       "particleProperties.yaml", 3, "supportRadiusRatio", "must be larger than 1");

    c.write("constant/particleProperties.yaml", "dimension: 2\n"
                                                "spacing: 0.01\n"
                                                "supportRadius: 0.02\n"
                                                "supportRadiusRatio: 2\n");
    EXPECT_INPUT_ERROR(readParticleProperties(c.path("constant/particleProperties.yaml")),
                       "particleProperties.yaml", 4, "supportRadiusRatio", "not both");
}

// Found through the fuzz target (tests/fuzz, an input replayed under UBSan): supportRadiusRatio
// 1e300 made the default wall layer count an int out of range (undefined behaviour); a step
// count beyond size_t would have been the same.
TEST(CaseReading, SupportRadiusAtMostTenSpacings) {
    TempCase c("cr");
    for (const char* ratio : {"1e300", "10.5"}) {
        c.write("constant/particleProperties.yaml",
                std::string("dimension: 2\nspacing: 0.01\nsupportRadiusRatio: ") + ratio + "\n");
        EXPECT_INPUT_ERROR(readParticleProperties(c.path("constant/particleProperties.yaml")),
                           "particleProperties.yaml", 3, "supportRadiusRatio",
                           "must be at most 10 spacings");
    }
    c.write("constant/particleProperties.yaml",
            "dimension: 2\nspacing: 1e-300\nsupportRadius: 1e300\n");
    EXPECT_INPUT_ERROR(readParticleProperties(c.path("constant/particleProperties.yaml")),
                       "particleProperties.yaml", 3, "supportRadius",
                       "must be at most 10 spacings");
    c.write("constant/particleProperties.yaml",
            "dimension: 2\nspacing: 0.01\nsupportRadius: 0.1\n");
    EXPECT_DOUBLE_EQ(
        readParticleProperties(c.path("constant/particleProperties.yaml")).supportRadius, 0.1);
}

TEST(CaseReading, StepWriteIntervalWithinRange) {
    TempCase c("cr");
    c.write("system/controlDict.yaml",
            "endTime: 1\ndeltaT: 1.0e-4\nwriteControl: timeStep\nwriteInterval: 1e300\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "writeInterval", "at most 1e15");
    c.write("system/controlDict.yaml", std::string(minimalControlDict) +
                                           "functions:\n"
                                           "  i:\n"
                                           "    type: integrals\n"
                                           "    writeInterval: 1e20\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 7,
                       "functions.i.writeInterval", "at most 1e15");
}

TEST(CaseReading, EndTimeBeforeStartTime) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", "startTime: 2\n"
                                       "endTime: 1\n"
                                       "deltaT: 1.0e-4\n"
                                       "writeInterval: 0.1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 2,
                       "endTime", "must be after startTime");
}

TEST(CaseReading, WriteIntervalZero) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", "endTime: 1\ndeltaT: 1.0e-4\nwriteInterval: 0\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 3,
                       "writeInterval", "must be positive");

    c.write("system/controlDict.yaml", "endTime: 1\n"
                                       "deltaT: 1.0e-4\n"
                                       "writeControl: timeStep\n"
                                       "writeInterval: 2.5\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "writeInterval", "whole number of steps");
}

TEST(CaseReading, OtherControlDictBounds) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", std::string(minimalControlDict) + "maxCo: 1.5\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "maxCo", "at most 1");
    c.write("system/controlDict.yaml", std::string(minimalControlDict) + "timePrecision: 0\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "timePrecision", "between 1 and 17");
    c.write("system/controlDict.yaml", std::string(minimalControlDict) + "startTime: -1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "startTime", "must not be negative");
}

TEST(CaseReading, DimensionAndDomainBounds) {
    TempCase c("cr");
    c.write("constant/particleProperties.yaml", "dimension: 1\nspacing: 0.01\n");
    EXPECT_INPUT_ERROR(readParticleProperties(c.path("constant/particleProperties.yaml")),
                       "particleProperties.yaml", 1, "dimension", "must be 2 or 3");

    c.write("constant/particleProperties.yaml", "dimension: 2\n"
                                                "spacing: 0.01\n"
                                                "domain:\n"
                                                "  min: [0, 1]\n"
                                                "  max: [1, 1]\n");
    EXPECT_INPUT_ERROR(readParticleProperties(c.path("constant/particleProperties.yaml")),
                       "particleProperties.yaml", 5, "domain.max", "must be above min");
}

TEST(CaseReading, BothC0AndStiffness) {
    TempCase c("cr");
    c.write("constant/g.yaml", minimalG);
    c.write("constant/physicalProperties.yaml", "rho0: 1000\n"
                                                "equationOfState:\n"
                                                "  model: tait\n"
                                                "  c0: 20\n"
                                                "  stiffness: 1.0e5\n");
    EXPECT_INPUT_ERROR(readPhysicalProperties(c.path("constant/physicalProperties.yaml"),
                                              c.path("constant/g.yaml"), 2),
                       "physicalProperties.yaml", 4, "equationOfState.c0", "give either c0",
                       "stiffness", "one of the two");

    // Neither: reported at the sub-dictionary.
    c.write("constant/physicalProperties.yaml", "rho0: 1000\n"
                                                "equationOfState:\n"
                                                "  model: tait\n");
    EXPECT_INPUT_ERROR(readPhysicalProperties(c.path("constant/physicalProperties.yaml"),
                                              c.path("constant/g.yaml"), 2),
                       "physicalProperties.yaml", 3, "equationOfState.c0", "give either c0");
}

TEST(CaseReading, DuplicateKey) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", std::string(minimalControlDict) + "endTime: 2\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "endTime", "duplicate key (first given on line 1)");

    // A repeated set name would otherwise read the first set twice.
    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - box: {min: [0, 0], max: [0.05, 0.1]}\n"
                                "water:\n"
                                "  type: wall\n"
                                "  shapes:\n"
                                "    - box: {min: [0, 0], max: [0.05, 0.1]}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 5,
                       "water", "duplicate key (first given on line 1)");
}

TEST(CaseReading, KeyThatIsNotAWord) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", std::string(minimalControlDict) + "[a, b]: 1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "", "a key must be a word, found a list");
}

// ---------------------------------------------------------------------------------------------
// Particle sets

TEST(CaseReading, CsvFileWithBadRow) {
    TempCase c("cr");
    c.write("constant/fluid.csv", "x,y\n"
                                  "# comment\n"
                                  "0.1,0.2\n"
                                  "0.1,abc\n"
                                  "0.3,0.4\n");
    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - file: constant/fluid.csv\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "fluid.csv", 4, "",
                       "row 4 is not 2 comma-separated numbers (x,y)", "'0.1,abc'");

    c.write("constant/fluid.csv", "0.1,0.2\n0.1,0.2,0.3\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "fluid.csv", 2, "",
                       "row 2 is not 2 comma-separated numbers");

    std::filesystem::remove(c.path("constant/fluid.csv"));
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "fluid.csv", 0, "",
                       "not found");

    // Not a regular file: /dev/zero was read forever, a directory read as no rows.
    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - file: /dev/zero\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "/dev/zero", 0, "",
                       "not a regular file", "(the particle file of 'water.shapes[0].file' at ",
                       "particles.yaml:4)");
    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - file: constant\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "constant", 0, "",
                       "not a regular file");
}

TEST(CaseReading, ShapeBeyondTheParticleLimit) {
    // A spacing typo (1e-6 for 1e-2) is an error before any particle is made.
    TempCase c("cr");
    c.write("0/particles.yaml", minimalParticles);
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD(1e-6)), "particles.yaml",
                       4, "water.shapes[0].box", "the shape would hold 5000000000 particles");
    std::vector<std::string> warnings;
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD(), warnings, {60}),
                       "particles.yaml", 8, "walls.shapes[0].boxWalls",
                       "the shape would hold 68 particles", "(10 more)");
    // A huge number of layers counts too.
    c.write("0/particles.yaml", "water:\n  type: fluid\n  shapes:\n"
                                "    - box: {min: [0, 0], max: [0.05, 0.1]}\n"
                                "walls:\n  type: wall\n  shapes:\n"
                                "    - boxWalls: {min: [0, 0], max: [0.1, 0.1], layers: "
                                "2000000000}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 8,
                       "walls.shapes[0].boxWalls", "more than the case may hold");
}

TEST(CaseReading, NoFluidParticles) {
    TempCase c("cr");
    c.write("0/particles.yaml", "walls:\n"
                                "  type: wall\n"
                                "  shapes:\n"
                                "    - boxWalls: {min: [0, 0], max: [0.1, 0.1], faces: [yMin]}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 0,
                       "", "no fluid particles");
}

TEST(CaseReading, ShapeHoldingNoParticle) {
    TempCase c("cr");
    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - box: {min: [0, 0], max: [0.004, 0.1]}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 4,
                       "water.shapes[0].box", "holds no particle");

    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - box: {min: [0, 0], max: [0.05, 0.1], layers: 2}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 4,
                       "water.shapes[0].box.layers", "unknown key");
}

TEST(CaseReading, SetTypeMissingOrUnknown) {
    TempCase c("cr");
    c.write("0/particles.yaml", "water:\n"
                                "  type: liquid\n"
                                "  shapes:\n"
                                "    - box: {min: [0, 0], max: [0.05, 0.1]}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 2,
                       "water.type", "unknown value 'liquid'", "fluid wall");

    c.write("0/particles.yaml", "water:\n"
                                "  shapes:\n"
                                "    - box: {min: [0, 0], max: [0.05, 0.1]}\n");
    EXPECT_INPUT_ERROR(readParticleSets(c.path("0/particles.yaml"), twoD()), "particles.yaml", 2,
                       "water.type", "required key is missing");
}

// ---------------------------------------------------------------------------------------------
// Function objects under `functions`

TEST(CaseReading, FunctionObjectsReadWithDefaults) {
    TempCase c("cr");
    c.write("system/controlDict.yaml", std::string(minimalControlDict) +
                                           "functions:\n"
                                           "  wall:\n"
                                           "    type: probes\n"
                                           "    probeLocations: [[0.5, 0.01], [0.5, 0.1]]\n"
                                           "  front:\n"
                                           "    type: damBreakFront\n"
                                           "    writeControl: runTime\n"
                                           "    writeInterval: 0.01\n"
                                           "  sums:\n"
                                           "    type: integrals\n"
                                           "    writeControl: writeTime\n");
    const ControlDict d = readControlDict(c.path("system/controlDict.yaml"), 2);
    ASSERT_EQ(d.functions.size(), 3u);
    EXPECT_EQ(d.functions[0].name, "wall");
    EXPECT_EQ(d.functions[0].writeControl, FunctionObjectConfig::Control::timeStep);
    EXPECT_DOUBLE_EQ(d.functions[0].writeInterval, 1.0);
    const auto& probes = std::get<ProbesConfig>(d.functions[0].settings);
    EXPECT_EQ(probes.fields, (std::vector<std::string>{"p", "U"}));
    ASSERT_EQ(probes.locations.size(), 2u);
    EXPECT_EQ(probes.locations[1], Vec3(0.5, 0.1, 0.0));
    const auto& front = std::get<DamBreakFrontConfig>(d.functions[1].settings);
    EXPECT_EQ(front.direction, Vec3(1.0, 0.0, 0.0));
    EXPECT_EQ(d.functions[1].writeControl, FunctionObjectConfig::Control::runTime);
    EXPECT_EQ(functionObjectType(d.functions[2]), "integrals");
}

TEST(CaseReading, FunctionObjectErrors) {
    TempCase c("cr");
    const std::string head = std::string(minimalControlDict) + "functions:\n  wall:\n";
    c.write("system/controlDict.yaml", head + "    type: probe\n    probeLocations: [[0, 0]]\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 6,
                       "functions.wall.type", "did you mean 'probes'?",
                       "damBreakFront integrals probes surfaceElevation");

    c.write("system/controlDict.yaml",
            head + "    type: probes\n    probeLocations: [[0, 0], [1, 2, 3]]\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 7,
                       "functions.wall.probeLocations[1]", "found 3 components");

    c.write("system/controlDict.yaml",
            head + "    type: probes\n    fields: [p, T]\n    probeLocations: [[0, 0]]\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 7,
                       "functions.wall.fields", "unknown value 'T'", "p U rho");

    c.write("system/controlDict.yaml", head + "    type: integrals\n    writeInterval: 2.5\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 7,
                       "functions.wall.writeInterval", "whole number of steps");

    c.write("system/controlDict.yaml", head + "    type: integrals\n    fields: [p]\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 7,
                       "functions.wall.fields", "unknown key");
}

} // namespace
} // namespace sph
