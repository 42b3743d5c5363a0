#pragma once
// Time integrators for the fluid sets. `evaluate` recomputes density, pressure, the walls and
// every fluid particle's acceleration from the current positions and velocities.

#include "particles/ParticleSet.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sph {

class Integrator {
public:
    using Evaluate = std::function<void()>;
    /// What a step asks of the equations: `evaluate` recomputes pressure, the walls and every
    /// fluid particle's acceleration at the current positions and velocities; `density` gives
    /// d rho/dt at the current positions with the current (kicked) velocities (a no-op when
    /// the density is summed from the positions).
    struct Rates {
        Evaluate evaluate, density;
    };
    virtual ~Integrator() = default;

    /// Make the accelerations at the current state available (for the time-step bound).
    virtual void prepare(const Evaluate& evaluate) = 0;
    /// Advance every fluid set from t to t + dt.
    virtual void advance(std::vector<ParticleSet*>& fluids, double dt, const Rates& rates) = 0;
    /// Forget the accelerations (after particles were added, removed or read back).
    virtual void reset() {}
};

/// The seed's operator splitting with symplectic Euler: the velocity first, then the
/// configuration (positions, and the density by continuity) with the new velocity:
///   v* = v + dt (g + a_visc),  v = v* + dt a_p,  x = x + dt v,  rho = rho + dt drho(x, v).
/// Both kicks use the accelerations at (x_n, v_n), so they are applied as one kick. Updating
/// the density with the old velocity instead would be forward Euler for the sound waves, which
/// grow without bound.
class SymplecticEuler : public Integrator {
public:
    void prepare(const Evaluate& evaluate) override { evaluate(); }
    void advance(std::vector<ParticleSet*>& fluids, double dt, const Rates& rates) override;
};

/// Leapfrog, kick-drift-kick: v += dt/2 a; x += dt v, rho += dt drho(x, v); a = a(x, v);
/// v += dt/2 a, one evaluation per step. Second order in time for the positions and velocities;
/// the density's rate is taken at the positions before the drift, first order in those.
class Leapfrog : public Integrator {
public:
    void prepare(const Evaluate& evaluate) override {
        if (!valid_) evaluate();
        valid_ = true;
    }
    void advance(std::vector<ParticleSet*>& fluids, double dt, const Rates& rates) override;
    void reset() override { valid_ = false; }

private:
    bool valid_ = false;
};

/// Integrator by name ("symplecticEuler", "leapfrog"); an unknown name lists the valid ones.
std::unique_ptr<Integrator> makeIntegrator(const std::string& name);
std::string integratorNames();

} // namespace sph
