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
    virtual ~Integrator() = default;

    /// Make the accelerations at the current state available (for the time-step bound).
    virtual void prepare(const Evaluate& evaluate) = 0;
    /// Advance every fluid set from t to t + dt.
    virtual void advance(std::vector<ParticleSet*>& fluids, double dt,
                         const Evaluate& evaluate) = 0;
    /// Forget the accelerations (after particles were added, removed or read back).
    virtual void reset() {}
};

/// The seed's operator splitting with symplectic Euler:
///   v* = v + dt (g + a_visc),  v = v* + dt a_p,  x = x + dt v.
/// Both kicks use the accelerations at (x_n, v_n), so they are applied as one kick.
class SymplecticEuler : public Integrator {
public:
    void prepare(const Evaluate& evaluate) override { evaluate(); }
    void advance(std::vector<ParticleSet*>& fluids, double dt, const Evaluate&) override;
};

/// Leapfrog, kick-drift-kick: v += dt/2 a; x += dt v; a = a(x, v); v += dt/2 a.
/// Second order in time with one evaluation per step.
class Leapfrog : public Integrator {
public:
    void prepare(const Evaluate& evaluate) override {
        if (!valid_) evaluate();
        valid_ = true;
    }
    void advance(std::vector<ParticleSet*>& fluids, double dt, const Evaluate& evaluate) override;
    void reset() override { valid_ = false; }

private:
    bool valid_ = false;
};

/// Integrator by name ("symplecticEuler", "leapfrog"); an unknown name lists the valid ones.
std::unique_ptr<Integrator> makeIntegrator(const std::string& name);
std::string integratorNames();

} // namespace sph
