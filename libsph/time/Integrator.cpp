#include "time/Integrator.hpp"

#include "core/Registry.hpp"

#include <algorithm>

namespace sph {

namespace {
Registry<Integrator> integratorRegistry() {
    Registry<Integrator> r("integrator");
    r.add("symplecticEuler", [] { return Integrator{"symplecticEuler", 1.0, 0.0}; });
    r.add("leapfrog", [] { return Integrator{"leapfrog", 0.5, 0.5}; });
    return r;
}
} // namespace

void kick(ParticleSet& s, double dt) {
    const std::size_t n = s.owned();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        s.vx[i] += dt * s.ax[i];
        s.vy[i] += dt * s.ay[i];
        s.vz[i] += dt * s.az[i];
    }
}

void drift(ParticleSet& s, double dt, double rhoMin) {
    const std::size_t n = s.owned();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        s.x[i] += dt * (s.vx[i] + s.sx[i]);
        s.y[i] += dt * (s.vy[i] + s.sy[i]);
        s.z[i] += dt * (s.vz[i] + s.sz[i]);
        s.rho[i] = std::max(s.rho[i] + dt * s.drho[i], rhoMin);
    }
}

Integrator makeIntegrator(const std::string& name) {
    return integratorRegistry().create(name);
}
std::string integratorNames() {
    return integratorRegistry().validNames();
}

} // namespace sph
