#include "particles/ParticleSet.hpp"

namespace sph {

template <class F> void ParticleSet::forEachRealField(F&& f) {
    for (auto* field : {&x,    &y, &z,    &vx, &vy, &vz, &ax, &ay, &az, &rho,
                        &drho, &p, &mass, &gx, &gy, &gz, &gm, &sx, &sy, &sz})
        f(*field);
}

void ParticleSet::reserve(std::size_t n) {
    forEachRealField([n](std::vector<double>& a) { a.reserve(n); });
    id.reserve(n);
}

void ParticleSet::add(const Vec3& position, const Vec3& velocity, double particleMass,
                      double density, std::int64_t particleId) {
    forEachRealField([](std::vector<double>& a) { a.push_back(0.0); });
    const std::size_t i = x.size() - 1;
    x[i] = position.x();
    y[i] = position.y();
    z[i] = position.z();
    vx[i] = velocity.x();
    vy[i] = velocity.y();
    vz[i] = velocity.z();
    mass[i] = particleMass;
    rho[i] = density;
    id.push_back(particleId);
}

void ParticleSet::permute(const std::vector<std::uint32_t>& order, std::vector<double>& scratch,
                          std::vector<std::int64_t>& idScratch) {
    const std::size_t n = order.size();
    scratch.resize(n);
    idScratch.resize(n);
    forEachRealField([&](std::vector<double>& a) {
#pragma omp parallel for schedule(static)
        for (std::size_t k = 0; k < n; ++k) scratch[k] = a[order[k]];
        a.swap(scratch);
    });
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) idScratch[k] = id[order[k]];
    id.swap(idScratch);
}

std::size_t ParticleSet::removeFlagged(const std::vector<char>& flagged) {
    const std::size_t n = size();
    auto kept = [&](std::size_t i) { return !flagged[i]; };
    auto compact = [&](auto& a) {
        std::size_t w = 0;
        for (std::size_t i = 0; i < n; ++i)
            if (kept(i)) a[w++] = a[i];
        a.resize(w);
    };
    std::size_t removed = 0;
    for (std::size_t i = 0; i < n; ++i) removed += flagged[i] ? 1 : 0;
    if (removed == 0) return 0;
    forEachRealField(compact);
    compact(id);
    return removed;
}

} // namespace sph
