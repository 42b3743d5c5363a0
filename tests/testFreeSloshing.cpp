// cases/freeSloshing: the first sloshing mode of a 0.6 m tank, 0.2 m deep, released at rest
// with its surface tilted (eta = 15 mm cos(pi x / L)); the gauge's period against linear
// theory, T1 = 2 pi / w1, w1^2 = g k1 tanh(k1 h), k1 = pi / L.

#include "CaseFixture.hpp"
#include "DampedSineFit.hpp"
#include "RunHelpers.hpp"
#include "case/CaseConfig.hpp"
#include "functionObjects/SurfaceElevation.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <numbers>

using namespace sph;

TEST(FreeSloshing, FirstModePeriodAgainstLinearTheory) {
    // The seed's setup (test::copyCaseWithSeedSetup); RecommendedSetup runs the case's own.
    const auto dir = test::copyCaseWithSeedSetup(SPH_SOURCE_DIR "/cases/freeSloshing", "seed", 2);
    const CaseConfig config = readCase(dir);
    std::filesystem::remove_all(dir);
    Simulation sim(config);
    const double L = 0.6, h = 0.2, g = 9.81;
    const double k = std::numbers::pi / L, w = std::sqrt(g * k * std::tanh(k * h));
    const double period = 2.0 * std::numbers::pi / w;

    // The gauge 5 cm from the left wall, every 5 ms for 4 s (four periods).
    std::vector<double> t, eta;
    test::Stepper stepper(sim);
    for (double next = 0.0; next <= 4.0 + 1e-9; next += 0.005) {
        t.push_back(stepper.advanceTo(next));
        eta.push_back(
            SurfaceElevation::height(sim.fieldView(), Vec3(0.05, 0.0, 0.0), Vec3(0.0, 1.0, 0.0)));
    }
    // The period of a damped sine fitted to the gauge after the first quarter period
    // (DampedSineFit.hpp).
    const double bestW = test::fitDampedSine(t, eta, w, 0.25).omega;
    ASSERT_GT(bestW, 0.0) << "the surface must oscillate";
    const double measured = 2.0 * std::numbers::pi / bestW;
    const double error = measured / period - 1.0;
    std::cout << "free sloshing: period " << measured << " s, linear theory " << period << " s ("
              << 100 * error << " %), damped-sine fit over 0.25 .. 4 s\n";
    // The amplitude (kA = 0.08) shifts the period by (kA)^2 terms, under 0.1 %, and the depth is
    // known to dp/2, 0.7 % of the period. What is left is sphFoam's own free-surface error: the
    // surface layer, one support radius thick, lacks neighbours in the density sum and carries
    // no pressure (the seed's clamp), which makes the mode fast. Measured here, with the
    // solver's own time steps (test::Stepper): -4.6 % (-3.2 % before the Adami walls kept their
    // volume); validation/Allrun's zero crossings of the gauge say -2.0 % (dp = 0.01 m), on a
    // signal that loses a third of its amplitude per period. This tolerance characterises that
    // known error of the seed's setup, so that it cannot grow unnoticed; the recommended setup
    // reaches -0.45 % (testRecommendedSetup.cpp).
    EXPECT_LT(error, 0.0) << "the known error makes the mode fast";
    EXPECT_GT(error, -0.06);
}
