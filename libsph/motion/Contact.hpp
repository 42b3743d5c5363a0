#pragma once
// The contact of a rigid body with the other walls (fixed, moving, other bodies): DualSPHysics's
// DEM for floating objects in the linear spring-dashpot form of Cundall & Strack (1979) with
// Coulomb friction. Each of the body's particles i is a sphere of diameter dp; each other wall
// is its volume (boundary/WallVolume.hpp: the cubes of side dp around its particles, whose
// faces are the wall's surface), so that a flat wall is flat, not the bumps of its particles.
// For each particle i and each wall it overlaps, with x_s the wall's surface point nearest x_i:
//   delta = dp/2 - d (d the signed distance of x_i to the surface, negative inside)
//   n out of the wall at x_s,  v = v_i - v_wall(x_s),  v_n = v . n,  v_t = v - v_n n
//   F_n = m* (k delta - w c v_n) n                                 spring and dashpot
//   F_t = -m* min(mu max(0, k delta - w c v_n), b |v_t| / dt) v_t / |v_t|   Coulomb friction
// both at x_s (their moment about the centre of mass), per unit of the pair's share m* of the
// body's mass M:
//   k = (alpha / dt)^2,  c = 2 zeta alpha / dt,  zeta = -ln e / sqrt(pi^2 + ln^2 e)
//   m* = M delta / S,  S = sum of delta over all the body's pairs
// w is the part of the coming step the dashpot is due, as the pair crosses the surface within
// a step and the force is taken at its start: 1 + delta / (|v_n| dt) in the step after it
// came in (it spent that part of the last one inside, unforced), delta / (v_n dt) in the step
// it leaves in, else 1. Without it the dashpot's impulse, c v_n dt a step, depends on where in
// a step the impact falls: the restitution by +-6 % at e = 0.5; with it by +-1 %.
// A body pressed onto a flat wall with its pairs at one overlap is then one spring-dashpot of
// mass M, angular frequency alpha / dt and damping ratio zeta, whatever the number of its
// pairs: its normal speed after a collision is e times that before it (the restitution
// coefficient's definition, exact for the linear dashpot, which may pull as the pair parts).
// A pair joins and leaves at delta = 0, where its share is zero: the force is continuous.
//
// The stiffness is the stiffest the fluid's step resolves, from the step just taken (dt; the
// next is at most 1.2 times it), so that it needs no time step limit of its own: alpha = 1/4
// makes a contact last pi / alpha = 13 steps. A turn about the contact point raises the
// frequency by at most 2 (the effective mass at a corner of a box is M/4), so omega dt stays
// near 0.6, well inside the integrators' stability (omega dt < 2). The overlap at rest is
// g dt^2 / alpha^2 (6e-6 m at dt = 2e-4 s); after an impact at speed v it is about v dt / alpha,
// 2 dp v / c0 at maxCo 0.25 and h_s = 2 dp: 0.2 dp at the fastest flow weakly compressible SPH
// allows (v = c0 / 10). Where dt changes the stiffness changes with it (a shorter step, a
// stiffer contact): the dashpot takes out what that gives.
// Below the Coulomb limit the friction is the force that takes b = 1/4 of the slip away in a
// step (static friction without a history, so nothing to restart: a steady tangential load T
// below mu F_n creeps at T dt / (b M)); at the effective mass M/4 it takes all of it at most.
//
// Between two bodies each takes the law with its own share of its own mass: the forces are
// equal and opposite where the shares are equal (two like bodies), not otherwise.

#include "core/Vector.hpp"

namespace sph {

/// The `contact` dictionary of a rigidBody, with its defaults.
struct ContactConfig {
    double restitution = 0.5; ///< e, the normal speed after a collision over that before, 0..1
    double friction = 0.3;    ///< mu, Coulomb's coefficient, >= 0
};

/// zeta = -ln e / sqrt(pi^2 + ln^2 e): the damping ratio of the linear spring-dashpot whose
/// restitution coefficient is e (1, critical, for e = 0).
double dampingRatio(double restitution);

/// The force of one pair per unit of its share of the body's mass [m/s^2], at one step dt.
class ContactLaw {
public:
    static constexpr double alpha = 0.25;     ///< omega dt of the contact
    static constexpr double slipTaken = 0.25; ///< b, the slip taken away in a step

    ContactLaw(const ContactConfig& c, double dt);

    /// w: 1 + delta / (|v_n| dt) coming in (delta < |v_n| dt), delta / (v_n dt) going out
    /// (delta < v_n dt), else 1.
    double dashpotWeight(double delta, double vn) const;
    /// f_n = k delta - w c v_n, along n (negative: the dashpot pulls).
    double normalAcceleration(double delta, double vn) const;
    /// f_t = -min(mu max(0, f_n), b |v_t| / dt) v_t / |v_t|.
    Vec3 frictionAcceleration(double fn, const Vec3& vt) const;
    /// f_n n + f_t for a pair of overlap delta and normal n (out of the wall), v = v_i - v_wall.
    Vec3 pairAcceleration(double delta, const Vec3& n, const Vec3& v) const;

private:
    double dt_, k_, c_, mu_;
};

} // namespace sph
