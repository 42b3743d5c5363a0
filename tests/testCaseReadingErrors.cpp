// Reading a case that is wrong: each error names the file, the 1-based line, the key and what
// is wrong with it (files that cannot be read, wrong types, unknown keys and names, values out
// of range, particle sets, function objects).

#include "CaseReadingFixture.hpp"
#include "functionObjects/FunctionObject.hpp"

#include <gtest/gtest.h>
#include <string>

namespace sph {
namespace {

using test::checkInputError;
using test::minimalControlDict;
using test::minimalG;
using test::minimalParticles;
using test::minimalPhysicalProperties;
using test::TempCase;
using test::twoD;
using test::writeMinimalCase;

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

TEST(CaseReading, SecondDocumentAndUnreadableStart) {
    // Found by bin/fuzzCheck: a line starting with ',' after the comments made yaml-cpp's
    // LoadAll (then used to find a second document) loop forever; LoadFile reads no mapping.
    TempCase c("cr");
    c.write("system/controlDict.yaml", "# a comment\n,#T1 = 2 pi / w1\napplication: sphFoam\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 0,
                       "", "holds no 'key: value' lines that YAML reads");
    c.write("system/controlDict.yaml", "---\nendTime: 1\n--- # two\nendTime: 2\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 3,
                       "", "a second YAML document");
    // After '...' (the end of a document) anything but comments is another document, which
    // LoadFile had ignored; '...' and comments at the end are fine.
    c.write("system/controlDict.yaml", "endTime: 1\n...\n# notes\nendTime: 2\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 4,
                       "", "a second YAML document, after the end of the first ('...' on line 2)");
    c.write("system/controlDict.yaml", "endTime: 1\n...\n--- \nendTime: 2\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 3,
                       "", "a second YAML document");
    c.write("system/controlDict.yaml",
            "endTime: 1\ndeltaT: 1e-4\nwriteInterval: 0.1\n... # end\n# notes\n\n");
    EXPECT_EQ(readControlDict(c.path("system/controlDict.yaml"), 2).endTime, 1.0);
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

    // Two letters swapped count one edit: the typo is named, not "endTime is missing".
    c.write("system/controlDict.yaml", "endTmie: 1\ndeltaT: 1.0e-4\nwriteInterval: 0.1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 1,
                       "endTmie", "unknown key", "did you mean 'endTime'?");
    c.write("system/controlDict.yaml", "endTime: 1\ndetlaT: 1.0e-4\nwriteInterval: 0.1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 2,
                       "detlaT", "did you mean 'deltaT'?");
}

TEST(CaseReading, KeysOfAnotherModelAreUnknown) {
    TempCase c("cr");
    c.write("system/sphSchemes.yaml", "viscosity:\n"
                                      "  model: laplacian\n"
                                      "  alpha: 0.1\n");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 3,
                       "viscosity.alpha", "unknown key");
    c.write("system/sphSchemes.yaml", "viscosity: {model: morris, alpha: 0.1}\n");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 1,
                       "viscosity.alpha", "unknown key");
    c.write("system/sphSchemes.yaml", "viscosity: {model: laplacian, Cs: 0.1}\n");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 1,
                       "viscosity.Cs", "unknown key");
    c.write("system/sphSchemes.yaml", "viscosity: {model: laminarSPS, Cs: 0}\n");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 1,
                       "viscosity.Cs");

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

    c.write("system/sphSchemes.yaml", "viscosity:\n  model: moris\n");
    EXPECT_INPUT_ERROR(readSphSchemes(c.path("system/sphSchemes.yaml")), "sphSchemes.yaml", 2,
                       "viscosity.model", "did you mean 'morris'?",
                       "Valid values are: artificial laminarSPS laplacian morris");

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
                       "water.shapes[0].boxWall", "box, boxWalls, surface, fill, file",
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
    c.write("system/controlDict.yaml", std::string(minimalControlDict) + "writeFormat: raw\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "writeFormat", "ascii binary appended");
    c.write("system/controlDict.yaml", std::string(minimalControlDict) + "writeCompression: 1\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml")), "controlDict.yaml", 4,
                       "writeCompression", "yes/no");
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
    EXPECT_INPUT_ERROR(
        readParticleSets(c.path("0/particles.yaml"), twoD(), warnings, {60, "", {}, {}}),
        "particles.yaml", 8, "walls.shapes[0].boxWalls", "the shape would hold 68 particles",
        "(10 more)");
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

