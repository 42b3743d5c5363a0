#include "physics/ParticleShifting.hpp"

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "physics/SphTerms.hpp"

#include <cmath>

namespace sph {

namespace {
// What each shifting model reads of its own block (OpenFOAM's Model::New(dict)).
Registry<ShiftingConfig, Dictionary&> shiftingRegistry() {
    Registry<ShiftingConfig, Dictionary&> r("shifting");
    r.add("none", [](Dictionary&) { return ShiftingConfig{}; });
    r.add("fickian", [](Dictionary& d) {
        ShiftingConfig c;
        c.model = "fickian";
        c.coefficient = d.requirePositive("coefficient", d.getScalar("coefficient", c.coefficient));
        if (c.coefficient > 10.0) d.fail("coefficient", "must be at most 10 (DualSPHysics uses 2)");
        if (d.has("freeSurfaceThreshold")) {
            c.freeSurfaceThreshold =
                d.requirePositive("freeSurfaceThreshold", d.getScalar("freeSurfaceThreshold"));
            if (c.freeSurfaceThreshold > 3.0)
                d.fail("freeSurfaceThreshold",
                       "must be below the dimension (div r inside the fluid): 1.5 in 2D and "
                       "2.75 in 3D are DualSPHysics' values");
        }
        return c;
    });
    return r;
}
} // namespace

ShiftingConfig readShifting(Dictionary& d) {
    const auto models = shiftingRegistry();
    const ShiftingConfig c = models.create(d.getChoice("model", models.names()), d);
    d.finish();
    return c;
}

void concentrationGradient(ParticleSet& fluid, const std::vector<Interaction>& with,
                           const Kernel& kernel, double spacing, std::vector<double>& divR) {
    std::visit(
        [&](const auto& kernelRef) {
            const auto W = kernelRef;
            const double invWdp = 1.0 / W.W(spacing);
            const std::size_t n = fluid.owned();
            divR.resize(fluid.size()); // the ghosts' from their owners (Halo::refresh)
#pragma omp parallel for schedule(dynamic, 256)
            for (std::size_t i = 0; i < n; ++i) {
                double div = 0.0, cx = 0.0, cy = 0.0, cz = 0.0;
                for (const Interaction& t : with) {
                    const double *m = t.m, *rho = t.target.rho.data();
                    const NeighbourRange nb = t.neighbours.of(i);
#pragma omp simd reduction(+ : div, cx, cy, cz)
                    for (std::size_t k = 0; k < nb.n; ++k) {
                        const std::uint32_t j = nb.j[k];
                        const double dx = nb.dx(j), dy = nb.dy(j), dz = nb.dz(j);
                        const double r2 = dx * dx + dy * dy + dz * dz;
                        const double r = std::sqrt(r2);
                        const double Vj = m[j] / rho[j];
                        const double F = W.F(r);
                        div += positionDivergenceTerm(Vj, F, r2);
                        const double c = concentrationGradientTerm(Vj, F, W.W(r) * invWdp);
                        cx += c * dx;
                        cy += c * dy;
                        cz += c * dz;
                    }
                }
                divR[i] = div;
                fluid.sx[i] = cx;
                fluid.sy[i] = cy;
                fluid.sz[i] = cz;
            }
        },
        kernel);
}

void shiftingVelocity(ParticleSet& fluid, const std::vector<Interaction>& with,
                      const std::vector<double>& divR, const std::vector<const double*>& targetDivR,
                      const ShiftingConfig& shifting, int dim, double h, double vMax) {
    const double threshold = shifting.thresholdFor(dim);
    const double alone = 0.5 * dim;
    const double gain = shifting.coefficient * h * vMax;
    const double limit = 0.5 * vMax;
    const std::size_t n = fluid.owned();
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
        double sx = -gain * fluid.sx[i], sy = -gain * fluid.sy[i], sz = -gain * fluid.sz[i];
        // At the surface, or within a support of it: along the surface only.
        bool nearSurface = divR[i] < threshold;
        for (std::size_t k = 0; k < with.size() && !nearSurface; ++k) {
            const double* div = targetDivR[k];
            if (!div) continue;
            const NeighbourRange nb = with[k].neighbours.of(i);
            for (std::size_t q = 0; q < nb.n && !nearSurface; ++q)
                nearSurface = div[nb.j[q]] < threshold;
        }
        if (divR[i] < alone) {
            sx = sy = sz = 0.0;
        } else if (nearSurface) {
            const double gx = fluid.sx[i], gy = fluid.sy[i], gz = fluid.sz[i];
            const double g2 = gx * gx + gy * gy + gz * gz;
            if (g2 > 0.0) {
                const double along = (sx * gx + sy * gy + sz * gz) / g2;
                sx -= along * gx;
                sy -= along * gy;
                sz -= along * gz;
            }
        }
        const double s = std::sqrt(sx * sx + sy * sy + sz * sz);
        const double scale = s > limit ? limit / s : 1.0;
        fluid.sx[i] = scale * sx;
        fluid.sy[i] = scale * sy;
        fluid.sz[i] = scale * sz;
    }
}

namespace {
// fickian: grad C and div r of every fluid set, their div r to the ghosts, then the velocity
// with the free-surface treatment (above), each set with its targets' div r.
class Fickian final : public Shifting {
public:
    Fickian(const ShiftingConfig& c, const ShiftingContext& x)
        : config_(c), kernel_(x.kernel), spacing_(x.spacing), h_(x.smoothingLength), dim_(x.dim) {}
    bool needsNeighbourLists() const override { return true; }
    void velocities(std::vector<ParticleSet>& sets,
                    const std::vector<std::vector<Interaction>>& with, Halo& halo,
                    const std::function<double()>& vMax) override {
        divR_.resize(sets.size());
        for (std::size_t q = 0; q < sets.size(); ++q)
            if (!sets[q].isWall())
                concentrationGradient(sets[q], with[q], kernel_, spacing_, divR_[q]);
        halo.refresh(sets, ParticleKind::fluid, divR_);
        const double fastest = vMax();
        divROf_.resize(sets.size());
        for (std::size_t q = 0; q < sets.size(); ++q) {
            if (sets[q].isWall()) continue;
            divROf_[q].clear();
            for (const Interaction& w : with[q])
                divROf_[q].push_back(
                    w.target.isWall()
                        ? nullptr
                        : divR_[static_cast<std::size_t>(&w.target - sets.data())].data());
            shiftingVelocity(sets[q], with[q], divR_[q], divROf_[q], config_, dim_, h_, fastest);
        }
    }

private:
    ShiftingConfig config_;
    Kernel kernel_;
    double spacing_, h_;
    int dim_;
    std::vector<std::vector<double>> divR_;          // per set (fluid only): div r
    std::vector<std::vector<const double*>> divROf_; // [query]: div r of each target, or null
};
} // namespace

std::unique_ptr<Shifting> makeShifting(const ShiftingConfig& config,
                                       const ShiftingContext& context) {
    if (config.model == "fickian") return std::make_unique<Fickian>(config, context);
    return std::make_unique<Shifting>(); // none (readShifting knows no other name)
}

} // namespace sph
