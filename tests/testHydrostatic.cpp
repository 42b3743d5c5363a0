// A tank of water at rest settles to hydrostatic pressure with no particle leaving the tank:
// cases/hydrostaticTank (2D) and cases/hydrostaticTank3D.

#include "CaseFixture.hpp"
#include "RunHelpers.hpp"
#include "case/CaseConfig.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

using namespace sph;

namespace {
/// Mean pressure of the bottom row (centres within dp of the floor, away from the side walls)
/// against rho0 g (H - y): the relative error.
double bottomPressureError(const ParticleSet& f, double dp, double rho0, double g, double H) {
    double p = 0.0, pExact = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (f.y[i] < dp && f.x[i] > 0.05 && f.x[i] < 0.35) {
            p += f.p[i];
            pExact += rho0 * g * (H - f.y[i]);
        }
    }
    return (p - pExact) / pExact;
}

double kineticEnergy(const ParticleSet& f) {
    double e = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
        e += 0.5 * f.mass[i] * (f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i]);
    return e;
}
} // namespace

TEST(HydrostaticTank, LongRunNoDriftNoLeakEnergyDecays) {
    // Several seconds at rest: 6 s, 40 acoustic periods of the column and 4 of its sloshing.
    // The seed's setup (test::copyCaseWithSeedSetup); RecommendedSetup runs the case's own.
    const auto dir =
        test::copyCaseWithSeedSetup(SPH_SOURCE_DIR "/cases/hydrostaticTank", "seed", 2);
    const CaseConfig config = readCase(dir);
    std::filesystem::remove_all(dir);
    Simulation sim(config);
    const double dp = config.particles.spacing, rho0 = config.physics.eos.rho0;
    const std::size_t n0 = sim.count(ParticleKind::fluid);
    double minY = 1e9, outside = -1e9, keEarly = 0.0, keLate = 0.0, error2 = 0.0, error6 = 0.0;
    int nEarly = 0, nLate = 0, n2 = 0, n6 = 0;
    auto watch = [&](double t) {
        const ParticleSet& f = sim.sets()[0];
        for (std::size_t i = 0; i < f.size(); ++i) {
            minY = std::min(minY, f.y[i]);
            outside = std::max({outside, -f.x[i], f.x[i] - 0.4});
        }
        if (t > 1.0 && t <= 2.0) keEarly += kineticEnergy(f), ++nEarly;
        if (t > 5.0) keLate += kineticEnergy(f), ++nLate;
        // The bottom row's pressure averaged over the last 0.5 s before 2 s and before 6 s:
        // an instant's sample carries the acoustic noise below, of either sign.
        if (t > 1.5 && t <= 2.0) error2 += bottomPressureError(f, dp, rho0, 9.81, 0.3), ++n2;
        if (t > 5.5) error6 += bottomPressureError(f, dp, rho0, 9.81, 0.3), ++n6;
    };
    test::Stepper stepper(sim);
    stepper.advanceTo(2.0, watch);
    const double instant2 = bottomPressureError(sim.sets()[0], dp, rho0, 9.81, 0.3);
    stepper.advanceTo(6.0, watch);
    const double instant6 = bottomPressureError(sim.sets()[0], dp, rho0, 9.81, 0.3);
    error2 /= n2;
    error6 /= n6;
    keEarly /= nEarly;
    keLate /= nLate;
    std::cout << "bottom pressure error: " << 100 * error2 << " % over 1.5-2 s, " << 100 * error6
              << " % over 5.5-6 s (" << 100 * instant2 << " % at 2 s, " << 100 * instant6
              << " % at 6 s); mean kinetic energy " << keEarly << " J (1-2 s), " << keLate
              << " J (5-6 s)\n";
    EXPECT_EQ(sim.removed(), 0u);
    EXPECT_EQ(sim.count(ParticleKind::fluid), n0);
    EXPECT_GT(minY, 0.0) << "a particle crossed the floor";
    EXPECT_LT(outside, 0.0) << "a particle crossed a side wall";
    // Settled at 2 s: tolerance 2 %. WCSPH carries acoustic pressure noise of order rho0 c0 |v|;
    // with a residual v_rms of ~5 mm/s that is ~125 Pa, 4 % of rho0 g H on one particle, and the
    // mean over the ~30 particles of the bottom row brings it to 1-2 % at an instant (hence the
    // means over 0.5 s: in one run the samples at 2 s and 6 s were +1.11 % and -0.94 %, 2.05 %
    // apart, where the means were -0.36 % and -0.78 %). A wall that does not
    // carry the hydrostatic load (no (g - a_w) term) is off by 10 % or more.
    EXPECT_LT(std::abs(error2), 0.02);
    // No drift: the same tolerance at 6 s, and between 2 s and 6 s.
    EXPECT_LT(std::abs(error6), 0.02);
    EXPECT_LT(std::abs(error6 - error2), 0.02);
    // The residual motion decays (viscosity only takes energy out); a growing kinetic energy is
    // the instability the seed suffered from.
    EXPECT_LT(keLate, keEarly);
    const double vRms = std::sqrt(2.0 * keLate / (n0 * sim.sets()[0].mass[0]));
    EXPECT_LT(vRms, 0.01) << "not settled";
}

