#include "boundary/AdamiWall.hpp"

#include "boundary/WallModel.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

namespace {
// A function template rather than a generic lambda around the parallel region: clang 14 does
// not compile a lambda inside `omp parallel` inside a generic lambda (the case reader's fuzz
// build compiles this file with it).
template <class K>
void extrapolateWith(const K& W, ParticleSet& wall, const CellList& cells,
                     const std::vector<Interaction>& fluids, const EquationOfState& eos,
                     const Vec3& g, ClusterPairs& clusters,
                     const std::vector<const CellList*>& fluidCells) {
    const double r2Max = W.supportRadius() * W.supportRadius();
#pragma omp parallel
    clusters.forEach(cells, wall.owned(), fluidCells, W.supportRadius(), [&](const PairCluster& c) {
        // In double precision, one wall particle at a time: a wall particle has few
        // fluid neighbours (none, for most), and its sums are few.
        for (std::uint32_t l = 0; l < c.n; ++l) {
            const std::size_t w = c.i[l];
            double sumW = 0.0, sumPW = 0.0;
            double sumRx = 0.0, sumRy = 0.0, sumRz = 0.0; // sum_f rho_f r_wf W_wf
            double sumVx = 0.0, sumVy = 0.0, sumVz = 0.0; // sum_f v_f W_wf
            for (std::size_t t = 0; t < fluids.size(); ++t) {
                const ParticleSet& f = fluids[t].target;
                const double *p = f.p.data(), *rho = f.rho.data();
                const double *vx = f.vx.data(), *vy = f.vy.data(), *vz = f.vz.data();
                for (std::uint32_t k = c.begin[t]; k < c.begin[t + 1]; ++k) {
                    const std::uint32_t j = c.cj[k];
                    const double dx = wall.x[w] - f.x[j], dy = wall.y[w] - f.y[j],
                                 dz = wall.z[w] - f.z[j];
                    const double r2 = dx * dx + dy * dy + dz * dz;
                    if (!(r2 < r2Max)) continue; // beyond the support: W = 0
                    const double Wwf = W.W(std::sqrt(r2));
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
                // eq. 27, with (g - a_w): the wall's own acceleration a_w is stored in
                // ax.
                const double hydrostatic = (g.x() - wall.ax[w]) * sumRx +
                                           (g.y() - wall.ay[w]) * sumRy +
                                           (g.z() - wall.az[w]) * sumRz;
                // Walls push and never pull, whether the fluid's pressure is clamped or
                // not: water leaves a wall freely (a wall in tension drew a jet into
                // it).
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
    });
}
} // namespace

void extrapolateWallState(ParticleSet& wall, const CellList& cells,
                          const std::vector<Interaction>& fluids, const Kernel& kernel,
                          const EquationOfState& eos, const Vec3& g, ClusterPairs& clusters,
                          std::vector<const CellList*>& fluidCells) {
    fluidCells.clear();
    for (const Interaction& t : fluids) fluidCells.push_back(t.cells);
    std::visit(
        [&](const auto& W) {
            extrapolateWith(W, wall, cells, fluids, eos, g, clusters, fluidCells);
        },
        kernel);
}

namespace {
// adami: the wall state above (eqs. 22-23, 27, 28), with the search's buffers of its own.
class Adami final : public WallModel {
public:
    explicit Adami(const WallModelContext& c) : kernel_(c.kernel), eos_(c.eos), g_(c.g) {}
    void extrapolate(ParticleSet& wall, const CellList& cells,
                     const std::vector<Interaction>& fluids) override {
        extrapolateWallState(wall, cells, fluids, kernel_, eos_, g_, clusters_, fluidCells_);
    }
    std::span<const ParticleField> writes() const override { return written; }

private:
    static constexpr ParticleField written[] = {&ParticleSet::p,  &ParticleSet::rho,
                                                &ParticleSet::gm, &ParticleSet::gx,
                                                &ParticleSet::gy, &ParticleSet::gz};
    Kernel kernel_; // copies: the model outlives nothing it refers to
    EquationOfState eos_;
    Vec3 g_;
    ClusterPairs clusters_;
    std::vector<const CellList*> fluidCells_;
};
} // namespace

std::unique_ptr<WallModel> makeAdamiWall(const WallModelContext& context) {
    return std::make_unique<Adami>(context);
}

} // namespace sph
