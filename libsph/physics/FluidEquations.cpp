#include "physics/FluidEquations.hpp"

#include "physics/SphTerms.hpp"

#include <cmath>
#include <type_traits>

namespace sph {

// The pair loops below are written out over each particle's neighbour range with
// `omp simd reduction`, so that the compiler vectorises them (gathering the neighbours'
// fields). The vector lanes' partial sums are added in a fixed order: the result depends on
// the build, never on the number of threads. Particles are shared out in chunks on demand
// (dynamic): near the free surface and the walls they have fewer neighbours.

void sumDensity(ParticleSet& fluid, const std::vector<Interaction>& with, const Kernel& kernel) {
    std::visit(
        [&](const auto& kernelRef) {
            const auto W = kernelRef; // a local copy: its constants stay in registers
            const std::size_t n = fluid.owned();
#pragma omp parallel for schedule(dynamic, 256)
            for (std::size_t i = 0; i < n; ++i) {
                double rho = 0.0;
                for (const Interaction& t : with) {
                    // A wall counts at rest (rho0 V_w): its own density follows from the
                    // fluid's pressure, which follows from this sum.
                    const double* m = t.target.mass.data();
                    const NeighbourRange nb = t.neighbours.of(i);
#pragma omp simd reduction(+ : rho)
                    for (std::size_t k = 0; k < nb.n; ++k) {
                        const std::uint32_t j = nb.j[k];
                        const double dx = nb.dx(j), dy = nb.dy(j), dz = nb.dz(j);
                        rho += densityTerm(m[j], W.W(std::sqrt(dx * dx + dy * dy + dz * dz)));
                    }
                }
                fluid.rho[i] = rho;
            }
        },
        kernel);
}

void continuityRate(ParticleSet& fluid, const std::vector<Interaction>& with, const Kernel& kernel,
                    const DensityConfig& density, const EquationOfState& eos, double h,
                    const Vec3& g) {
    const double c0 = eos.soundSpeed();
    const double coeff =
        density.diffusion == DensityDiffusion::none ? 0.0 : 2.0 * density.delta * h * c0;
    const double eps2 = 0.01 * h * h;
    // fourtakas: psi_ij less the hydrostatic density difference rho0 g . x_ij / c0^2
    const Vec3 hydro = density.diffusion == DensityDiffusion::fourtakas
                           ? Vec3(eos.rho0() / (c0 * c0) * g)
                           : Vec3::Zero();
    std::visit(
        [&](const auto& kernelRef) {
            const auto W = kernelRef;
            const std::size_t n = fluid.owned();
#pragma omp parallel for schedule(dynamic, 256)
            for (std::size_t i = 0; i < n; ++i) {
                const double rhoI = fluid.rho[i];
                const double vxi = fluid.vx[i], vyi = fluid.vy[i], vzi = fluid.vz[i];
                double rate = 0.0;
                for (const Interaction& t : with) {
                    const double* m = t.m;
                    const double* rho = t.target.rho.data();
                    const double *ux = t.target.vx.data(), *uy = t.target.vy.data(),
                                 *uz = t.target.vz.data();
                    const double diffuse = t.target.isWall() ? 0.0 : coeff;
                    const NeighbourRange nb = t.neighbours.of(i);
#pragma omp simd reduction(+ : rate)
                    for (std::size_t k = 0; k < nb.n; ++k) {
                        const std::uint32_t j = nb.j[k];
                        const double dx = nb.dx(j), dy = nb.dy(j), dz = nb.dz(j);
                        const double r2 = dx * dx + dy * dy + dz * dz;
                        const double F = W.F(std::sqrt(r2));
                        const double vDotX =
                            (vxi - ux[j]) * dx + (vyi - uy[j]) * dy + (vzi - uz[j]) * dz;
                        const double psi =
                            rhoI - rho[j] - (hydro.x() * dx + hydro.y() * dy + hydro.z() * dz);
                        rate += continuityTerm(m[j], vDotX, F) +
                                diffusionTerm(diffuse, psi, F, r2, eps2, m[j], rho[j]);
                    }
                }
                fluid.drho[i] = rate;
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
                         const Kernel& kernel, const ViscosityModel& viscosity, const Vec3& g) {
    std::visit(
        [&](const auto& kernelRef) {
            viscosity.visit([&](const auto& termRef) {
                const auto W = kernelRef; // local copies: their constants stay in registers
                const auto K = termRef;
                using Term = std::remove_cvref_t<decltype(K)>;
                const std::size_t n = fluid.owned();
#pragma omp parallel for schedule(dynamic, 256)
                for (std::size_t i = 0; i < n; ++i) {
                    const double rhoI = fluid.rho[i];
                    const double pI = fluid.p[i] / (rhoI * rhoI);
                    const double vxi = fluid.vx[i], vyi = fluid.vy[i], vzi = fluid.vz[i];
                    double ax = g.x(), ay = g.y(), az = g.z();
                    for (const Interaction& t : with) {
                        const double* m = t.m;
                        const double* rho = t.target.rho.data();
                        const double* p = t.target.p.data();
                        const double *ux = t.ux, *uy = t.uy, *uz = t.uz;
                        const NeighbourRange nb = t.neighbours.of(i);
                        const double viscous = t.viscous ? 1.0 : 0.0; // a slip wall: none
#pragma omp simd reduction(+ : ax, ay, az)
                        for (std::size_t k = 0; k < nb.n; ++k) {
                            const std::uint32_t j = nb.j[k];
                            const double dx = nb.dx(j), dy = nb.dy(j), dz = nb.dz(j);
                            const double r2 = dx * dx + dy * dy + dz * dz;
                            const double F = W.F(std::sqrt(r2));
                            const double dvx = vxi - ux[j], dvy = vyi - uy[j], dvz = vzi - uz[j];
                            const double vDotX = viscous * (dvx * dx + dvy * dy + dvz * dz);
                            // Along x_ij: the pressure and the viscous part along x_ij. (The
                            // order of these statements decides which product the compiler
                            // fuses into a multiply-add: kept as it was, results stay bitwise.)
                            double s = pressureTerm(m[j], pI, p[j] / (rho[j] * rho[j]), F);
                            const ViscousPair v = K(vDotX, r2, rhoI, rho[j]);
                            if constexpr (Term::hasAlongX) s += viscousTerm(m[j], v.alongX, F);
                            if constexpr (Term::hasAlongV) { // along v_ij
                                const double sv = viscous * viscousTerm(m[j], v.alongV, F);
                                ax += s * dx + sv * dvx;
                                ay += s * dy + sv * dvy;
                                az += s * dz + sv * dvz;
                            } else {
                                ax += s * dx;
                                ay += s * dy;
                                az += s * dz;
                            }
                        }
                    }
                    fluid.ax[i] = ax;
                    fluid.ay[i] = ay;
                    fluid.az[i] = az;
                }
            });
        },
        kernel);
}

} // namespace sph