TEST(HydrostaticTank3D, SettlesToHydrostaticPressureWithoutLeaking) {
    const auto dir =
        test::copyCaseWithSeedSetup(SPH_SOURCE_DIR "/cases/hydrostaticTank3D", "seed", 3);
    const CaseConfig config = readCase(dir);
    std::filesystem::remove_all(dir);
    Simulation sim(config);
    const double H = 0.2, L = 0.2, rho0 = config.physics.eos.rho0, g = 9.81;
    const double dp = config.particles.spacing;
    const std::size_t n0 = sim.count(ParticleKind::fluid);

    double minZ = 1e9, outside = -1e9; // the furthest any centre got beyond a side wall
    test::Stepper(sim).advanceTo(2.5, [&](double) {
        const ParticleSet& f = sim.sets()[0];
        for (std::size_t i = 0; i < f.size(); ++i) {
            minZ = std::min(minZ, f.z[i]);
            outside = std::max({outside, -f.x[i], f.x[i] - L, -f.y[i], f.y[i] - L});
        }
    });
    const ParticleSet& f = sim.sets()[0];
    EXPECT_EQ(sim.removed(), 0u);
    EXPECT_EQ(f.size(), n0);
    EXPECT_GT(minZ, 0.0) << "a particle crossed the floor";
    EXPECT_LT(outside, 0.0) << "a particle crossed a side wall";

    // The bottom layer away from the side walls (the 6 x 6 inner columns).
    double p = 0.0, pExact = 0.0, v2 = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        v2 += f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + f.vz[i] * f.vz[i];
        const bool inner =
            f.x[i] > 2 * dp && f.x[i] < L - 2 * dp && f.y[i] > 2 * dp && f.y[i] < L - 2 * dp;
        if (f.z[i] < dp && inner) {
            p += f.p[i];
            pExact += rho0 * g * (H - f.z[i]);
            ++count;
        }
    }
    ASSERT_GT(count, 20);
    EXPECT_LT(std::sqrt(v2 / f.size()), 0.01) << "not settled";
    const double error = std::abs(p - pExact) / pExact;
    std::cout << "hydrostatic 3D bottom pressure: " << p / count
              << " Pa, rho0 g (H - z) = " << pExact / count << " Pa, error " << 100 * error
              << " %\n";
    // Tolerance 2 %, as in 2D: acoustic noise rho0 c0 v_rms of a few percent on one particle,
    // averaged over the 36 particles of the inner bottom layer.
    EXPECT_LT(error, 0.02);
}
