#include "physics/FluidEquations.hpp"

#include "physics/SphTerms.hpp"

namespace sph {

void sumDensity(ParticleSet& fluid, const std::vector<Interaction>& with, const Kernel& kernel) {
    std::visit(
        [&](const auto& W) {
            const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                double rho = 0.0;
                for (const Interaction& t : with) {
                    const double* m = t.target.mass.data();
                    t.neighbours.forEach(i, [&](std::uint32_t j, double, double, double, double r) {
                        rho += densityTerm(m[j], W.W(r));
                    });
                }
                fluid.rho[i] = rho;
            }
        },
        kernel);
}

void applyEquationOfState(ParticleSet& fluid, const EquationOfState& eos) {
    const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) fluid.p[i] = eos.pressure(fluid.rho[i]);
}

void computeAcceleration(ParticleSet& fluid, const std::vector<Interaction>& with,
                         const Kernel& kernel, const ViscosityModel& viscosity, const Vec3& g) {
    std::visit(
        [&](const auto& W) {
            const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                const double rhoI = fluid.rho[i];
                const double pI = fluid.p[i] / (rhoI * rhoI);
                const double vxi = fluid.vx[i], vyi = fluid.vy[i], vzi = fluid.vz[i];
                double ax = g.x(), ay = g.y(), az = g.z();
                for (const Interaction& t : with) {
                    const double* m = t.target.mass.data();
                    const double* rho = t.target.rho.data();
                    const double* p = t.target.p.data();
                    t.neighbours.forEach(i, [&](std::uint32_t j, double dx, double dy, double dz,
                                                double r) {
                        const double F = W.F(r);
                        double s = pressureTerm(m[j], pI, p[j] / (rho[j] * rho[j]), F);
                        if (t.viscous) {
                            const double vDotX =
                                (vxi - t.ux[j]) * dx + (vyi - t.uy[j]) * dy + (vzi - t.uz[j]) * dz;
                            s += viscousTerm(m[j], viscosity.pairFactor(vDotX, r * r, rhoI, rho[j]),
                                             F);
                        }
                        ax += s * dx;
                        ay += s * dy;
                        az += s * dz;
                    });
                }
                fluid.ax[i] = ax;
                fluid.ay[i] = ay;
                fluid.az[i] = az;
            }
        },
        kernel);
}

} // namespace sph
