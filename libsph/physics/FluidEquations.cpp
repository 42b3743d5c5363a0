#include "physics/FluidEquations.hpp"

#include "physics/SphTerms.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace sph {

// The pair loops below take a cluster of sixteen fluid particles (one a vector lane, as
// FloatLanes) and its candidates one by one (neighbors/ClusterPairs.hpp): each candidate's
// fields are read once for sixteen pairs. Each lane sums its particle's terms in the
// candidates' fixed order, so the result depends on the build, never on the number of threads
// or processes. Each sweep is one parallel region: the copies, then the clusters, each thread
// one contiguous range of cells of equal work (ClusterPairs::share).

namespace {
/// The sixteen lanes of a double field at the cluster's particles, as float.
FloatLanes lanesOf(const std::vector<double>& field, const PairCluster& c) {
    FloatLanes v;
    for (int l = 0; l < laneCount; ++l)
        v.set(l, static_cast<float>(field[c.i[static_cast<std::size_t>(l)]]));
    return v;
}
/// Add the lanes of one target's sum to the cluster's particles' double sums.
void addLanes(double* total, FloatLanes sum, const PairCluster& c) {
    for (std::uint32_t l = 0; l < c.n; ++l) total[l] += sum[static_cast<int>(l)];
}
} // namespace

