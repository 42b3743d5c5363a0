#include "neighbors/NeighbourList.hpp"

#include <omp.h>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace sph {

namespace {
/// Make room for `more` entries after `used`: 25 % spare so that lists settle quickly.
inline std::uint32_t* roomFor(std::vector<std::uint32_t>& out, std::uint32_t used,
                              std::uint32_t more) {
    if (out.size() < std::size_t{used} + more) {
        const std::size_t size = (std::size_t{used} + more) * 5 / 4 + 64;
        out.reserve(size); // exactly this much, not the doubling resize would pick
        out.resize(size);
    }
    return out.data();
}

/// Append to `out` the index of each candidate k < n closer than sqrt(r2) to (xi, yi, zi), in
/// order, and return how many. `out` has room for n. With AVX-512, eight candidates at a time
/// (compare, then compress-store the kept indices); otherwise one at a time without a branch
/// (each is written, and kept only when it is a neighbour). Both give the same list.
inline std::uint32_t keepWithin(double xi, double yi, double zi, double r2, const double* cx,
                                const double* cy, const double* cz, const std::uint32_t* index,
                                std::size_t n, std::uint32_t* out) {
    std::uint32_t used = 0;
    std::size_t k = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
    const __m512d x = _mm512_set1_pd(xi), y = _mm512_set1_pd(yi), z = _mm512_set1_pd(zi);
    const __m512d limit = _mm512_set1_pd(r2);
    for (; k + 8 <= n; k += 8) {
        const __m512d dx = _mm512_sub_pd(x, _mm512_loadu_pd(cx + k));
        const __m512d dy = _mm512_sub_pd(y, _mm512_loadu_pd(cy + k));
        const __m512d dz = _mm512_sub_pd(z, _mm512_loadu_pd(cz + k));
        // The same operations, in the same order, as the scalar loop below.
        const __m512d d2 = _mm512_add_pd(
            _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
        const __mmask8 keep = _mm512_cmp_pd_mask(d2, limit, _CMP_LT_OQ);
        _mm256_mask_compressstoreu_epi32(
            out + used, keep, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(index + k)));
        used += static_cast<std::uint32_t>(__builtin_popcount(keep));
    }
#endif
    for (; k < n; ++k) {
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
            for (std::size_t t = 0; t < nTargets; ++t) {
                std::uint32_t used = i == iBegin ? 0u : lists_[t].end[i - 1];
                const std::size_t kb = cand.targetBegin[t], ke = cand.targetBegin[t + 1];
                std::uint32_t* o =
                    roomFor(lists_[t].blocks[b], used, static_cast<std::uint32_t>(ke - kb));
                used += keepWithin(xi, yi, zi, r2, cand.x.data() + kb, cand.y.data() + kb,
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
    // Count first, size the buffers once (within their capacity after the first cells), then
    // copy row by row without a capacity check per candidate.
    std::size_t total = 0;
    for (const CellList* t : targets) {
        targetBegin.push_back(total);
        if (t->size() == 0) continue;
        const std::uint32_t* start = t->cellStart();
        grid.forEachRowAround(
            c, reach, [&](std::uint32_t c0, std::uint32_t c1) { total += start[c1] - start[c0]; });
    }
    targetBegin.push_back(total);
    x.resize(total);
    y.resize(total);
    z.resize(total);
    index.resize(total);
    std::size_t m = 0;
    for (const CellList* t : targets) {
        if (t->size() == 0) continue;
        const std::uint32_t* start = t->cellStart();
        const CellList::Binned* p = t->binned();
        grid.forEachRowAround(c, reach, [&](std::uint32_t c0, std::uint32_t c1) {
            for (std::uint32_t k = start[c0], e = start[c1]; k < e; ++k, ++m) {
                x[m] = p[k].x;
                y[m] = p[k].y;
                z[m] = p[k].z;
                index[m] = p[k].index;
            }
        });
    }
}

std::size_t NeighbourLists::pairs(std::size_t t) const {
    std::size_t total = 0;
    const List& l = lists_[t];
    for (std::size_t b = 0; b << blockShift < n_; ++b)
        total += l.end[std::min(n_, (b + 1) << blockShift) - 1];
    return total;
}

} // namespace sph
