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

namespace {
// What the continuity and acceleration sweeps copy of each target, one float array each: the
// continuity's first, then the accelerations' beyond them (the fused sweep copies all).
enum CopiedField {
    mass,      // m_j (a wall's ghost mass)
    dRho,      // rho_j - rho0, of the density the diffusion reads (rho, or verlet's rhoPrev)
    volume,    // m_j / rho_j
    vxOwn,     // the target's own velocity (continuity: a wall moves with its own)
    vyOwn,     //
    vzOwn,     //
    density,   // rho_j
    pOverRho2, // p_j / rho_j^2
    uxGhost,   // the velocity the viscous term sees (a no-slip wall's ghost velocity)
    uyGhost,   //
    uzGhost,   //
    nCopied
};
static_assert(nCopied <= maxPairFields);
constexpr std::uint32_t bits(std::initializer_list<CopiedField> fields) {
    std::uint32_t b = 0;
    for (const CopiedField f : fields) b |= 1u << f;
    return b;
}
/// What each sweep copies (PairFields.hpp's copyPairFields' mask).
constexpr std::uint32_t continuityFields = bits({mass, dRho, volume, vxOwn, vyOwn, vzOwn});
constexpr std::uint32_t accelerationFields =
    bits({mass, density, pOverRho2, uxGhost, uyGhost, uzGhost});

/// Target particle j's fields, those of `fields` (a mask of CopiedField bits).
void copyFields(const Interaction& w, std::size_t j, double rho0, ParticleField diffused,
                std::uint32_t fields, float* v) {
    const ParticleSet& t = w.target;
    v[mass] = static_cast<float>(w.m[j]);
    if (fields & continuityFields & ~bits({mass})) {
        v[dRho] = static_cast<float>((t.*diffused)[j] - rho0);
        v[volume] = static_cast<float>(w.m[j] / t.rho[j]);
        v[vxOwn] = static_cast<float>(t.vx[j]);
        v[vyOwn] = static_cast<float>(t.vy[j]);
        v[vzOwn] = static_cast<float>(t.vz[j]);
    }
    if (fields & accelerationFields & ~bits({mass})) {
        v[density] = static_cast<float>(t.rho[j]);
        v[pOverRho2] = static_cast<float>(t.p[j] / (t.rho[j] * t.rho[j]));
        v[uxGhost] = static_cast<float>(w.ux[j]);
        v[uyGhost] = static_cast<float>(w.uy[j]);
        v[uzGhost] = static_cast<float>(w.uz[j]);
    }
}

/// One target's copies as the pair terms read them (the arrays of PairFields, by CopiedField).
struct TargetCopies {
    const float* f[nCopied] = {};
    TargetCopies() = default;
    explicit TargetCopies(const PairFields& p) {
        for (int a = 0; a < nCopied; ++a) f[a] = p.f[a].data();
    }
};

/// The query lanes of the continuity sweep: rho_i - rho0 (of the density diffused) and v_i.
struct ContinuityLanes {
    FloatLanes dRhoI, vxi, vyi, vzi;
    ContinuityLanes(const ParticleSet& fluid, const PairCluster& c, double rho0,
                    ParticleField diffused)
        : vxi(lanesOf(fluid.vx, c)), vyi(lanesOf(fluid.vy, c)), vzi(lanesOf(fluid.vz, c)) {
        const std::vector<double>& rho = fluid.*diffused;
        for (int l = 0; l < laneCount; ++l)
            dRhoI.set(l, static_cast<float>(rho[c.i[static_cast<std::size_t>(l)]] - rho0));
    }
};

/// One pair's d rho_i/dt: m_j v_ij . x_ij F_ij plus the diffusion's D_ij (`diffuse` its
/// coefficient, 0 for a wall), psi_ij less Fourtakas's hydrostatic part h . x_ij.
[[gnu::always_inline]] inline FloatLanes continuityPair(const ContinuityLanes& i,
                                                        const TargetCopies& f, std::uint32_t j,
                                                        FloatLanes dx, FloatLanes dy, FloatLanes dz,
                                                        FloatLanes r2, FloatLanes F, float diffuse,
                                                        const ContinuityCoefficients& k) {
    const FloatLanes vDotX =
        (i.vxi - f.f[vxOwn][j]) * dx + (i.vyi - f.f[vyOwn][j]) * dy + (i.vzi - f.f[vzOwn][j]) * dz;
    const FloatLanes psi = i.dRhoI - f.f[dRho][j] - (k.hydroX * dx + k.hydroY * dy + k.hydroZ * dz);
    return continuityTerm<FloatLanes>(f.f[mass][j], vDotX, F) +
           diffusionTerm<FloatLanes>(diffuse, psi, F, r2, k.eps2, f.f[volume][j]);
}

/// The query lanes of the acceleration sweep: rho_i, p_i / rho_i^2 and v_i.
struct AccelerationLanes {
    FloatLanes rhoI, pI, vxi, vyi, vzi;
    AccelerationLanes(const ParticleSet& fluid, const PairCluster& c)
        : rhoI(lanesOf(fluid.rho, c)), vxi(lanesOf(fluid.vx, c)), vyi(lanesOf(fluid.vy, c)),
          vzi(lanesOf(fluid.vz, c)) {
        for (int l = 0; l < laneCount; ++l) {
            const std::size_t i = c.i[static_cast<std::size_t>(l)];
            pI.set(l, static_cast<float>(fluid.p[i] / (fluid.rho[i] * fluid.rho[i])));
        }
    }
};

/// One pair's acceleration of i, added to (sx, sy, sz): the pressure term and the viscous
/// model K's term (`viscous` 0 for a slip wall), eqs. 2.7 and Viscosity.hpp.
template <class Term>
[[gnu::always_inline]] inline void
accelerationPair(const Term& K, const AccelerationLanes& i, const TargetCopies& f, std::uint32_t j,
                 FloatLanes dx, FloatLanes dy, FloatLanes dz, FloatLanes r2, FloatLanes F,
                 float viscous, FloatLanes& sx, FloatLanes& sy, FloatLanes& sz) {
    const FloatLanes dvx = i.vxi - f.f[uxGhost][j], dvy = i.vyi - f.f[uyGhost][j],
                     dvz = i.vzi - f.f[uzGhost][j];
    const FloatLanes vDotX = viscous * (dvx * dx + dvy * dy + dvz * dz);
    // Along x_ij: the pressure and the viscous part along x_ij.
    const FloatLanes mj = f.f[mass][j];
    FloatLanes s = pressureTerm<FloatLanes>(mj, i.pI, f.f[pOverRho2][j], F);
    const ViscousPairOf<FloatLanes> v = K(vDotX, r2, i.rhoI, FloatLanes(f.f[density][j]));
    if constexpr (Term::hasAlongX) s += viscousTerm<FloatLanes>(mj, v.alongX, F);
    if constexpr (Term::hasAlongV) { // along v_ij
        const FloatLanes sv = viscous * viscousTerm<FloatLanes>(mj, v.alongV, F);
        sx += s * dx + sv * dvx;
        sy += s * dy + sv * dvy;
        sz += s * dz + sv * dvz;
    } else {
        sx += s * dx;
        sy += s * dy;
        sz += s * dz;
    }
}

/// x_ij and r_ij^2 of candidate k, and F_ij: what every pair term of a sweep shares.
/// What a target's loop reads of the cluster, copied to locals (registers) before it.
struct ClusterView {
    FloatLanes x, y, z;
    const float *cx, *cy, *cz;
    const std::uint32_t* cj;
    explicit ClusterView(const PairCluster& c)
        : x(c.x), y(c.y), z(c.z), cx(c.cx), cy(c.cy), cz(c.cz), cj(c.cj) {}
};

struct PairGeometry {
    FloatLanes dx, dy, dz, r2, F;
    template <class W>
    [[gnu::always_inline]] PairGeometry(const W& kernel, const ClusterView& c, std::uint32_t k)
        : dx(c.x - c.cx[k]), dy(c.y - c.cy[k]), dz(c.z - c.cz[k]), r2(dx * dx + dy * dy + dz * dz),
          F(kernel.F(sqrtOf(r2))) {}
};

// A sweep's terms, each as a factory of per-cluster bodies: body(c) loads the cluster's lanes;
// the body's target(t, kernel) sums target t's candidates into the particles' double sums,
// done() writes them. Each target's loop works on locals (the lanes, the copies' arrays, a
// float sum), which the compiler keeps in registers.

/// d rho/dt by continuity with the density diffusion.
struct ContinuityTerms {
    const ParticleSet& fluid;
    const std::vector<Interaction>& with;
    const std::vector<PairFields>& copies;
    ContinuityCoefficients k;
    ParticleField diffused; // the density the diffusion reads
    struct Body {
        Body(const ContinuityTerms& t, const PairCluster& cluster)
            : terms(t), c(cluster), i(t.fluid, cluster, t.k.rho0, t.diffused) {}
        const ContinuityTerms& terms;
        const PairCluster& c;
        ContinuityLanes i;
        double rate[laneCount] = {};
        float diffuse(std::size_t t) const {
            return terms.with[t].target.isWall() ? 0.0f : terms.k.diffusion;
        }
        template <class W> [[gnu::always_inline]] void target(std::size_t t, const W& kernel) {
            const ContinuityLanes li = i;
            const ContinuityCoefficients k = terms.k;
            const TargetCopies f(terms.copies[t]);
            const float d = diffuse(t);
            const ClusterView cv(c);
            const W w = kernel;
            FloatLanes sum;
            for (std::uint32_t n = c.begin[t], e = c.begin[t + 1]; n < e; ++n) {
                const PairGeometry g(w, cv, n);
                sum += continuityPair(li, f, cv.cj[n], g.dx, g.dy, g.dz, g.r2, g.F, d, k);
            }
            addLanes(rate, sum, c);
        }
        void done(ParticleSet& fluid) const {
            for (std::uint32_t l = 0; l < c.n; ++l) fluid.drho[c.i[l]] = rate[l];
        }
    };
    Body body(const PairCluster& c) const { return {*this, c}; }
};

/// The accelerations: gravity, pressure and the viscosity model K.
template <class Term> struct AccelerationTerms {
    const ParticleSet& fluid;
    const std::vector<Interaction>& with;
    const std::vector<PairFields>& copies;
    Term K;
    Vec3 g;
    struct Body {
        Body(const AccelerationTerms& t, const PairCluster& cluster)
            : terms(t), c(cluster), i(t.fluid, cluster) {
            std::fill(ax, ax + laneCount, t.g.x());
            std::fill(ay, ay + laneCount, t.g.y());
            std::fill(az, az + laneCount, t.g.z());
        }
        const AccelerationTerms& terms;
        const PairCluster& c;
        AccelerationLanes i;
        double ax[laneCount], ay[laneCount], az[laneCount];
        float viscous(std::size_t t) const { return terms.with[t].viscous ? 1.0f : 0.0f; }
        void add(FloatLanes sx, FloatLanes sy, FloatLanes sz) {
            addLanes(ax, sx, c);
            addLanes(ay, sy, c);
            addLanes(az, sz, c);
        }
        template <class W> [[gnu::always_inline]] void target(std::size_t t, const W& kernel) {
            const AccelerationLanes li = i;
            const Term K = terms.K;
            const TargetCopies f(terms.copies[t]);
            const float v = viscous(t); // slip: none
            const ClusterView cv(c);
            const W w = kernel;
            FloatLanes sx, sy, sz;
            for (std::uint32_t n = c.begin[t], e = c.begin[t + 1]; n < e; ++n) {
                const PairGeometry g(w, cv, n);
                accelerationPair(K, li, f, cv.cj[n], g.dx, g.dy, g.dz, g.r2, g.F, v, sx, sy, sz);
            }
            add(sx, sy, sz);
        }
        void done(ParticleSet& fluid) const {
            for (std::uint32_t l = 0; l < c.n; ++l) {
                fluid.ax[c.i[l]] = ax[l];
                fluid.ay[c.i[l]] = ay[l];
                fluid.az[c.i[l]] = az[l];
            }
        }
    };
    Body body(const PairCluster& c) const { return {*this, c}; }
};

/// Both in one sweep: each pair's geometry and kernel gradient once for the two.
template <class Term> struct FusedTerms {
    ContinuityTerms continuity;
    AccelerationTerms<Term> acceleration;
    struct Body {
        ContinuityTerms::Body rate;
        typename AccelerationTerms<Term>::Body a;
        template <class W> [[gnu::always_inline]] void target(std::size_t t, const W& kernel) {
            const ContinuityLanes ri = rate.i;
            const AccelerationLanes ai = a.i;
            const ContinuityCoefficients k = rate.terms.k;
            const Term K = a.terms.K;
            const TargetCopies f(rate.terms.copies[t]);
            const float d = rate.diffuse(t), v = a.viscous(t);
            const ClusterView cv(a.c);
            const W w = kernel;
            FloatLanes sum, sx, sy, sz;
            for (std::uint32_t n = a.c.begin[t], e = a.c.begin[t + 1]; n < e; ++n) {
                const PairGeometry g(w, cv, n);
                const std::uint32_t j = cv.cj[n];
                sum += continuityPair(ri, f, j, g.dx, g.dy, g.dz, g.r2, g.F, d, k);
                accelerationPair(K, ai, f, j, g.dx, g.dy, g.dz, g.r2, g.F, v, sx, sy, sz);
            }
            addLanes(rate.rate, sum, rate.c);
            a.add(sx, sy, sz);
        }
        void done(ParticleSet& fluid) const {
            rate.done(fluid);
            a.done(fluid);
        }
    };
    Body body(const PairCluster& c) const { return {continuity.body(c), acceleration.body(c)}; }
};

/// The sweep of `terms` over the fluid's clusters, after copying the `fields` (a mask of
/// PairFields' arrays) that copy(target, j, values) gives of every target's particle j; the
/// copies, then the clusters, in one parallel region. (A function template, not a generic
/// lambda, around the region: clang 14 compiles no lambda inside `omp parallel` inside one.)
template <class W, class Copy, class Terms>
void sweep(ParticleSet& fluid, const CellList& cells, const std::vector<Interaction>& with,
           const W& kernel, std::uint32_t fields, const Copy& copy, PairScratch& scratch,
           const Terms& terms) {
#pragma omp parallel
    {
        const W w = kernel; // each thread's own copy: its constants stay in registers
        copyPairFields(with, scratch, fields,
                       [&](std::size_t k, std::size_t j, float* v) { copy(with[k], j, v); });
        scratch.clusters().forEach(cells, fluid.owned(), scratch.targetCells(), w.supportRadius(),
                                   [&](const PairCluster& c) {
                                       auto b = terms.body(c);
                                       for (std::size_t t = 0; t < with.size(); ++t) b.target(t, w);
                                       b.done(fluid);
                                   });
    }
}
/// What the continuity and acceleration sweeps copy: copyFields with these.
struct CopyFields {
    double rho0;
    ParticleField diffused;
    std::uint32_t fields;
    void operator()(const Interaction& w, std::size_t j, float* v) const {
        copyFields(w, j, rho0, diffused, fields, v);
    }
};

/// Density summation: rho_i = sum_j m_j W_ij; a wall counts at rest (rho0 V_w, its own mass):
/// its density follows from the fluid's pressure, which follows from this sum.
struct SummationTerms {
    const std::vector<PairFields>& copies;
    struct Body {
        const SummationTerms& terms;
        const PairCluster& c;
        double rho[laneCount] = {};
        template <class W> [[gnu::always_inline]] void target(std::size_t t, const W& kernel) {
            const float* m = terms.copies[t].f[mass].data();
            FloatLanes sum;
            for (std::uint32_t n = c.begin[t]; n < c.begin[t + 1]; ++n) {
                const FloatLanes dx = c.x - c.cx[n], dy = c.y - c.cy[n], dz = c.z - c.cz[n];
                sum += densityTerm<FloatLanes>(m[c.cj[n]],
                                               kernel.W(sqrtOf(dx * dx + dy * dy + dz * dz)));
            }
            addLanes(rho, sum, c);
        }
        void done(ParticleSet& fluid) const {
            for (std::uint32_t l = 0; l < c.n; ++l) fluid.rho[c.i[l]] = rho[l];
        }
    };
    Body body(const PairCluster& c) const { return {*this, c}; }
};
} // namespace

