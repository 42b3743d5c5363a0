#include "boundary/AdamiWall.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

void extrapolateWallState(ParticleSet& wall, const std::vector<Interaction>& fluids,
                          const Kernel& kernel, const EquationOfState& eos, const Vec3& g) {
    std::visit(
        [&](const auto& W) {
            const std::size_t n = wall.owned();
#pragma omp parallel for schedule(dynamic, 256)
            for (std::size_t w = 0; w < n; ++w) {
                double sumW = 0.0, sumPW = 0.0;
                double sumRx = 0.0, sumRy = 0.0, sumRz = 0.0; // sum_f rho_f r_wf W_wf
                double sumVx = 0.0, sumVy = 0.0, sumVz = 0.0; // sum_f v_f W_wf
                for (const Interaction& t : fluids) {
                    const double *p = t.target.p.data(), *rho = t.target.rho.data();
                    const double *vx = t.target.vx.data(), *vy = t.target.vy.data(),
                                 *vz = t.target.vz.data();
                    const NeighbourRange nb = t.neighbours.of(w);
                    // Not `omp simd`: a wall particle has few fluid neighbours (none, for
                    // most), and eight vector sums cost more to set up than they save.
                    for (std::size_t k = 0; k < nb.n; ++k) {
                        const std::uint32_t j = nb.j[k];
                        const double dx = nb.dx(j), dy = nb.dy(j), dz = nb.dz(j);
                        const double Wwf = W.W(std::sqrt(dx * dx + dy * dy + dz * dz));
                        sumW += Wwf;
                        sumPW += p[j] * Wwf;
                        const double rhoW = rho[j] * Wwf;
                        sumRx += rhoW * dx;
                        sumRy += rhoW * dy;
                        sumRz += rhoW * dz;
                        sumVx += vx[j] * Wwf;
                        sumVy += vy[j] * Wwf;
                        sumVz += vz[j] * Wwf;
                    }
                }
                if (sumW > 0.0) {
                    // eq. 27, with (g - a_w): the wall's own acceleration a_w is stored in ax.
                    const double hydrostatic = (g.x() - wall.ax[w]) * sumRx +
                                               (g.y() - wall.ay[w]) * sumRy +
                                               (g.z() - wall.az[w]) * sumRz;
                    // Walls push and never pull, whether the fluid's pressure is clamped or
                    // not: water leaves a wall freely (a wall in tension drew a jet into it).
                    const double pw = std::max(0.0, (sumPW + hydrostatic) / sumW);
                    wall.p[w] = pw;
                    wall.rho[w] = eos.density(pw);                        // eq. 28
                    wall.gm[w] = wall.rho[w] * wall.mass[w] / eos.rho0(); // m_w = rho_w V_w
                    wall.gx[w] = 2.0 * wall.vx[w] - sumVx / sumW;         // eqs. 22-23
                    wall.gy[w] = 2.0 * wall.vy[w] - sumVy / sumW;
                    wall.gz[w] = 2.0 * wall.vz[w] - sumVz / sumW;
                } else {
                    wall.p[w] = 0.0;
                    wall.rho[w] = eos.rho0();
                    wall.gm[w] = wall.mass[w];
                    wall.gx[w] = wall.vx[w];
                    wall.gy[w] = wall.vy[w];
                    wall.gz[w] = wall.vz[w];
                }
            }
        },
        kernel);
}

} // namespace sph
