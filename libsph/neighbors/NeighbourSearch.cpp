#include "neighbors/NeighbourSearch.hpp"

#include <algorithm>
#include <limits>

namespace sph {

NeighbourSearch::NeighbourSearch(std::vector<std::vector<std::size_t>> sees, double radius, int dim)
    : sees_(std::move(sees)), radius_(radius), dim_(dim), cellsVersion_(sees_.size(), -1),
      cells_(sees_.size()), targetCells_(sees_.size()), lists_(sees_.size()) {
    for (std::size_t q = 0; q < sees_.size(); ++q)
        for (const std::size_t t : sees_[q]) targetCells_[q].push_back(&cells_[t]);
}

void NeighbourSearch::updateGrid(const std::vector<ParticleSet>& sets, Rebin rebin,
                                 const std::vector<char>& fixed) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    std::size_t n = 0;
    bounds_.resize(sets.size());
    for (std::size_t k = 0; k < sets.size(); ++k) {
        const ParticleSet& s = sets[k];
        const std::size_t m = s.size();
        n += m;
        // A fixed set's bounds from its last start (it has not moved since).
        if (!fixed[k] || rebin == Rebin::everything) {
            double lx = std::numeric_limits<double>::max(), ly = lx, lz = lx;
            double hx = -lx, hy = -lx, hz = -lx;
#pragma omp parallel for schedule(static) reduction(min : lx, ly, lz) reduction(max : hx, hy, hz)
            for (std::size_t i = 0; i < m; ++i) {
                lx = std::min(lx, s.x[i]);
                ly = std::min(ly, s.y[i]);
                lz = std::min(lz, s.z[i]);
                hx = std::max(hx, s.x[i]);
                hy = std::max(hy, s.y[i]);
                hz = std::max(hz, s.z[i]);
            }
            bounds_[k] = {Vec3(lx, ly, lz), Vec3(hx, hy, hz)};
        }
        lo = lo.cwiseMin(bounds_[k].first);
        hi = hi.cwiseMax(bounds_[k].second);
    }
    if (n == 0) return;
    if (grid_.covers(lo, hi)) return;
    // A grid clipped to the bulk leaves a few particles outside, in its edge cells; look again
    // only when the particles are next reordered, not at every search.
    if (gridClipped_ && rebin == Rebin::moving) return;
    // Cells of the support radius: each particle's neighbours lie in the 3^d cells around its
    // own. A margin keeps the grid through small excursions.
    const std::size_t maxCells = 8 * n + 4096;
    auto gridOver = [&](const Vec3& a, const Vec3& b, std::size_t limit) {
        const Vec3 margin = Vec3::Constant(radius_) + 0.05 * (b - a);
        return CellGrid(a - margin, b + margin, radius_, dim_, limit);
    };
    CellGrid grid = gridOver(lo, hi, std::numeric_limits<std::size_t>::max());
    gridClipped_ = grid.nCells() > maxCells;
    if (gridClipped_) {
        // A few particles far from the rest (spray in a large domain) would make the grid
        // huge, or its cells coarse: cover the bulk, from the 0.01 % to the 99.99 % quantile
        // of each coordinate, and let the outliers sit in the edge cells. That stays exact:
        // clamping to the grid moves two particles' cells at most as far apart as they were,
        // so neighbours still lie in adjacent cells; only those crowded cells cost more.
        Vec3 qlo = lo, qhi = hi;
        for (int k = 0; k < dim_; ++k) {
            coordinates_.clear();
            for (const ParticleSet& set : sets) {
                const std::vector<double>& c = k == 0 ? set.x : k == 1 ? set.y : set.z;
                coordinates_.insert(coordinates_.end(), c.begin(), c.end());
            }
            const auto at = [&](double q) {
                const auto nth = coordinates_.begin() +
                                 static_cast<std::ptrdiff_t>(q * (coordinates_.size() - 1));
                std::nth_element(coordinates_.begin(), nth, coordinates_.end());
                return *nth;
            };
            qlo[k] = at(1e-4);
            qhi[k] = at(1.0 - 1e-4);
        }
        grid = gridOver(qlo, qhi, maxCells);
    }
    if (grid.sameAs(grid_)) return;
    grid_ = grid;
    ++gridVersion_;
}

void NeighbourSearch::update(std::vector<ParticleSet>& sets, Rebin rebin,
                             const std::vector<char>& fixed, bool reorder,
                             const std::vector<char>& lists) {
    updateGrid(sets, rebin, fixed);
    for (std::size_t s = 0; s < sets.size(); ++s) {
        if (fixed[s] && cellsVersion_[s] == gridVersion_ && rebin != Rebin::everything) continue;
        if (reorder && (rebin != Rebin::moving || fixed[s]))
            cells_[s].sortAndBuild(sets[s], grid_);
        else
            cells_[s].build(sets[s], grid_);
        cellsVersion_[s] = gridVersion_;
    }
    for (std::size_t q = 0; q < sets.size(); ++q)
        if (lists[q]) lists_[q].build(sets[q], targetCells_[q], radius_);
}

void NeighbourSearch::sortOwned(ParticleSet& set, std::size_t s) {
    cells_[s].sortAndBuild(set, radius_, dim_);
    cellsVersion_[s] = -1;
}

std::size_t NeighbourSearch::countPairs(const ParticleSet& query, std::size_t q) const {
    const float r2 = static_cast<float>(radius_ * radius_);
    const std::vector<const CellList*>& targets = targetCells_[q];
    std::size_t found = 0;
#pragma omp parallel reduction(+ : found)
    counting_.forEach(cells_[q], query.owned(), targets, radius_, [&](const PairCluster& c) {
        for (std::uint32_t k = 0; k < c.begin[targets.size()]; ++k) {
            const FloatLanes dx = c.x - c.cx[k], dy = c.y - c.cy[k], dz = c.z - c.cz[k];
            const FloatLanes d2 = dx * dx + dy * dy + dz * dz;
            for (std::uint32_t l = 0; l < c.n; ++l) found += d2[static_cast<int>(l)] < r2 ? 1 : 0;
        }
    });
    return found;
}

} // namespace sph
