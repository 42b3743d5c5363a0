#pragma once
// Time integrators of the fluid. symplecticEuler and leapfrog are one kick-drift-kick step,
//   v += f1 dt a_n;   x += dt (v + v_shift),  rho += dt drho(x_n, v);
//   a_n+1 = a(x_n+1, v);   v += f2 dt a_n+1
// and differ only in how much of the step each kick takes (f1 + f2 = 1):
//   symplecticEuler (the seed's operator splitting, first order):  f1 = 1,   f2 = 0
//   leapfrog (kick-drift-kick, second order in x and v):            f1 = 1/2, f2 = 1/2
// With f2 = 0 the seed's two kicks v* = v + dt (g + a_visc), v = v* + dt a_p are one kick with
// the accelerations at (x_n, v_n). The density by continuity moves with the positions, its
// rate taken with the kicked velocity: with the old one symplectic Euler would be forward Euler
// for the sound waves, which grow without bound. That takes two sweeps over the neighbours a
// step: the density rate after the kick, the accelerations after the drift.
//
// verlet (DualSPHysics's Verlet, Monaghan 1989) takes one: the accelerations and the density
// rate at t_n, a_n and drho_n, come from the same sweep at the state of t_n, and
//   x_n+1 = x_n + dt (v_n + v_shift) + dt^2/2 a_n
//   v_n+1 = v_n-1 + (dt_n-1 + dt) a_n,  rho_n+1 = rho_n-1 + (dt_n-1 + dt) drho_n
// a leapfrog over two steps: centred, so the sound waves neither grow nor decay (a one-level
// update from a_n and drho_n alone would be forward Euler for them). Every verletSteps-th step,
// and the first after a start, is an Euler step, v_n+1 = v_n + dt a_n, rho_n+1 = rho_n + dt
// drho_n, which keeps the two interleaved chains of the leapfrog from drifting apart.

#include "particles/ParticleSet.hpp"

#include <string>

namespace sph {

struct Integrator {
    std::string name;
    double openingKick;  ///< f1: the share of the step kicked with the accelerations at t_n
    double closingKick;  ///< f2: the share kicked with those at t_n+1
    int verletSteps = 0; ///< verlet: an Euler step every this many (DualSPHysics's 40); else 0
    bool isVerlet() const { return verletSteps > 0; }
};

/// Integrator by name ("symplecticEuler", "leapfrog", "verlet"); an unknown name lists the
/// valid ones.
Integrator makeIntegrator(const std::string& name);
std::string integratorNames();

/// v += dt a
void kick(ParticleSet& s, double dt);
/// x += dt (v + v_shift), rho = max(rho + dt drho, rhoMin) (v_shift is zero unless particle
/// shifting is on, drho unless the density is found by continuity; rhoMin is the equation of
/// state's densityFloor)
void drift(ParticleSet& s, double dt, double rhoMin);
/// verlet's step: x += dt (v + v_shift) + dt^2/2 a; v and rho from a step back (vxPrev, ...,
/// rhoPrev) over `span`, dt_n-1 + dt, or, for the Euler step, from now over dt; rho not below
/// rhoMin; the values now become those a step back.
void verletStep(ParticleSet& s, double dt, double span, bool euler, double rhoMin);
/// verlet's start: the values a step back are those now.
void startVerlet(ParticleSet& s);

} // namespace sph
