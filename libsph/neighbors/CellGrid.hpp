#pragma once
// A uniform grid of cubic cells over a box, shared by every particle set of a simulation.
//
// Cell boundaries lie on multiples of the cell size from the coordinate origin, so a particle's
// cell does not depend on the box the grid happens to cover: growing the grid changes which
// cells exist, never which cell a particle is in. Cells are numbered x fastest, so the cells of
// a row (fixed y and z) have consecutive numbers.

#include "core/Vector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace sph {

class CellGrid {
public:
    CellGrid() = default;
    /// Cells of `cellSize`, covering [lo, hi] in the first `dim` axes. When that would take
    /// more than `maxCells` cells, the cells are made larger until it does not (neighbour
    /// searches stay correct with larger cells, only slower).
    CellGrid(const Vec3& lo, const Vec3& hi, double cellSize, int dim, std::size_t maxCells);

    int dim() const { return dim_; }
    double cellSize() const { return size_; }
    const std::array<std::int64_t, 3>& extent() const { return n_; }
    std::size_t nCells() const { return static_cast<std::size_t>(n_[0] * n_[1] * n_[2]); }
    bool empty() const { return size_ == 0.0; }

    /// The same cells as another grid.
    bool sameAs(const CellGrid& o) const {
        return dim_ == o.dim_ && size_ == o.size_ && first_ == o.first_ && n_ == o.n_;
    }
    /// True when every point of [lo, hi] lies in a cell of this grid.
    bool covers(const Vec3& lo, const Vec3& hi) const;

    /// The cell coordinate of x along one axis, clamped to the grid (NaN goes to cell 0).
    std::int64_t cellAlong(int axis, double x) const {
        const double c = std::floor(x * invSize_) - static_cast<double>(first_[axis]);
        if (!(c >= 0.0)) return 0;
        const double last = static_cast<double>(n_[axis] - 1);
        return c >= last ? n_[axis] - 1 : static_cast<std::int64_t>(c);
    }
    std::array<std::int64_t, 3> cellOf(double x, double y, double z) const {
        return {cellAlong(0, x), dim_ >= 2 ? cellAlong(1, y) : 0, dim_ >= 3 ? cellAlong(2, z) : 0};
    }
    std::uint32_t index(std::int64_t cx, std::int64_t cy, std::int64_t cz) const {
        return static_cast<std::uint32_t>((cz * n_[1] + cy) * n_[0] + cx);
    }
    std::uint32_t indexOf(double x, double y, double z) const {
        const auto c = cellOf(x, y, z);
        return index(c[0], c[1], c[2]);
    }
    /// The lower corner of cell c along one axis [m].
    double lowerEdge(int axis, std::int64_t c) const {
        return static_cast<double>(first_[axis] + c) * size_;
    }

    /// Call rows(c0, c1) for each row of cells that may hold a point within `radius` of p:
    /// the cells c0 .. c1 - 1 (consecutive numbers, one row). The stencil is trimmed to the
    /// sphere row by row: rows that cannot reach it are skipped, and each row spans only the
    /// cells the sphere overlaps.
    template <class Rows>
    void forEachRowNear(double px, double py, double pz, double radius, Rows&& rows) const;

private:
    int dim_ = 3;
    double size_ = 0.0, invSize_ = 0.0;
    std::array<std::int64_t, 3> first_{0, 0, 0}; // absolute index of cell 0 along each axis
    std::array<std::int64_t, 3> n_{1, 1, 1};
};

template <class Rows>
void CellGrid::forEachRowNear(double px, double py, double pz, double radius, Rows&& rows) const {
    // Everything in cell units: the point sits in cell c at fraction f of it (outside [0, 1)
    // only for a point beyond the grid, which the same formulas handle).
    const CellGrid& g = *this;
    const double inv = 1.0 / g.cellSize();
    // A hair wider than the sphere, so that rounding never drops a pair that the exact distance
    // test of the caller would keep.
    const double R2 = radius * radius * inv * inv * (1.0 + 1e-9);
    const auto reach = static_cast<std::int64_t>(std::ceil(radius * inv));
    const auto& n = g.extent();
    const int dim = g.dim();
    const double p[3] = {px, py, pz};
    std::int64_t c[3] = {0, 0, 0};
    double f[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < dim; ++a) {
        c[a] = g.cellAlong(a, p[a]);
        f[a] = (p[a] - g.lowerEdge(a, c[a])) * inv;
    }
    // The distance from the point to the slab of cell c + d along an axis, squared.
    auto gap2 = [](double fa, std::int64_t d) {
        const double dd = static_cast<double>(d);
        const double gap = std::max({0.0, dd - fa, fa - dd - 1.0});
        return gap * gap;
    };
    const std::int64_t rz = dim >= 3 ? reach : 0, ry = dim >= 2 ? reach : 0;
    for (std::int64_t dz = std::max(-rz, -c[2]); dz <= std::min(rz, n[2] - 1 - c[2]); ++dz) {
        const double gz2 = gap2(f[2], dz);
        for (std::int64_t dy = std::max(-ry, -c[1]); dy <= std::min(ry, n[1] - 1 - c[1]); ++dy) {
            const double d2 = gz2 + gap2(f[1], dy);
            if (d2 >= R2) continue;
            // The cells of the row the sphere overlaps.
            std::int64_t lo = -reach, hi = reach;
            while (lo <= hi && d2 + gap2(f[0], lo) >= R2) ++lo;
            while (hi >= lo && d2 + gap2(f[0], hi) >= R2) --hi;
            lo = std::max(lo, -c[0]);
            hi = std::min(hi, n[0] - 1 - c[0]);
            if (lo > hi) continue;
            const std::uint32_t row = g.index(c[0], c[1] + dy, c[2] + dz);
            rows(static_cast<std::uint32_t>(row + lo), static_cast<std::uint32_t>(row + hi + 1));
        }
    }
}

} // namespace sph
