// A tank of water at rest settles to hydrostatic pressure with no particle leaving the tank:
// cases/hydrostaticTank (2D) and cases/hydrostaticTank3D.

#include "RunHelpers.hpp"
#include "case/CaseConfig.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace sph;

TEST(HydrostaticTank, SettlesToHydrostaticPressureWithoutLeaking) {
    const CaseConfig config = readCase(SPH_SOURCE_DIR "/cases/hydrostaticTank");
    Simulation sim(config);
    const double H = 0.3, rho0 = config.physics.rho0, g = 9.81, dp = config.particles.spacing;
    const std::size_t n0 = sim.count(ParticleKind::fluid);

    double minY = 1e9, maxAbsX = -1e9;
    test::advance(sim, 0.0, 2.0, [&](double) {
        const ParticleSet& f = sim.sets()[0];
        for (std::size_t i = 0; i < f.size(); ++i) {
            minY = std::min(minY, f.y[i]);
            maxAbsX = std::max(maxAbsX, std::max(-f.x[i], f.x[i] - 0.4));
        }
    });
    sim.updateFields();
    const ParticleSet& f = sim.sets()[0];
    ASSERT_EQ(sim.removeEscaped(), 0u);
    EXPECT_EQ(f.size(), n0);
    // No fluid particle crosses a wall surface (the floor y = 0, the sides x = 0 and 0.4 m) at
    // any step; the centres start dp/2 inside.
    EXPECT_GT(minY, 0.0);
    EXPECT_LT(maxAbsX, 0.0);

    // Mean pressure of the bottom row (centres within dp of the floor), against rho0 g (H - y).
    double p = 0.0, pExact = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (f.y[i] < dp && f.x[i] > 0.05 && f.x[i] < 0.35) {
            p += f.p[i];
            pExact += rho0 * g * (H - f.y[i]);
            ++count;
        }
    }
    ASSERT_GT(count, 10);
    // Settled: the residual motion is small (the kinetic energy decays through the viscosity).
    double v2 = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) v2 += f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i];
    const double vRms = std::sqrt(v2 / f.size());
    EXPECT_LT(vRms, 0.01);
    const double error = std::abs(p - pExact) / pExact;
    std::cout << "hydrostatic bottom pressure: " << p / count
              << " Pa, rho0 g (H - y) = " << pExact / count << " Pa, error " << 100 * error
              << " %\n";
    // Tolerance 2 %: WCSPH carries acoustic pressure noise of order rho0 c0 |v|; with the
    // residual v_rms of ~5 mm/s after 2 s that is ~125 Pa, 4 % of rho0 g H on one particle,
    // and the mean over the ~30 particles of the bottom row brings it to 1-2 %. A wall that
    // does not carry the hydrostatic load (no (g - a_w) term) is off by 10 % or more.
    EXPECT_LT(error, 0.02);
}

TEST(HydrostaticTank3D, SettlesToHydrostaticPressureWithoutLeaking) {
    const CaseConfig config = readCase(SPH_SOURCE_DIR "/cases/hydrostaticTank3D");
    Simulation sim(config);
    const double H = 0.2, L = 0.2, rho0 = config.physics.rho0, g = 9.81;
    const double dp = config.particles.spacing;
    const std::size_t n0 = sim.count(ParticleKind::fluid);

    double minZ = 1e9, outside = -1e9; // the furthest any centre got beyond a side wall
    test::advance(sim, 0.0, 2.5, [&](double) {
        const ParticleSet& f = sim.sets()[0];
        for (std::size_t i = 0; i < f.size(); ++i) {
            minZ = std::min(minZ, f.z[i]);
            outside = std::max({outside, -f.x[i], f.x[i] - L, -f.y[i], f.y[i] - L});
        }
    });
    sim.updateFields();
    const ParticleSet& f = sim.sets()[0];
    EXPECT_EQ(sim.removeEscaped(), 0u);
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
