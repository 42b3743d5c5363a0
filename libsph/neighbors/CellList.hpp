#pragma once
// Cell-list neighbour search with particles sorted by cell.
//
// Cells are cubes of the support radius, addressed by their integer coordinates packed into a
// 64-bit key (x fastest). No grid is allocated over the domain: only occupied cells exist, so a
// particle far outside the initial box costs nothing. After sorting, the particles of one cell
// are contiguous, and the three cells (x-1, x, x+1) of a row are contiguous too, so a particle's
// neighbours lie in 1 (1D), 3 (2D) or 9 (3D) contiguous ranges of the neighbouring set.

#include "particles/ParticleSet.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace sph {

class CellList {
public:
    /// Sort the set's particles by cell (reordering every field) and index the occupied cells.
    void sortAndBuild(ParticleSet& set, double cellSize, int dim);

    std::size_t nCells() const { return cellKeys_.size(); }
    const std::vector<std::uint64_t>& cellKeys() const { return cellKeys_; }
    const std::vector<std::uint32_t>& cellStart() const { return cellStart_; }
    const std::vector<std::uint32_t>& cellOf() const { return cellOf_; }
    double cellSize() const { return cellSize_; }
    int dim() const { return dim_; }

    /// Key of the cell holding a point (the same packing for every set on the same cell size).
    std::uint64_t keyOf(double px, double py, double pz) const;
    /// Integer coordinates of the cell holding a point.
    std::array<std::int64_t, 3> cellOfPoint(double px, double py, double pz) const;

    /// The particles of the row of cells (cx - 1 .. cx + 1, cy, cz): one contiguous range.
    std::pair<std::uint32_t, std::uint32_t> rowRange(std::int64_t cx, std::int64_t cy,
                                                     std::int64_t cz) const;

    /// Call fn(j, dx, dy, dz, r) for every particle j of `set` (the set this list indexes)
    /// within `radius` (at most the cell size) of the point p, d = p - x_j.
    template <class Fn>
    void forEachNear(const ParticleSet& set, const Vec3& p, double radius, Fn&& fn) const {
        const auto c = cellOfPoint(p.x(), p.y(), p.z());
        const int dyMax = dim_ >= 2 ? 1 : 0, dzMax = dim_ >= 3 ? 1 : 0;
        const double r2Max = radius * radius;
        for (int dz = -dzMax; dz <= dzMax; ++dz)
            for (int dy = -dyMax; dy <= dyMax; ++dy) {
                const auto [b, e] = rowRange(c[0], c[1] + dy, c[2] + dz);
                for (std::uint32_t j = b; j < e; ++j) {
                    const double dx = p.x() - set.x[j], ddy = p.y() - set.y[j],
                                 ddz = p.z() - set.z[j];
                    const double r2 = dx * dx + ddy * ddy + ddz * ddz;
                    if (r2 < r2Max) fn(j, dx, ddy, ddz, std::sqrt(r2));
                }
            }
    }

    static constexpr int bitsPerAxis = 21;
    static constexpr std::int64_t axisOffset = std::int64_t{1} << (bitsPerAxis - 1);
    static std::uint64_t packKey(std::int64_t cx, std::int64_t cy, std::int64_t cz);

private:
    void computeKeys(const ParticleSet& set);
    void indexCells();

    double cellSize_ = 0.0;
    double invCellSize_ = 0.0;
    int dim_ = 3;
    std::vector<std::uint64_t> keys_; // per particle, in the current order
    std::vector<std::pair<std::uint64_t, std::uint32_t>> sortBuffer_;
    std::vector<std::uint32_t> order_;
    std::vector<double> scratch_;
    std::vector<std::int64_t> idScratch_;
    std::vector<std::uint64_t> cellKeys_;  // occupied cells, ascending
    std::vector<std::uint32_t> cellStart_; // nCells + 1 offsets into the particle arrays
    std::vector<std::uint32_t> cellOf_;    // per particle: index of its cell
};

/// For every occupied cell of a query set, the ranges of a target set's particles in the
/// neighbouring rows of cells. Both cell lists must use the same cell size.
class NeighbourRanges {
public:
    void build(const CellList& query, const CellList& target);

    int rowsPerCell() const { return rows_; }
    const std::uint32_t* begin(std::uint32_t cell) const { return &begin_[cell * rows_]; }
    const std::uint32_t* end(std::uint32_t cell) const { return &end_[cell * rows_]; }

private:
    int rows_ = 9;
    std::vector<std::uint32_t> begin_, end_;
};

/// The neighbours of one query set's particles in one target set: positions, cells and support.
/// Cheap to make; make it again after the sets are reordered or resized.
struct Neighbourhood {
    Neighbourhood(const ParticleSet& query, const CellList& queryCells, const ParticleSet& target,
                  const NeighbourRanges& ranges, double supportRadius)
        : qx(query.x.data()), qy(query.y.data()), qz(query.z.data()), tx(target.x.data()),
          ty(target.y.data()), tz(target.z.data()), cellOf(queryCells.cellOf().data()),
          ranges(&ranges), h2(supportRadius * supportRadius) {}

    /// Call fn(j, dx, dy, dz, r) for every target particle j with r = |x_i - x_j| < h, in a fixed
    /// order (so sums are the same whatever the number of threads); d = x_i - x_j.
    template <class Fn> void forEach(std::size_t i, Fn&& fn) const {
        const double xi = qx[i], yi = qy[i], zi = qz[i];
        const std::uint32_t c = cellOf[i];
        const std::uint32_t* b = ranges->begin(c);
        const std::uint32_t* e = ranges->end(c);
        for (int row = 0; row < ranges->rowsPerCell(); ++row) {
            for (std::uint32_t j = b[row]; j < e[row]; ++j) {
                const double dx = xi - tx[j], dy = yi - ty[j], dz = zi - tz[j];
                const double r2 = dx * dx + dy * dy + dz * dz;
                if (r2 < h2) fn(j, dx, dy, dz, std::sqrt(r2));
            }
        }
    }

    const double *qx, *qy, *qz, *tx, *ty, *tz;
    const std::uint32_t* cellOf;
    const NeighbourRanges* ranges;
    double h2;
};

} // namespace sph
