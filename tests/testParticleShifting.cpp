// Particle shifting (physics/ParticleShifting.hpp): on a disordered block of fluid it moves the
// particles towards an even spacing, and at the free surface only along the surface.

#include "geometry/Shapes.hpp"
#include "simulation/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace sph;

namespace {

constexpr double dp = 0.01;

// A block 0.2 m x 0.2 m on a floor between two walls, its lattice jittered by up to 0.15 dp,
// moving at 0.1 m/s (the shift scales with the fastest speed); no gravity.
CaseConfig jitteredBlock(const std::vector<Vec3>& water, double freeSurfaceThreshold) {
    CaseConfig c;
    c.control.deltaT = 1e-4;
    c.schemes.kernel = "wendlandC2";
    c.schemes.density.model = "continuity";
    c.schemes.shifting.model = "fickian";
    c.schemes.shifting.freeSurfaceThreshold = freeSurfaceThreshold;
    c.particles.dimension = 2;
    c.particles.spacing = dp;
    c.particles.supportRadius = 4 * dp;
    c.physics.eos.stiffness = EquationOfState::stiffnessFor("tait", 1000.0, 20.0, 7.0);
    ParticleSetSpec fluid;
    fluid.name = "water";
    fluid.velocity = Vec3(0.1, 0.0, 0.0);
    fluid.positions = water;
    ParticleSetSpec walls;
    walls.name = "walls";
    walls.kind = ParticleKind::wall;
    walls.positions = boxWalls(Vec3(0, 0, 0), Vec3(0.2, 0.3, 0), dp, 4,
                               {true, true, true, false, false, false}, 2);
    c.sets = {fluid, walls};
    return c;
}

/// The spread (standard deviation / mean) of the nearest-neighbour distances among the fluid
/// particles at least 3 dp below `top`: zero on a perfect lattice.
double spacingSpread(const std::vector<Vec3>& x, double top) {
    std::vector<double> nearest;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i].y() > top - 3 * dp) continue;
        double best = 1e9;
        for (std::size_t j = 0; j < x.size(); ++j)
            if (j != i) best = std::min(best, (x[i] - x[j]).norm());
        nearest.push_back(best);
    }
    double mean = 0.0, var = 0.0;
    for (double d : nearest) mean += d / nearest.size();
    for (double d : nearest) var += (d - mean) * (d - mean) / nearest.size();
    return std::sqrt(var) / mean;
}

/// Move the particles by their shifting velocity over `steps` pseudo-steps of dt (the flow's own
/// velocity left out, as if the block moved with the frame); returns the positions.
std::vector<Vec3> shiftRepeatedly(std::vector<Vec3> x, int steps, double threshold) {
    const double dt = 0.02; // up to 0.05 m/s x 0.02 s = 0.1 dp per pseudo-step
    for (int k = 0; k < steps; ++k) {
        const Simulation sim(jitteredBlock(x, threshold));
        const ParticleSet& w = sim.sets()[0];
        for (std::size_t i = 0; i < w.size(); ++i)
            x[w.id[i]] += dt * Vec3(w.sx[i], w.sy[i], w.sz[i]);
    }
    return x;
}

std::vector<Vec3> jitteredLattice() {
    std::vector<Vec3> x = fillBox(Vec3(0, 0, 0), Vec3(0.2, 0.2, 0), dp, 2);
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> jitter(-0.15 * dp, 0.15 * dp);
    for (Vec3& p : x) p += Vec3(jitter(random), jitter(random), 0.0);
    return x;
}

double highest(const std::vector<Vec3>& x) {
    double top = -1e9;
    for (const Vec3& p : x) top = std::max(top, p.y());
    return top;
}

} // namespace

TEST(ParticleShifting, EvensOutTheSpacingInsideTheFluid) {
    const std::vector<Vec3> start = jitteredLattice();
    const std::vector<Vec3> shifted = shiftRepeatedly(start, 10, 0.0);
    const double before = spacingSpread(start, 0.2), after = spacingSpread(shifted, 0.2);
    std::cout << "nearest-neighbour spread inside the block: " << before << " -> " << after << "\n";
    // Shifting is a diffusion of the particle concentration: ten pseudo-steps of up to 0.1 dp
    // should remove much of a 0.15 dp jitter. Asserted: at least a third of the spread goes.
    EXPECT_LT(after, (2.0 / 3.0) * before);
}

TEST(ParticleShifting, MovesTheFreeSurfaceOnlyAlongItself) {
    const std::vector<Vec3> start = jitteredLattice();
    const double top0 = highest(start);
    // With the free-surface treatment (the default threshold, 1.5 in 2D), and without it (a
    // threshold no particle is below: every particle shifts down its concentration gradient).
    const double withTreatment = highest(shiftRepeatedly(start, 10, 0.0)) - top0;
    const double without = highest(shiftRepeatedly(start, 10, 1e-6)) - top0;
    std::cout << "the surface rose by " << withTreatment / dp << " dp with the free-surface "
              << "treatment, " << without / dp << " dp without it\n";
    // Without it the missing neighbours above the surface push the top row out by a good part
    // of the pseudo-steps' reach (1 dp); with it the surface stays where it was, within the
    // 0.15 dp jitter that tangential moves along a rough surface can still lift a particle.
    EXPECT_GT(without, 0.3 * dp);
    EXPECT_LT(withTreatment, 0.15 * dp);
}
