#include "neighbors/CellList.hpp"

#include <limits>

namespace sph {

void CellList::build(const ParticleSet& set, const CellGrid& grid) {
    grid_ = grid;
    const std::size_t n = set.size();
    const std::size_t nCells = grid.nCells();
    cellOf_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) cellOf_[i] = grid.indexOf(set.x[i], set.y[i], set.z[i]);

    // Counting sort: count each cell's particles and turn the counts into cell ends.
    cellStart_.assign(nCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++cellStart_[cellOf_[i] + 1];
    for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
    order_.resize(n);
    // cellStart_[c + 1] is the end of cell c: fill each cell downwards from it, after which
    // cellStart_[c + 1] is the start of cell c; shift by one so that cellStart_[c] is.
    for (std::size_t i = n; i-- > 0;)
        order_[--cellStart_[cellOf_[i] + 1]] = static_cast<std::uint32_t>(i);
    for (std::size_t c = 0; c < nCells; ++c) cellStart_[c] = cellStart_[c + 1];
    cellStart_[nCells] = static_cast<std::uint32_t>(n);
    // Within a cell, by id: an insertion sort, linear when memory is already in cell order.
    const std::int64_t* id = set.id.data();
#pragma omp parallel for schedule(static)
    for (std::size_t c = 0; c < nCells; ++c) {
        const std::uint32_t b = cellStart_[c], e = cellStart_[c + 1];
        for (std::uint32_t k = b + 1; k < e; ++k) {
            const std::uint32_t v = order_[k];
            std::uint32_t m = k;
            for (; m > b && id[order_[m - 1]] > id[v]; --m) order_[m] = order_[m - 1];
            order_[m] = v;
        }
    }
    binned_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t i = order_[k];
        binned_[k] = {set.x[i], set.y[i], set.z[i], i};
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
