#include "neighbors/CellList.hpp"

#include <algorithm>

namespace sph {

std::uint64_t CellList::packKey(std::int64_t cx, std::int64_t cy, std::int64_t cz) {
    auto axis = [](std::int64_t c) {
        const std::int64_t max = (std::int64_t{1} << bitsPerAxis) - 1;
        return static_cast<std::uint64_t>(std::clamp<std::int64_t>(c + axisOffset, 0, max));
    };
    return (axis(cz) << (2 * bitsPerAxis)) | (axis(cy) << bitsPerAxis) | axis(cx);
}

std::uint64_t CellList::keyOf(double px, double py, double pz) const {
    const auto c = cellOfPoint(px, py, pz);
    return packKey(c[0], c[1], c[2]);
}

std::array<std::int64_t, 3> CellList::cellOfPoint(double px, double py, double pz) const {
    auto cell = [this](double v) -> std::int64_t {
        const double c = std::floor(v * invCellSize_);
        // Out-of-range (or NaN) coordinates land in an edge cell instead of overflowing.
        const double lim = static_cast<double>(axisOffset);
        if (!(c > -lim)) return -axisOffset;
        if (!(c < lim)) return axisOffset - 1;
        return static_cast<std::int64_t>(c);
    };
    return {cell(px), dim_ >= 2 ? cell(py) : 0, dim_ >= 3 ? cell(pz) : 0};
}

std::pair<std::uint32_t, std::uint32_t> CellList::rowRange(std::int64_t cx, std::int64_t cy,
                                                           std::int64_t cz) const {
    const auto first =
        std::lower_bound(cellKeys_.begin(), cellKeys_.end(), packKey(cx - 1, cy, cz));
    const auto last = std::upper_bound(first, cellKeys_.end(), packKey(cx + 1, cy, cz));
    return {cellStart_[first - cellKeys_.begin()], cellStart_[last - cellKeys_.begin()]};
}

void CellList::computeKeys(const ParticleSet& set) {
    const std::size_t n = set.size();
    keys_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) keys_[i] = keyOf(set.x[i], set.y[i], set.z[i]);
}

void CellList::sortAndBuild(ParticleSet& set, double cellSize, int dim) {
    cellSize_ = cellSize;
    invCellSize_ = 1.0 / cellSize;
    dim_ = dim;
    computeKeys(set);
    const std::size_t n = set.size();
    if (!std::is_sorted(keys_.begin(), keys_.end())) {
        // (key, old index) pairs: equal keys keep their old order, so the sort is deterministic.
        sortBuffer_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            sortBuffer_[i] = {keys_[i], static_cast<std::uint32_t>(i)};
        std::sort(sortBuffer_.begin(), sortBuffer_.end());
        order_.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            order_[k] = sortBuffer_[k].second;
            keys_[k] = sortBuffer_[k].first;
        }
        set.permute(order_, scratch_, idScratch_);
    }
    indexCells();
}

void CellList::indexCells() {
    const std::size_t n = keys_.size();
    cellKeys_.clear();
    cellStart_.clear();
    cellOf_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (i == 0 || keys_[i] != keys_[i - 1]) {
            cellKeys_.push_back(keys_[i]);
            cellStart_.push_back(static_cast<std::uint32_t>(i));
        }
        cellOf_[i] = static_cast<std::uint32_t>(cellKeys_.size() - 1);
    }
    cellStart_.push_back(static_cast<std::uint32_t>(n));
}

void NeighbourRanges::build(const CellList& query, const CellList& target) {
    const int dim = query.dim();
    rows_ = dim == 1 ? 1 : dim == 2 ? 3 : 9;
    const std::size_t nCells = query.nCells();
    begin_.resize(nCells * rows_);
    end_.resize(nCells * rows_);
    const std::uint64_t mask = (std::uint64_t{1} << CellList::bitsPerAxis) - 1;
    const int dyMax = dim >= 2 ? 1 : 0, dzMax = dim >= 3 ? 1 : 0;

#pragma omp parallel for schedule(static)
    for (std::size_t c = 0; c < nCells; ++c) {
        const std::uint64_t key = query.cellKeys()[c];
        const auto cx = static_cast<std::int64_t>(key & mask) - CellList::axisOffset;
        const auto cy =
            static_cast<std::int64_t>((key >> CellList::bitsPerAxis) & mask) - CellList::axisOffset;
        const auto cz = static_cast<std::int64_t>((key >> (2 * CellList::bitsPerAxis)) & mask) -
                        CellList::axisOffset;
        int row = 0;
        for (int dz = -dzMax; dz <= dzMax; ++dz) {
            for (int dy = -dyMax; dy <= dyMax; ++dy, ++row) {
                const auto [b, e] = target.rowRange(cx, cy + dy, cz + dz);
                begin_[c * rows_ + row] = b;
                end_[c * rows_ + row] = e;
            }
        }
    }
}

} // namespace sph