void sumDensity(ParticleSet& fluid, const CellList& cells, const std::vector<Interaction>& with,
                const Kernel& kernel, PairScratch& scratch) {
    std::vector<PairFields>& copies = scratch.forTargets(with);
    std::visit(
        [&](const auto& kernelRef) {
            const auto W = kernelRef; // a local copy: its constants stay in registers
#pragma omp parallel
            {
                // A wall counts at rest (rho0 V_w): its own density follows from the fluid's
                // pressure, which follows from this sum.
                copyPairFields(with, scratch, 1, [&](std::size_t k, std::size_t j, float* v) {
                    v[0] = static_cast<float>(with[k].target.mass[j]);
                });
                scratch.clusters().forEach(
                    cells, fluid.owned(), scratch.targetCells(), W.supportRadius(),
                    [&](const PairCluster& c) {
                        double rho[laneCount] = {};
                        for (std::size_t t = 0; t < with.size(); ++t) {
                            const float* m = copies[t].f[0].data();
                            FloatLanes sum;
                            for (std::uint32_t k = c.begin[t]; k < c.begin[t + 1]; ++k) {
                                const FloatLanes dx = c.x - c.cx[k], dy = c.y - c.cy[k],
                                                 dz = c.z - c.cz[k];
                                sum += densityTerm<FloatLanes>(
                                    m[c.cj[k]], W.W(sqrtOf(dx * dx + dy * dy + dz * dz)));
                            }
                            addLanes(rho, sum, c);
                        }
                        for (std::uint32_t l = 0; l < c.n; ++l) fluid.rho[c.i[l]] = rho[l];
                    });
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

void continuityRate(ParticleSet& fluid, const CellList& cells, const std::vector<Interaction>& with,
                    const Kernel& kernel, const ContinuityCoefficients& coefficients,
                    PairScratch& scratch) {
    const float coeff = coefficients.diffusion, eps2 = coefficients.eps2;
    const float hx = coefficients.hydroX, hy = coefficients.hydroY, hz = coefficients.hydroZ;
    const double rho0 = coefficients.rho0;
    std::vector<PairFields>& copies = scratch.forTargets(with);
    enum { mass, dRho, volume, ux, uy, uz }; // the copies' fields
    std::visit(
        [&](const auto& kernelRef) {
            const auto W = kernelRef;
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
                scratch.clusters().forEach(
                    cells, fluid.owned(), scratch.targetCells(), W.supportRadius(),
                    [&](const PairCluster& c) {
                        FloatLanes dRhoI;
                        for (int l = 0; l < laneCount; ++l)
                            dRhoI.set(l, static_cast<float>(
                                             fluid.rho[c.i[static_cast<std::size_t>(l)]] - rho0));
                        const FloatLanes vxi = lanesOf(fluid.vx, c), vyi = lanesOf(fluid.vy, c),
                                         vzi = lanesOf(fluid.vz, c);
                        double rate[laneCount] = {};
                        for (std::size_t t = 0; t < with.size(); ++t) {
                            const PairFields& f = copies[t];
                            const float *m = f.f[mass].data(), *dRhoJ = f.f[dRho].data(),
                                        *V = f.f[volume].data();
                            const float *uxj = f.f[ux].data(), *uyj = f.f[uy].data(),
                                        *uzj = f.f[uz].data();
                            const float diffuse = with[t].target.isWall() ? 0.0f : coeff;
                            FloatLanes sum;
                            for (std::uint32_t k = c.begin[t]; k < c.begin[t + 1]; ++k) {
                                const std::uint32_t j = c.cj[k];
                                const FloatLanes dx = c.x - c.cx[k], dy = c.y - c.cy[k],
                                                 dz = c.z - c.cz[k];
                                const FloatLanes r2 = dx * dx + dy * dy + dz * dz;
                                const FloatLanes F = W.F(sqrtOf(r2));
                                const FloatLanes vDotX =
                                    (vxi - uxj[j]) * dx + (vyi - uyj[j]) * dy + (vzi - uzj[j]) * dz;
                                const FloatLanes psi =
                                    dRhoI - dRhoJ[j] - (hx * dx + hy * dy + hz * dz);
                                sum += continuityTerm<FloatLanes>(m[j], vDotX, F) +
                                       diffusionTerm<FloatLanes>(diffuse, psi, F, r2, eps2, V[j]);
                            }
                            addLanes(rate, sum, c);
                        }
                        for (std::uint32_t l = 0; l < c.n; ++l) fluid.drho[c.i[l]] = rate[l];
                    });
            }
        },
        kernel);
}

void applyEquationOfState(ParticleSet& fluid, const EquationOfState& eos) {
    const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) fluid.p[i] = eos.pressure(fluid.rho[i]);
}

void computeAcceleration(ParticleSet& fluid, const CellList& cells,
                         const std::vector<Interaction>& with, const Kernel& kernel,
                         const ViscosityModel& viscosity, const Vec3& g, PairScratch& scratch) {
    std::vector<PairFields>& copies = scratch.forTargets(with);
    enum { mass, density, pOverRho2, ux, uy, uz }; // the copies' fields
    std::visit(
        [&](const auto& kernelRef) {
            viscosity.visit([&](const auto& termRef) {
                const auto W = kernelRef; // local copies: their constants stay in registers
                const auto K = termRef;
                using Term = std::remove_cvref_t<decltype(K)>;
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
                    scratch.clusters().forEach(
                        cells, fluid.owned(), scratch.targetCells(), W.supportRadius(),
                        [&](const PairCluster& c) {
                            const FloatLanes rhoI = lanesOf(fluid.rho, c);
                            FloatLanes pI;
                            for (int l = 0; l < laneCount; ++l) {
                                const std::size_t i = c.i[static_cast<std::size_t>(l)];
                                pI.set(l, static_cast<float>(fluid.p[i] /
                                                             (fluid.rho[i] * fluid.rho[i])));
                            }
                            const FloatLanes vxi = lanesOf(fluid.vx, c), vyi = lanesOf(fluid.vy, c),
                                             vzi = lanesOf(fluid.vz, c);
                            double ax[laneCount], ay[laneCount], az[laneCount];
                            std::fill(ax, ax + laneCount, g.x());
                            std::fill(ay, ay + laneCount, g.y());
                            std::fill(az, az + laneCount, g.z());
                            for (std::size_t t = 0; t < with.size(); ++t) {
                                const PairFields& f = copies[t];
                                const float *m = f.f[mass].data(), *rho = f.f[density].data(),
                                            *P = f.f[pOverRho2].data();
                                const float *uxj = f.f[ux].data(), *uyj = f.f[uy].data(),
                                            *uzj = f.f[uz].data();
                                const float viscous = with[t].viscous ? 1.0f : 0.0f; // slip: none
                                FloatLanes sx, sy, sz;
                                for (std::uint32_t k = c.begin[t]; k < c.begin[t + 1]; ++k) {
                                    const std::uint32_t j = c.cj[k];
                                    const FloatLanes dx = c.x - c.cx[k], dy = c.y - c.cy[k],
                                                     dz = c.z - c.cz[k];
                                    const FloatLanes r2 = dx * dx + dy * dy + dz * dz;
                                    const FloatLanes F = W.F(sqrtOf(r2));
                                    const FloatLanes dvx = vxi - uxj[j], dvy = vyi - uyj[j],
                                                     dvz = vzi - uzj[j];
                                    const FloatLanes vDotX =
                                        viscous * (dvx * dx + dvy * dy + dvz * dz);
                                    // Along x_ij: the pressure and the viscous part along x_ij.
                                    const FloatLanes mj = m[j];
                                    FloatLanes s = pressureTerm<FloatLanes>(mj, pI, P[j], F);
                                    const ViscousPairOf<FloatLanes> v =
                                        K(vDotX, r2, rhoI, FloatLanes(rho[j]));
                                    if constexpr (Term::hasAlongX)
                                        s += viscousTerm<FloatLanes>(mj, v.alongX, F);
                                    if constexpr (Term::hasAlongV) { // along v_ij
                                        const FloatLanes sv =
                                            viscous * viscousTerm<FloatLanes>(mj, v.alongV, F);
                                        sx += s * dx + sv * dvx;
                                        sy += s * dy + sv * dvy;
                                        sz += s * dz + sv * dvz;
                                    } else {
                                        sx += s * dx;
                                        sy += s * dy;
                                        sz += s * dz;
                                    }
                                }
                                addLanes(ax, sx, c);
                                addLanes(ay, sy, c);
                                addLanes(az, sz, c);
                            }
                            for (std::uint32_t l = 0; l < c.n; ++l) {
                                fluid.ax[c.i[l]] = ax[l];
                                fluid.ay[c.i[l]] = ay[l];
                                fluid.az[c.i[l]] = az[l];
                            }
                        });
                }
            });
        },
        kernel);
}

} // namespace sph
