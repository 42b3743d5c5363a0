// Wall conditions: a layer of fluid sliding along a wall. With condition noSlip the wall drags
// it as in Stokes' first problem; with slip the wall exerts no tangential force.

#include "RunHelpers.hpp"
#include "case/CaseConfig.hpp"
#include "geometry/Shapes.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace sph;

namespace {

// A layer H = 0.1 m deep, 0.4 m long, sliding at U = 1 m/s over a long floor, no gravity,
// kinematic viscosity nu = 0.01 m^2/s (the laplacian model, seed eq. 2.5).
CaseConfig slidingLayer(WallCondition condition) {
    CaseConfig c;
    c.control.endTime = 0.05;
    c.control.deltaT = 1e-5;
    c.control.maxCo = 0.25;
    c.schemes.viscosity.model = "laplacian";
    c.particles.dimension = 2;
    c.particles.spacing = 0.005;
    c.particles.supportRadius = 3 * c.particles.spacing;
    c.physics.nu = 0.01;
    c.physics.eos.rho0 = 1000.0;
    c.physics.eos.stiffness = EquationOfState::stiffnessFor("tait", 1000.0, 20.0, 7.0);
    c.physics.g = Vec3::Zero();
    ParticleSetSpec fluid;
    fluid.name = "fluid";
    fluid.velocity = Vec3(1.0, 0.0, 0.0);
    fluid.positions = fillBox(Vec3(0, 0, 0), Vec3(0.4, 0.1, 0), c.particles.spacing, 2);
    ParticleSetSpec floor;
    floor.name = "floor";
    floor.kind = ParticleKind::wall;
    floor.condition = condition;
    floor.positions = boxWalls(Vec3(-0.3, 0, 0), Vec3(1.0, 1, 0), c.particles.spacing, 3,
                               {false, false, true, false, false, false}, 2);
    c.sets = {fluid, floor};
    return c;
}

double meanVelocityAfterSliding(WallCondition condition) {
    Simulation sim(slidingLayer(condition));
    test::Stepper(sim).advanceTo(0.05);
    const ParticleSet& f = sim.sets()[0];
    double sum = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) sum += f.vx[i];
    return sum / f.size();
}

} // namespace

TEST(WallCondition, SlipWallExertsNoTangentialForce) {
    const double u = meanVelocityAfterSliding(WallCondition::slip);
    std::cout << "slip wall: mean velocity " << u << " m/s after 0.05 s\n";
    // Only the wall's pressure acts, normal to a flat wall; the lattice's tangential pressure
    // contributions cancel to round-off and particle noise, far below 1 %.
    EXPECT_NEAR(u, 1.0, 0.01);
}

TEST(WallCondition, NoSlipWallDragsLikeStokesFirstProblem) {
    const double u = meanVelocityAfterSliding(WallCondition::noSlip);
    // Stokes' first problem: a wall under a layer moving at U takes the momentum
    // rho U 2 sqrt(nu t / pi) per unit area, so the layer's mean velocity falls by
    // 2 sqrt(nu t / pi) / H (valid while the boundary layer, 2.2 cm here, is thinner than H).
    const double nu = 0.01, t = 0.05, H = 0.1;
    const double loss = 2.0 * std::sqrt(nu * t / std::numbers::pi) / H;
    std::cout << "no-slip wall: mean velocity " << u << " m/s, Stokes " << 1.0 - loss << " m/s\n";
    // Tolerance 15 % of the loss: the boundary layer is only 4 spacings thick, and the ghost
    // velocity 2 v_w - v~ puts the no-slip plane within about dp/2 of the wall surface, an
    // offset of 0.25 cm against 2.2 cm of layer.
    EXPECT_NEAR(1.0 - u, loss, 0.15 * loss);
}
