// pressureSensors' parts: the trailing mean (its integral of a signal linear between samples,
// against the exact one), the points spread over a sensor's area, and a sensor's area mean in
// a running dam break (tests/cases/plotting) against the kernel interpolation at its points.

#include "CaseFixture.hpp"
#include "RunHelpers.hpp"
#include "case/CaseConfig.hpp"
#include "functionObjects/PressureSensors.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace sph;
namespace fs = std::filesystem;

namespace {

/// Times from 0 to `end`, irregular: steps drawn from [0.2, 1.8] dt (an adaptive step's
/// changes are far smaller; this tests the bins' bookkeeping).
std::vector<double> irregularTimes(double end, double dt) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> step(0.2 * dt, 1.8 * dt);
    std::vector<double> t{0.0};
    while (t.back() < end) t.push_back(t.back() + step(random));
    return t;
}

} // namespace

TEST(TrailingMean, ConstantAndLinearSignalsAreExact) {
    const double window = 0.005;
    TrailingMean constant(window), linear(window);
    EXPECT_TRUE(std::isnan(constant.mean()));
    constant.add(0.0, 3.0);
    EXPECT_EQ(constant.mean(), 3.0) << "one sample: its value";
    linear.add(0.0, 0.0);
    for (double t : irregularTimes(0.02, 2.7e-4)) {
        if (t == 0.0) continue;
        constant.add(t, 3.0);
        linear.add(t, 1000.0 * t);
        EXPECT_NEAR(constant.mean(), 3.0, 1e-12);
        // The mean of 1000 t over [t - w, t] is 1000 (t - w/2) (over [0, t] while t < w). The
        // bin cut by the window's start counts in proportion to its part in the window, as if
        // the signal were constant across it: an error of at most the signal's change across
        // one bin (1000 w/64) times the bin's share of the window (1/64).
        const double span = std::min(t, window);
        EXPECT_NEAR(linear.mean(), 1000.0 * (t - 0.5 * span), 1000.0 * window / 64.0 / 64.0)
            << "t = " << t;
    }
}

TEST(TrailingMean, AWindowOfOnePeriodTakesOutARinging) {
    // A 10 ms ringing of amplitude 20 kPa on 3 kPa, as at SPHERIC test 2's P1, sampled at
    // irregular steps of 0.27 ms: a 10 ms mean takes the ringing out to the error of the
    // trapezoidal rule over a step (a fraction (pi dt / T)^2 / 6 of the amplitude: 0.2 %,
    // 40 Pa) and of the cut bin (1/64 of the window: the amplitude / 64, 300 Pa, at most).
    const double T = 0.01;
    TrailingMean mean(T);
    for (double t : irregularTimes(0.05, 2.7e-4)) {
        mean.add(t, 3000.0 + 20000.0 * std::sin(2.0 * std::numbers::pi * t / T));
        if (t > T) {
            EXPECT_NEAR(mean.mean(), 3000.0, 400.0) << "t = " << t;
        }
    }
}

TEST(TrailingMean, GapsRepeatsAndNanAreHandled) {
    TrailingMean mean(1.0);
    mean.add(0.0, 1.0);
    mean.add(0.5, 1.0);
    mean.add(0.5, 100.0); // a repeated time is ignored
    EXPECT_NEAR(mean.mean(), 1.0, 1e-12);
    mean.add(10.0, 1.0); // a gap of ten windows: only its last window counts
    EXPECT_NEAR(mean.mean(), 1.0, 1e-12);
    mean.add(10.5, std::nan(""));
    EXPECT_TRUE(std::isnan(mean.mean()));
    for (double t = 10.6; t < 12.0; t += 0.1) mean.add(t, 2.0);
    EXPECT_NEAR(mean.mean(), 2.0, 1e-12) << "the nan has left the window";
    // A window so short that the bins' numbers would overflow: it starts anew each time.
    TrailingMean tiny(1e-300);
    tiny.add(0.0, 1.0);
    tiny.add(1.0, 2.0);
    EXPECT_EQ(tiny.mean(), 2.0);
}

