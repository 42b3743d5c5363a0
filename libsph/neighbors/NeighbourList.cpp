#include "neighbors/NeighbourList.hpp"

#include <omp.h>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace sph {

namespace {
/// Make room for `more` entries after `used`, with 1/16 to spare so that lists settle after a
/// few searches (the lists are most of a run's memory: 400 bytes a fluid particle in 3D).
inline std::uint32_t* roomFor(std::vector<std::uint32_t>& out, std::uint32_t used,
                              std::uint32_t more) {
    if (out.size() < std::size_t{used} + more) {
        const std::size_t need = std::size_t{used} + more;
        const std::size_t size = need + need / 16 + 64;
        out.reserve(size); // exactly this much, not the doubling resize would pick
        out.resize(size);
    }
    return out.data();
}

/// Append to `out` the index of each candidate k < n closer than sqrt(r2) to (xi, yi, zi), in
/// order, and return how many. `out` has room for n + 16. Positions are single precision, relative
/// to the corner of the query particle's cell (Candidates::gather), so within a few radii of
/// it: a distance squared keeps about 1e-6 of the radius squared, only a pair within 1e-6 of
/// the radius can be decided otherwise than in double precision, and such a pair's kernel
/// terms are some 1e-18 of a neighbour's (W and F vanish at the radius as (1 - q)^3 or faster).
/// With AVX-512, sixteen candidates at a time (compare, then compress the kept indices in a
/// register and store it whole: `out` has 16 to spare; a compress-store to memory is microcoded
/// on AMD's Zen and 12 % slower);
/// otherwise one at a time without a branch (each is written, and kept only when it is a
/// neighbour).
inline std::uint32_t keepWithin(float xi, float yi, float zi, float r2, const float* cx,
                                const float* cy, const float* cz, const std::uint32_t* index,
                                std::size_t n, std::uint32_t* out) {
    std::uint32_t used = 0;
#if defined(__AVX512F__)
    // Every candidate through the same vector arithmetic, the last few under a mask: a scalar
    // loop for them would round otherwise (the compiler fuses its multiply-adds), and a pair
    // near the radius would then be kept or not depending on where in the buffer it falls,
    // which a parallel run's ghosts change.
    const __m512 x = _mm512_set1_ps(xi), y = _mm512_set1_ps(yi), z = _mm512_set1_ps(zi);
    const __m512 limit = _mm512_set1_ps(r2);
    for (std::size_t k = 0; k < n; k += 16) {
        const __mmask16 valid =
            n - k >= 16 ? __mmask16(0xffff) : static_cast<__mmask16>((1u << (n - k)) - 1u);
        const __m512 dx = _mm512_sub_ps(x, _mm512_maskz_loadu_ps(valid, cx + k));
        const __m512 dy = _mm512_sub_ps(y, _mm512_maskz_loadu_ps(valid, cy + k));
        const __m512 dz = _mm512_sub_ps(z, _mm512_maskz_loadu_ps(valid, cz + k));
        const __m512 d2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)),
                                        _mm512_mul_ps(dz, dz));
        const __mmask16 keep = _mm512_mask_cmp_ps_mask(valid, d2, limit, _CMP_LT_OQ);
        _mm512_storeu_si512(out + used, _mm512_maskz_compress_epi32(
                                            keep, _mm512_maskz_loadu_epi32(valid, index + k)));
        used += static_cast<std::uint32_t>(__builtin_popcount(keep));
    }
#else
    for (std::size_t k = 0; k < n; ++k) {
        const float dx = xi - cx[k], dy = yi - cy[k], dz = zi - cz[k];
        out[used] = index[k];
        used += (dx * dx + dy * dy + dz * dz < r2) ? 1u : 0u;
    }
#endif
    return used;
}

/// The same in double precision, from absolute positions: for a query too far from its cell's
/// corner for single precision (NeighbourLists::build).
inline std::uint32_t keepWithin(double xi, double yi, double zi, double r2, const double* cx,
                                const double* cy, const double* cz, const std::uint32_t* index,
                                std::size_t n, std::uint32_t* out) {
    std::uint32_t used = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double dx = xi - cx[k], dy = yi - cy[k], dz = zi - cz[k];
        out[used] = index[k];
        used += (dx * dx + dy * dy + dz * dz < r2) ? 1u : 0u;
    }
    return used;
}
} // namespace

