// cases/freeSloshing: the first sloshing mode of a 0.6 m tank, 0.2 m deep, released at rest
// with its surface tilted (eta = 15 mm cos(pi x / L)); the gauge's period against linear
// theory, T1 = 2 pi / w1, w1^2 = g k1 tanh(k1 h), k1 = pi / L.

#include "RunHelpers.hpp"
#include "case/CaseConfig.hpp"
#include "functionObjects/SurfaceElevation.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace sph;

TEST(FreeSloshing, FirstModePeriodAgainstLinearTheory) {
    const CaseConfig config = readCase(SPH_SOURCE_DIR "/cases/freeSloshing");
    Simulation sim(config);
    const double L = 0.6, h = 0.2, g = 9.81;
    const double k = std::numbers::pi / L, w = std::sqrt(g * k * std::tanh(k * h));
    const double period = 2.0 * std::numbers::pi / w;

    // The gauge 5 cm from the left wall, every 5 ms for 3 s (three periods).
    std::vector<double> t, eta;
    double time = 0.0;
    for (double next = 0.0; next <= 3.0 + 1e-9; next += 0.005) {
        time = test::advance(sim, time, next);
        sim.updateFields();
        t.push_back(time);
        eta.push_back(
            SurfaceElevation::height(sim.fieldView(0), Vec3(0.05, 0.0, 0.0), Vec3(0.0, 1.0, 0.0)));
    }
    // Upward zero crossings about the mean level after the first half period.
    double mean = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] > 0.5) mean += eta[i], ++n;
    mean /= n;
    std::vector<double> crossings;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        const double a = eta[i] - mean, b = eta[i + 1] - mean;
        if (t[i] > 0.25 && a < 0.0 && b >= 0.0)
            crossings.push_back(t[i] - a * (t[i + 1] - t[i]) / (b - a));
    }
    ASSERT_GE(crossings.size(), 2u) << "the surface must oscillate";
    const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
    const double error = measured / period - 1.0;
    std::cout << "free sloshing: period " << measured << " s, linear theory " << period << " s ("
              << 100 * error << " %), from " << crossings.size() << " crossings\n";
    // Tolerance 2 %: the amplitude (kA = 0.08) shifts the period by (kA)^2 terms, under 0.1 %;
    // the depth is known to dp/2, 0.7 % of the period; the rest is the resolution (20
    // particles over the depth). Measured -0.6 %. With c0 = 20 m/s, below the 10 sqrt(2 g h) =
    // 20.3 m/s that sphFoam warns about, the same case runs 3.2 % fast.
    EXPECT_LT(std::abs(error), 0.02);
}