TEST(PressureSensors, AreaPointsCoverTheAreaEvenly) {
    PressureSensorsConfig::Sensor s;
    s.centre = Vec3(1.0, 2.0, 3.0);
    s.normal = Vec3(1.0, 1.0, 0.0).normalized();
    s.size = 0.05;
    s.shape = PressureSensorsConfig::Shape::square;
    const auto square = PressureSensors::areaPoints(s, 0.01, 3); // m = 0.05 / 0.005 = 10
    s.shape = PressureSensorsConfig::Shape::disc;
    const auto disc = PressureSensors::areaPoints(s, 0.01, 3);
    EXPECT_EQ(square.size(), 100u);
    // The cells whose centres lie in the disc: pi/4 of the square's, to the grid's resolution.
    EXPECT_NEAR(static_cast<double>(disc.size()) / 100.0, std::numbers::pi / 4.0, 0.05);
    for (const auto* points : {&square, &disc}) {
        Vec3 sum = Vec3::Zero();
        for (const Vec3& x : *points) {
            EXPECT_NEAR((x - s.centre).dot(s.normal), 0.0, 1e-15) << "in the wall's plane";
            sum += x;
        }
        EXPECT_NEAR((sum / static_cast<double>(points->size()) - s.centre).norm(), 0.0, 1e-14)
            << "centred: a linear field's mean is its value at the centre";
    }
    for (const Vec3& x : disc) EXPECT_LE((x - s.centre).norm(), 0.5 * s.size);
    // In 2D a segment along the wall; a small sensor still has 3 points.
    s.centre = Vec3(0.5, 0.1, 0.0);
    s.normal = Vec3(-1.0, 0.0, 0.0);
    s.size = 0.004;
    const auto segment = PressureSensors::areaPoints(s, 0.01, 2);
    ASSERT_EQ(segment.size(), 3u);
    for (const Vec3& x : segment) EXPECT_EQ(x.x(), 0.5);
    EXPECT_NEAR(std::abs(segment[2].y() - segment[0].y()), 2.0 * 0.004 / 3.0, 1e-15);
}

TEST(PressureSensors, AreaMeanIsTheMeanOfTheProbePressures) {
    // A segment on the floor under the falling column of tests/cases/plotting, sampled after
    // 0.05 s: its file's value is the mean of the kernel interpolation (fluid and walls) at
    // its points, to the 8 digits written.
    const fs::path dir = test::copyCaseForThisTest(SPH_SOURCE_DIR "/tests/cases/plotting", "ps");
    const CaseConfig config = readCase(dir);
    Simulation sim(config);
    test::Stepper(sim).advanceTo(0.05);
    FunctionObjectConfig c;
    c.name = "transducer";
    PressureSensorsConfig p;
    p.spacing = config.particles.spacing;
    p.dimension = 2;
    PressureSensorsConfig::Sensor floor;
    floor.name = "floor";
    floor.centre = Vec3(0.03, 0.0, 0.0);
    floor.normal = Vec3(0.0, 1.0, 0.0);
    floor.size = 0.04;
    p.sensors = {floor};
    c.settings = p;
    std::ostringstream log;
    {
        PressureSensors sensors(c, dir / "postProcessing/transducer/0", log);
        sensors.sample(sim.time(), sim.fieldView());
        sensors.flush();
    }
    const FieldView f = sim.fieldView();
    double sum = 0.0;
    const auto points = PressureSensors::areaPoints(floor, p.spacing, 2);
    for (const Vec3& x : points) {
        double weight = 0.0;
        sum += interpolate(
            f, x, weight, 0.0, [](const ParticleSet& s, std::uint32_t j) { return double(s.p[j]); },
            Support::fluidAndWalls);
        EXPECT_GT(weight, 0.0) << "under the water";
    }
    const auto rows = test::readColumns(dir / "postProcessing/transducer/0/p");
    ASSERT_EQ(rows.size(), 1u);
    const double mean = sum / static_cast<double>(points.size());
    EXPECT_NEAR(rows[0][1], mean, 1e-7 * std::abs(mean));
    EXPECT_GT(mean, 100.0);
    EXPECT_FALSE(fs::exists(dir / "postProcessing/transducer/0/pFiltered")) << "no timeFilter";
    fs::remove_all(dir);
}