namespace {
template <class W>
void sumDensityWith(const W& kernelRef, ParticleSet& fluid, const CellList& cells,
                    const std::vector<Interaction>& with, PairScratch& scratch) {
    const std::vector<PairFields>& copies = scratch.targets();
    const W kernel = kernelRef;
#pragma omp parallel
    {
        copyPairFields(with, scratch, bits({mass}), [&](std::size_t k, std::size_t j, float* v) {
            v[mass] = static_cast<float>(with[k].target.mass[j]);
        });
        scratch.clusters().forEach(
            cells, fluid.owned(), scratch.targetCells(), kernel.supportRadius(),
            [&](const PairCluster& c) {
                double rho[laneCount] = {};
                for (std::size_t t = 0; t < with.size(); ++t) {
                    const float* m = copies[t].f[mass].data();
                    FloatLanes sum;
                    for (std::uint32_t k = c.begin[t]; k < c.begin[t + 1]; ++k) {
                        const FloatLanes dx = c.x - c.cx[k], dy = c.y - c.cy[k], dz = c.z - c.cz[k];
                        sum += densityTerm<FloatLanes>(
                            m[c.cj[k]], kernel.W(sqrtOf(dx * dx + dy * dy + dz * dz)));
                    }
                    addLanes(rho, sum, c);
                }
                for (std::uint32_t l = 0; l < c.n; ++l) fluid.rho[c.i[l]] = rho[l];
            });
    }
}
} // namespace