TEST(CaseReading, FunctionObjectErrors) {
    TempCase c("cr");
    const std::string head = std::string(minimalControlDict) + "functions:\n  wall:\n";
    c.write("system/controlDict.yaml", head + "    type: probe\n    probeLocations: [[0, 0]]\n");
    EXPECT_INPUT_ERROR(
        readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 6,
        "functions.wall.type", "did you mean 'probes'?",
        "damBreakFront forces integrals isoSurface particlesCsv pressureSensors probes sets "
        "surfaceElevation");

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

TEST(CaseReading, PressureSensorErrors) {
    TempCase c("cr");
    const std::string head = std::string(minimalControlDict) +
                             "functions:\n  wall:\n    type: pressureSensors\n    sensors:\n";
    const auto error = [&](const std::string& sensors, int line, const std::string& key,
                           const std::string& what) {
        c.write("system/controlDict.yaml", head + sensors);
        EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2),
                           "controlDict.yaml", line, key, what);
    };
    error("      P1: {centre: [0, 0], normal: [1, 0]}\n", 8, "functions.wall.sensors.P1.diameter",
          "diameter (a disc) or side (a square); in 2D either is the length");
    error("      P1: {centre: [0, 0], normal: [1, 0], diameter: 0.01, side: 0.01}\n", 8,
          "functions.wall.sensors.P1.side", "not both");
    error("      P1: {centre: [0, 0], normal: [0, 0], side: 0.01}\n", 8,
          "functions.wall.sensors.P1.normal", "zero vector");
    error("      P1: {centre: [0, 0], normal: [1, 0], side: -0.01}\n", 8,
          "functions.wall.sensors.P1.side", "must be positive");
    error("      P1: {centre: [0, 0], normal: [1, 0], side: 0.01, radius: 1}\n", 8,
          "functions.wall.sensors.P1.radius", "unknown key");
    error("      P1: {centre: [0, 0, 1], normal: [1, 0], side: 0.01}\n", 8,
          "functions.wall.sensors.P1.centre", "found 3 components");
    c.write("system/controlDict.yaml", std::string(minimalControlDict) +
                                           "functions:\n  wall:\n    type: pressureSensors\n"
                                           "    timeFilter: -1\n    sensors:\n"
                                           "      P1: {centre: [0, 0], normal: [1, 0], side: 1}\n");
    EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2), "controlDict.yaml", 7,
                       "functions.wall.timeFilter", "must not be negative");
}

TEST(CaseReading, IsoSurfaceAndParticlesCsvErrors) {
    TempCase c("cr");
    const std::string head = std::string(minimalControlDict) + "functions:\n  surface:\n";
    const auto error = [&](const std::string& keys, int line, const std::string& key,
                           const std::string& what) {
        c.write("system/controlDict.yaml", head + keys);
        EXPECT_INPUT_ERROR(readControlDict(c.path("system/controlDict.yaml"), 2),
                           "controlDict.yaml", line, key, what);
    };
    error("    type: isoSurface\n    isoValue: 1\n", 7, "functions.surface.isoValue",
          "must be below 1");
    error("    type: isoSurface\n    isoValue: 0\n", 7, "functions.surface.isoValue",
          "must be positive");
    error("    type: isoSurface\n    resolution: -0.01\n", 7, "functions.surface.resolution",
          "must be positive");
    error("    type: isoSurface\n    bounds: [[0, 0]]\n", 7, "functions.surface.bounds",
          "expected two points");
    error("    type: isoSurface\n    bounds: [[0, 1], [1, 0.5]]\n", 7, "functions.surface.bounds",
          "above the first in every coordinate");
    error("    type: isoSurface\n    isoValu: 0.5\n", 7, "functions.surface.isoValu",
          "did you mean 'isoValue'?");
    error("    type: particlesCsv\n    fields: [p]\n", 7, "functions.surface.fields",
          "unknown key. Valid keys here are: sets type writeControl");
    error("    type: isoSurface\n    resolutoin: 0.01\n", 7, "functions.surface.resolutoin",
          "did you mean 'resolution'?");
    error("    type: isoSurface\n    writeInterval: 10\n", 7, "functions.surface.writeInterval",
          "has no effect with writeControl writeTime (the default for isoSurface): give "
          "writeControl timeStep or runTime with it");
    error("    type: probes\n    writeControl: writeTime\n    writeInterval: 10\n"
          "    probeLocations: [[0, 0]]\n",
          8, "functions.surface.writeInterval",
          "has no effect with writeControl writeTime: give writeControl timeStep");
    error("    type: particlesCsv\n    writeControl: always\n", 7, "functions.surface.writeControl",
          "unknown value 'always'");

    // Both write with the fields by default; the sets must be the case's.
    writeMinimalCase(c);
    c.write("system/controlDict.yaml",
            head + "    type: isoSurface\n  table:\n    type: particlesCsv\n    sets: [water]\n");
    const CaseConfig config = readCase(c.dir());
    ASSERT_EQ(config.control.functions.size(), 2u);
    for (const FunctionObjectConfig& f : config.control.functions)
        EXPECT_EQ(f.writeControl, FunctionObjectConfig::Control::writeTime);
    const auto& iso = std::get<IsoSurfaceConfig>(config.control.functions[0].settings);
    EXPECT_EQ(iso.isoValue, 0.5);
    EXPECT_EQ(iso.resolution, 0.0); // spacing/2 at the run
    EXPECT_EQ(iso.dimension, 2);
    EXPECT_FALSE(iso.bounded);
    c.write("system/controlDict.yaml", head + "    type: particlesCsv\n    sets: [water, wals]\n");
    EXPECT_INPUT_ERROR(readCase(c.dir()), "controlDict.yaml", 6, "functions.surface.sets",
                       "'wals' is not a particle set of 0/particles.yaml. Sets: water walls");
}

} // namespace
} // namespace sph
