#include "physics/FluidEquations.hpp"

#include "physics/SphTerms.hpp"

#include <cmath>
#include <type_traits>

namespace sph {

// The pair loops below are written out over each particle's neighbour range with
// `omp simd reduction`, so that the compiler vectorises them (gathering the neighbours'
// fields from the single-precision copies, PairFields.hpp). The vector lanes' partial sums
// are added in a fixed order: the result depends on the build, never on the number of
// threads. Particles are shared out in chunks on demand (dynamic): near the free surface and
// the walls they have fewer neighbours. Each sweep is one parallel region: the copies, then
// the pair loop.

void sumDensity(ParticleSet& fluid, const std::vector<Interaction>& with, const Kernel& kernel,
                PairScratch& scratch) {
    std::vector<PairFields>& copies = scratch.forTargets(with.size());
    std::visit(
        [&](const auto& kernelRef) {
            const auto W = kernelRef; // a local copy: its constants stay in registers
            const std::size_t n = fluid.owned();
#pragma omp parallel
            {
                // A wall counts at rest (rho0 V_w): its own density follows from the fluid's
                // pressure, which follows from this sum.
                copyPairFields(with, scratch, 1, [&](std::size_t k, std::size_t j, float* v) {
                    v[0] = static_cast<float>(with[k].target.mass[j]);
                });
#pragma omp for schedule(dynamic, 256)
                for (std::size_t i = 0; i < n; ++i) {
                    const TiledPosition xi = scratch.position(fluid, i);
                    double rho = 0.0;
                    for (std::size_t t = 0; t < with.size(); ++t) {
                        const PairFields& c = copies[t];
                        const PairPositions xj(c, scratch.tileSize());
                        const float* m = c.f[0].data();
                        const NeighbourRange nb = with[t].neighbours.of(i);
                        float sum = 0.0f;
#pragma omp simd reduction(+ : sum)
                        for (std::size_t k = 0; k < nb.n; ++k) {
                            const std::uint32_t j = nb.j[k];
                            const float dx = xj.dx(xi, j), dy = xj.dy(xi, j), dz = xj.dz(xi, j);
                            sum += densityTerm(m[j], W.W(std::sqrt(dx * dx + dy * dy + dz * dz)));
                        }
                        rho += sum;
                    }
                    fluid.rho[i] = rho;
                }
            }
        },
        kernel);
}

ContinuityCoefficients::ContinuityCoefficients(const DensityConfig& density,
                                               const EquationOfState& eos, double h, const Vec3& g)
    : rho0(eos.rho0()) {
    const double c0 = eos.soundSpeed();
    diffusion = static_cast<float>(
        density.diffusion == DensityDiffusion::none ? 0.0 : 2.0 * density.delta * h * c0);
    eps2 = static_cast<float>(0.01 * h * h);
    // fourtakas: psi_ij less the hydrostatic density difference rho0 g . x_ij / c0^2
    const Vec3 hydro = density.diffusion == DensityDiffusion::fourtakas ? Vec3(rho0 / (c0 * c0) * g)
                                                                        : Vec3::Zero();
    hydroX = static_cast<float>(hydro.x());
    hydroY = static_cast<float>(hydro.y());
    hydroZ = static_cast<float>(hydro.z());
}

void continuityRate(ParticleSet& fluid, const std::vector<Interaction>& with, const Kernel& kernel,
                    const ContinuityCoefficients& coefficients, PairScratch& scratch) {
    const float coeff = coefficients.diffusion, eps2 = coefficients.eps2;
    const float hx = coefficients.hydroX, hy = coefficients.hydroY, hz = coefficients.hydroZ;
    const double rho0 = coefficients.rho0;
    std::vector<PairFields>& copies = scratch.forTargets(with.size());
    enum { mass, dRho, volume, ux, uy, uz }; // the copies' fields
    std::visit(
        [&](const auto& kernelRef) {
            const auto W = kernelRef;
            const std::size_t n = fluid.owned();
#pragma omp parallel
            {
                // A wall shows its ghost mass and its own velocity.
                copyPairFields(with, scratch, 6, [&](std::size_t k, std::size_t j, float* v) {
                    const ParticleSet& t = with[k].target;
                    v[mass] = static_cast<float>(with[k].m[j]);
                    v[dRho] = static_cast<float>(t.rho[j] - rho0);
                    v[volume] = static_cast<float>(with[k].m[j] / t.rho[j]);
                    v[ux] = static_cast<float>(t.vx[j]);
                    v[uy] = static_cast<float>(t.vy[j]);
                    v[uz] = static_cast<float>(t.vz[j]);
                });
#pragma omp for schedule(dynamic, 256)
                for (std::size_t i = 0; i < n; ++i) {
                    const TiledPosition xi = scratch.position(fluid, i);
                    const float dRhoI = static_cast<float>(fluid.rho[i] - rho0);
                    const float vxi = static_cast<float>(fluid.vx[i]),
                                vyi = static_cast<float>(fluid.vy[i]),
                                vzi = static_cast<float>(fluid.vz[i]);
                    double rate = 0.0;
                    for (std::size_t t = 0; t < with.size(); ++t) {
                        const PairFields& c = copies[t];
                        const PairPositions xj(c, scratch.tileSize());
                        const float *m = c.f[mass].data(), *dRhoJ = c.f[dRho].data(),
                                    *V = c.f[volume].data();
                        const float *uxj = c.f[ux].data(), *uyj = c.f[uy].data(),
                                    *uzj = c.f[uz].data();
                        const float diffuse = with[t].target.isWall() ? 0.0f : coeff;
                        const NeighbourRange nb = with[t].neighbours.of(i);
                        float sum = 0.0f;
#pragma omp simd reduction(+ : sum)
                        for (std::size_t k = 0; k < nb.n; ++k) {
                            const std::uint32_t j = nb.j[k];
                            const float dx = xj.dx(xi, j), dy = xj.dy(xi, j), dz = xj.dz(xi, j);
                            const float r2 = dx * dx + dy * dy + dz * dz;
                            const float F = W.F(std::sqrt(r2));
                            const float vDotX =
                                (vxi - uxj[j]) * dx + (vyi - uyj[j]) * dy + (vzi - uzj[j]) * dz;
                            const float psi = dRhoI - dRhoJ[j] - (hx * dx + hy * dy + hz * dz);
                            sum += continuityTerm(m[j], vDotX, F) +
                                   diffusionTerm(diffuse, psi, F, r2, eps2, V[j]);
                        }
                        rate += sum;
                    }
                    fluid.drho[i] = rate;
                }
            }
        },
        kernel);
}

void applyEquationOfState(ParticleSet& fluid, const EquationOfState& eos) {
    const std::size_t n = fluid.owned();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) fluid.p[i] = eos.pressure(fluid.rho[i]);
}