void sumDensity(ParticleSet& fluid, const CellList& cells, const std::vector<Interaction>& with,
                const Kernel& kernel, PairScratch& scratch) {
    scratch.forTargets(with);
    std::visit([&](const auto& W) { sumDensityWith(W, fluid, cells, with, scratch); }, kernel);
}

void continuityRate(ParticleSet& fluid, const CellList& cells, const std::vector<Interaction>& with,
                    const Kernel& kernel, const ContinuityCoefficients& coefficients,
                    PairScratch& scratch) {
    const std::vector<PairFields>& copies = scratch.forTargets(with);
    std::visit(
        [&](const auto& kernelRef) {
            const auto W = kernelRef; // a local copy: its constants stay in registers
            sweep(fluid, cells, with, W, continuityFields,
                  CopyFields{coefficients.rho0, &ParticleSet::rho, continuityFields}, scratch,
                  ContinuityTerms{fluid, with, copies, coefficients, &ParticleSet::rho});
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
    const std::vector<PairFields>& copies = scratch.forTargets(with);
    std::visit(
        [&](const auto& kernelRef) {
            viscosity.visit([&](const auto& term) {
                const auto W = kernelRef; // a local copy: its constants stay in registers
                sweep(fluid, cells, with, W, accelerationFields,
                      CopyFields{0.0, &ParticleSet::rho, accelerationFields}, scratch,
                      AccelerationTerms<std::remove_cvref_t<decltype(term)>>{fluid, with, copies,
                                                                             term, g});
            });
        },
        kernel);
}

void continuityRateAndAcceleration(ParticleSet& fluid, const CellList& cells,
                                   const std::vector<Interaction>& with, const Kernel& kernel,
                                   const ContinuityCoefficients& coefficients,
                                   const ViscosityModel& viscosity, const Vec3& g,
                                   ParticleField diffused, PairScratch& scratch) {
    const std::vector<PairFields>& copies = scratch.forTargets(with);
    std::visit(
        [&](const auto& kernelRef) {
            viscosity.visit([&](const auto& term) {
                const auto W = kernelRef;
                using Term = std::remove_cvref_t<decltype(term)>;
                constexpr std::uint32_t both = continuityFields | accelerationFields;
                sweep(fluid, cells, with, W, both, CopyFields{coefficients.rho0, diffused, both},
                      scratch,
                      FusedTerms<Term>{{fluid, with, copies, coefficients, diffused},
                                       {fluid, with, copies, term, g}});
            });
        },
        kernel);
}

} // namespace sph
