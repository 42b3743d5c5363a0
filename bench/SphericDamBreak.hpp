#pragma once
// The benchmarks' case: the SPHERIC test 2 dam break in 3D (tank 3.22 x 1 x 1 m, water
// 1.228 x 1 x 0.55 m, a box obstacle; Kleefsman et al. 2005), with ghost-particle walls, at a
// given spacing and schemes (the seed's by default: the cubic spline at 2 dp, summation).

#include "case/CaseConfig.hpp"
#include "geometry/Shapes.hpp"

#include <cmath>
#include <string>

namespace sph::bench {

/// The schemes a run is timed with: the seed's by default.
struct Setup {
    bool continuity = false;
    std::string kernel = "cubicSpline", viscosity = "artificial";
    double ratio = 2.0; ///< supportRadiusRatio
    std::string integrator = "symplecticEuler";
};

inline CaseConfig sphericDamBreak(double dp, const Setup& setup) {
    CaseConfig c;
    c.schemes.kernel = setup.kernel;
    c.schemes.viscosity.model = setup.viscosity;
    c.schemes.integrator = setup.integrator;
    c.physics.nu = 1e-6;
    if (setup.continuity) {
        c.schemes.density.model = "continuity";
        c.schemes.density.diffusion = DensityDiffusion::fourtakas;
    }
    c.control.endTime = 1.0;
    c.control.deltaT = 1e-5;
    c.particles.dimension = 3;
    c.particles.spacing = dp;
    c.particles.supportRadius = setup.ratio * dp;
    c.physics.eos.rho0 = 1000.0;
    c.physics.eos.stiffness = EquationOfState::stiffnessFor("tait", 1000.0, 35.0, 7.0);
    c.physics.g = Vec3(0.0, 0.0, -9.81);
    ParticleSetSpec water;
    water.name = "water";
    water.positions = fillBox(Vec3(0, 0, 0), Vec3(1.228, 1, 0.55), dp, 3);
    ParticleSetSpec walls;
    walls.name = "walls";
    walls.kind = ParticleKind::wall;
    walls.positions =
        boxWalls(Vec3(0, 0, 0), Vec3(3.22, 1, 1), dp, static_cast<int>(std::ceil(setup.ratio)),
                 {true, true, true, true, true, false}, 3);
    const auto box = fillBox(Vec3(2.42, 0.3, 0), Vec3(2.58, 0.7, 0.161), dp, 3);
    walls.positions.insert(walls.positions.end(), box.begin(), box.end());
    c.sets = {water, walls};
    return c;
}

} // namespace sph::bench
