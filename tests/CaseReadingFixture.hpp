#pragma once
// Test helper for reading case files: a minimal valid case to start from, and a check that an
// InputError names the file, the 1-based line, the key and what is wrong.

#include "CaseFixture.hpp"
#include "case/CaseConfig.hpp"
#include "core/Error.hpp"

#include <functional>
#include <gtest/gtest.h>
#include <initializer_list>
#include <string>

namespace sph::test {

inline constexpr const char* minimalControlDict = "endTime: 1\n"
                                                  "deltaT: 1.0e-4\n"
                                                  "writeInterval: 0.1\n";
inline constexpr const char* minimalParticleProperties = "dimension: 2\n"
                                                         "spacing: 0.01\n";
inline constexpr const char* minimalPhysicalProperties = "rho0: 1000\n"
                                                         "equationOfState:\n"
                                                         "  c0: 20\n";
inline constexpr const char* minimalG = "value: [0, -9.81]\n";
// A 0.05 m x 0.1 m water column (5 x 10 particles) in a tank open at the top.
inline constexpr const char* minimalParticles =
    "water:\n"
    "  type: fluid\n"
    "  shapes:\n"
    "    - box: {min: [0, 0], max: [0.05, 0.1]}\n"
    "walls:\n"
    "  type: wall\n"
    "  shapes:\n"
    "    - boxWalls: {min: [0, 0], max: [0.1, 0.1], faces: [xMin, xMax, yMin]}\n";

/// A complete, valid, small case; a test then overwrites the file it is about.
inline void writeMinimalCase(const TempCase& c) {
    c.write("system/controlDict.yaml", minimalControlDict);
    c.write("system/sphSchemes.yaml", "{}\n");
    c.write("constant/particleProperties.yaml", minimalParticleProperties);
    c.write("constant/physicalProperties.yaml", minimalPhysicalProperties);
    c.write("constant/g.yaml", minimalG);
    c.write("0/particles.yaml", minimalParticles);
}

inline ParticleProperties twoD(double spacing = 0.01) {
    ParticleProperties p;
    p.dimension = 2;
    p.spacing = spacing;
    p.supportRadius = 2.0 * spacing;
    return p;
}

inline bool endsWith(const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

/// Run `f`, which must throw InputError, and check what the error names.
inline void checkInputError(const std::function<void()>& f, const std::string& fileEnd, int line,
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

} // namespace sph::test