void computeAcceleration(ParticleSet& fluid, const std::vector<Interaction>& with,
                         const Kernel& kernel, const ViscosityModel& viscosity, const Vec3& g,
                         PairScratch& scratch) {
    std::vector<PairFields>& copies = scratch.forTargets(with.size());
    enum { mass, density, pOverRho2, ux, uy, uz }; // the copies' fields
    std::visit(
        [&](const auto& kernelRef) {
            viscosity.visit([&](const auto& termRef) {
                const auto W = kernelRef; // local copies: their constants stay in registers
                const auto K = termRef;
                using Term = std::remove_cvref_t<decltype(K)>;
                const std::size_t n = fluid.owned();
#pragma omp parallel
                {
                    // A wall shows its ghost mass and, to the viscous term, its ghost velocity.
                    copyPairFields(with, scratch, 6, [&](std::size_t k, std::size_t j, float* v) {
                        const ParticleSet& t = with[k].target;
                        v[mass] = static_cast<float>(with[k].m[j]);
                        v[density] = static_cast<float>(t.rho[j]);
                        v[pOverRho2] = static_cast<float>(t.p[j] / (t.rho[j] * t.rho[j]));
                        v[ux] = static_cast<float>(with[k].ux[j]);
                        v[uy] = static_cast<float>(with[k].uy[j]);
                        v[uz] = static_cast<float>(with[k].uz[j]);
                    });
#pragma omp for schedule(dynamic, 256)
                    for (std::size_t i = 0; i < n; ++i) {
                        const TiledPosition xi = scratch.position(fluid, i);
                        const float rhoI = static_cast<float>(fluid.rho[i]);
                        const float pI =
                            static_cast<float>(fluid.p[i] / (fluid.rho[i] * fluid.rho[i]));
                        const float vxi = static_cast<float>(fluid.vx[i]),
                                    vyi = static_cast<float>(fluid.vy[i]),
                                    vzi = static_cast<float>(fluid.vz[i]);
                        double ax = g.x(), ay = g.y(), az = g.z();
                        for (std::size_t t = 0; t < with.size(); ++t) {
                            const PairFields& c = copies[t];
                            const PairPositions xj(c, scratch.tileSize());
                            const float *m = c.f[mass].data(), *rho = c.f[density].data(),
                                        *P = c.f[pOverRho2].data();
                            const float *uxj = c.f[ux].data(), *uyj = c.f[uy].data(),
                                        *uzj = c.f[uz].data();
                            const NeighbourRange nb = with[t].neighbours.of(i);
                            const float viscous = with[t].viscous ? 1.0f : 0.0f; // slip: none
                            float sx = 0.0f, sy = 0.0f, sz = 0.0f;
#pragma omp simd reduction(+ : sx, sy, sz)
                            for (std::size_t k = 0; k < nb.n; ++k) {
                                const std::uint32_t j = nb.j[k];
                                const float dx = xj.dx(xi, j), dy = xj.dy(xi, j), dz = xj.dz(xi, j);
                                const float r2 = dx * dx + dy * dy + dz * dz;
                                const float F = W.F(std::sqrt(r2));
                                const float dvx = vxi - uxj[j], dvy = vyi - uyj[j],
                                            dvz = vzi - uzj[j];
                                const float vDotX = viscous * (dvx * dx + dvy * dy + dvz * dz);
                                // Along x_ij: the pressure and the viscous part along x_ij.
                                float s = pressureTerm(m[j], pI, P[j], F);
                                const ViscousPairOf<float> v = K(vDotX, r2, rhoI, rho[j]);
                                if constexpr (Term::hasAlongX) s += viscousTerm(m[j], v.alongX, F);
                                if constexpr (Term::hasAlongV) { // along v_ij
                                    const float sv = viscous * viscousTerm(m[j], v.alongV, F);
                                    sx += s * dx + sv * dvx;
                                    sy += s * dy + sv * dvy;
                                    sz += s * dz + sv * dvz;
                                } else {
                                    sx += s * dx;
                                    sy += s * dy;
                                    sz += s * dz;
                                }
                            }
                            ax += sx;
                            ay += sy;
                            az += sz;
                        }
                        fluid.ax[i] = ax;
                        fluid.ay[i] = ay;
                        fluid.az[i] = az;
                    }
                }
            });
        },
        kernel);
}

} // namespace sph