void NeighbourLists::build(const ParticleSet& query, const std::vector<const CellList*>& targets,
                           double radius) {
    n_ = query.owned();
    const std::size_t nBlocks = (n_ + blockMask) >> blockShift;
    const std::size_t nTargets = targets.size();
    lists_.resize(nTargets);
    for (List& l : lists_) {
        l.end.resize(n_);
        if (l.blocks.size() < nBlocks) l.blocks.resize(nBlocks);
    }
    const double r2 = radius * radius;
    const float r2f = static_cast<float>(r2);
    const double nearCorner = 4.0 * radius; // single precision keeps 1e-6 of r2 within it
    const CellGrid* grid = nullptr;
    for (const CellList* t : targets)
        if (t->size() > 0) grid = &t->grid();
    if (!grid) { // no target particle at all
        for (List& l : lists_) std::fill(l.end.begin(), l.end.end(), 0u);
        return;
    }

    // Particles in one cell share their candidates: the particles of the 3^d cells around it,
    // gathered once into a contiguous per-thread buffer (target after target, each in the
    // cell list's order: rows, cells, ids) and scanned for each particle of the cell. Memory
    // is kept in cell order (Simulation), so consecutive particles mostly share a cell.
    const auto nThreads = static_cast<std::size_t>(omp_get_max_threads());
    if (scratch_.size() < nThreads) scratch_.resize(nThreads);
    const std::int64_t reach = grid->reachFor(radius);

#pragma omp parallel for schedule(dynamic, 4)
    for (std::size_t b = 0; b < nBlocks; ++b) {
        Candidates& cand = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
        const std::size_t iBegin = b << blockShift, iEnd = std::min(n_, iBegin + blockMask + 1);
        std::uint32_t lastCell = ~0u;
        for (std::size_t i = iBegin; i < iEnd; ++i) {
            const double xi = query.x[i], yi = query.y[i], zi = query.z[i];
            const auto c = grid->cellOf(xi, yi, zi);
            const std::uint32_t cell = grid->index(c[0], c[1], c[2]);
            if (cell != lastCell) {
                lastCell = cell;
                cand.gather(targets, *grid, c, reach);
            }
            const double rx = xi - cand.corner[0], ry = yi - cand.corner[1],
                         rz = zi - cand.corner[2];
            // Single precision for a query within a few radii of its cell's corner (a candidate
            // farther out than that is farther than the radius from it, in either precision);
            // in double for a query clamped into an edge cell from far away, or in cells
            // coarsened far beyond the radius.
            const bool precise = std::max({std::abs(rx), std::abs(ry), std::abs(rz)}) <= nearCorner;
            for (std::size_t t = 0; t < nTargets; ++t) {
                std::uint32_t used = i == iBegin ? 0u : lists_[t].end[i - 1];
                const std::size_t kb = cand.targetBegin[t], ke = cand.targetBegin[t + 1];
                std::uint32_t* o =
                    roomFor(lists_[t].blocks[b], used, static_cast<std::uint32_t>(ke - kb + 16));
                if (precise)
                    used += keepWithin(static_cast<float>(rx), static_cast<float>(ry),
                                       static_cast<float>(rz), r2f, cand.fx.data() + kb,
                                       cand.fy.data() + kb, cand.fz.data() + kb,
                                       cand.index.data() + kb, ke - kb, o + used);
                else
                    used +=
                        keepWithin(xi, yi, zi, r2, cand.x.data() + kb, cand.y.data() + kb,
                                   cand.z.data() + kb, cand.index.data() + kb, ke - kb, o + used);
                lists_[t].end[i] = used;
            }
        }
    }
}

void NeighbourLists::Candidates::gather(const std::vector<const CellList*>& targets,
                                        const CellGrid& grid, const std::array<std::int64_t, 3>& c,
                                        std::int64_t reach) {
    targetBegin.clear();
    corner = grid.cornerOf(c);
    // Count first, size the buffers once (within their capacity after the first cells), then
    // copy row by row without a capacity check per candidate.
    std::size_t total = 0;
    for (const CellList* t : targets) {
        targetBegin.push_back(total);
        total += t->countAround(c, reach);
    }
    targetBegin.push_back(total);
    for (std::vector<double>* v : {&x, &y, &z}) v->resize(total);
    for (std::vector<float>* v : {&fx, &fy, &fz}) v->resize(total);
    index.resize(total);
    std::size_t m = 0;
    for (const CellList* t : targets)
        t->forEachAround(c, reach, [&](const CellList::Binned& p) {
            x[m] = p.x;
            y[m] = p.y;
            z[m] = p.z;
            fx[m] = static_cast<float>(p.x - corner[0]);
            fy[m] = static_cast<float>(p.y - corner[1]);
            fz[m] = static_cast<float>(p.z - corner[2]);
            index[m++] = p.index;
        });
}

std::size_t NeighbourLists::pairs(std::size_t t) const {
    std::size_t total = 0;
    const List& l = lists_[t];
    for (std::size_t b = 0; b << blockShift < n_; ++b)
        total += l.end[std::min(n_, (b + 1) << blockShift) - 1];
    return total;
}

} // namespace sph
