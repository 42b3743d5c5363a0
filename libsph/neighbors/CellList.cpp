#include "neighbors/CellList.hpp"

#include <algorithm>
#include <limits>
#include <omp.h>

namespace sph {

void CellList::build(const ParticleSet& set, const CellGrid& grid) {
    grid_ = grid;
    const std::size_t n = set.size();
    const std::size_t nCells = grid.nCells();
    cellOf_.resize(n);
    order_.resize(n);
    cellStart_.resize(nCells + 1);
    const auto maxThreads = static_cast<std::size_t>(omp_get_max_threads());
    counts_.resize(std::max(counts_.size(), maxThreads * nCells)); // grows, never shrinks
    rangeTotals_.resize(std::max(rangeTotals_.size(), maxThreads));
    binned_.resize(n);
    cellStart_[nCells] = static_cast<std::uint32_t>(n);
    // A counting sort in parallel: each thread counts the cells of its own contiguous range of
    // particles; the offsets are laid out cell by cell, thread by thread within a cell; each
    // thread then places its range at its offsets. A cell thus holds its particles in
    // ascending index order, as a serial counting sort would put them.
#pragma omp parallel
    {
        const auto threads = static_cast<std::size_t>(omp_get_num_threads());
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        std::uint32_t* mine = counts_.data() + t * nCells;
        std::fill(mine, mine + nCells, 0u);
        const std::size_t i0 = n * t / threads, i1 = n * (t + 1) / threads;
        for (std::size_t i = i0; i < i1; ++i) {
            const std::uint32_t c = grid.indexOf(set.x[i], set.y[i], set.z[i]);
            cellOf_[i] = c;
            ++mine[c];
        }
#pragma omp barrier
        // Each thread turns the counts of a range of cells into offsets from the range's
        // start, then adds the particles of the ranges before it.
        const std::size_t c0 = nCells * t / threads, c1 = nCells * (t + 1) / threads;
        std::uint32_t total = 0;
        for (std::size_t c = c0; c < c1; ++c)
            for (std::size_t u = 0; u < threads; ++u) {
                std::uint32_t& k = counts_[u * nCells + c];
                const std::uint32_t count = k;
                k = total;
                total += count;
            }
        rangeTotals_[t] = total;
#pragma omp barrier
        std::uint32_t before = 0;
        for (std::size_t u = 0; u < t; ++u) before += rangeTotals_[u];
        for (std::size_t c = c0; c < c1; ++c) {
            for (std::size_t u = 0; u < threads; ++u) counts_[u * nCells + c] += before;
            cellStart_[c] = counts_[c]; // thread 0's offset: the cell's start
        }
#pragma omp barrier
        for (std::size_t i = i0; i < i1; ++i)
            order_[mine[cellOf_[i]]++] = static_cast<std::uint32_t>(i);
#pragma omp barrier
        // Within a cell, by id: an insertion sort, linear when memory is already in cell
        // order. Then the positions in list order. Each thread its own range of cells.
        const std::int64_t* id = set.id.data();
        for (std::size_t c = c0; c < c1; ++c) {
            const std::uint32_t b = cellStart_[c], e = cellStart_[c + 1];
            for (std::uint32_t k = b + 1; k < e; ++k) {
                const std::uint32_t v = order_[k];
                std::uint32_t m = k;
                for (; m > b && id[order_[m - 1]] > id[v]; --m) order_[m] = order_[m - 1];
                order_[m] = v;
            }
            for (std::uint32_t k = b; k < e; ++k) {
                const std::uint32_t i = order_[k];
                binned_[k] = {set.x[i], set.y[i], set.z[i], i};
            }
        }
    }
}

void CellList::sortAndBuild(ParticleSet& set, const CellGrid& grid) {
    build(set, grid);
    set.permute(order_, scratch_, idScratch_);
    build(set, grid);
}

void CellList::sortAndBuild(ParticleSet& set, double cellSize, int dim) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (std::size_t i = 0; i < set.size(); ++i) {
        lo = lo.cwiseMin(set.position(i));
        hi = hi.cwiseMax(set.position(i));
    }
    if (set.empty()) lo = hi = Vec3::Zero();
    sortAndBuild(set, CellGrid(lo, hi, cellSize, dim, 4 * set.size() + 1024));
}

} // namespace sph
