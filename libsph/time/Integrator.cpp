#include "time/Integrator.hpp"

#include "core/Registry.hpp"

namespace sph {

namespace {
/// v += dt a
void kick(ParticleSet& s, double dt) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        s.vx[i] += dt * s.ax[i];
        s.vy[i] += dt * s.ay[i];
        s.vz[i] += dt * s.az[i];
    }
}

/// x += dt v, rho += dt drho: the density moves with the positions, its rate taken with the
/// kicked velocities (drho is zero unless the density is found by continuity)
void drift(ParticleSet& s, double dt) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        s.x[i] += dt * s.vx[i];
        s.y[i] += dt * s.vy[i];
        s.z[i] += dt * s.vz[i];
        s.rho[i] += dt * s.drho[i];
    }
}

Registry<std::unique_ptr<Integrator>> integratorRegistry() {
    Registry<std::unique_ptr<Integrator>> r("integrator");
    r.add("symplecticEuler", [] { return std::make_unique<SymplecticEuler>(); });
    r.add("leapfrog", [] { return std::make_unique<Leapfrog>(); });
    return r;
}
} // namespace

void SymplecticEuler::advance(std::vector<ParticleSet*>& fluids, double dt, const Rates& rates) {
    for (ParticleSet* s : fluids) kick(*s, dt);
    rates.density();
    for (ParticleSet* s : fluids) drift(*s, dt);
}

void Leapfrog::advance(std::vector<ParticleSet*>& fluids, double dt, const Rates& rates) {
    for (ParticleSet* s : fluids) kick(*s, 0.5 * dt);
    rates.density();
    for (ParticleSet* s : fluids) drift(*s, dt);
    rates.evaluate();
    for (ParticleSet* s : fluids) kick(*s, 0.5 * dt);
}

std::unique_ptr<Integrator> makeIntegrator(const std::string& name) {
    return integratorRegistry().create(name);
}
std::string integratorNames() {
    return integratorRegistry().validNames();
}

} // namespace sph
