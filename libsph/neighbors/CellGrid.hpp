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

    /// Call rows(c0, c1) for each row of the block of cells within `reach` cells of cell c
    /// (clamped to the grid): the cells c0 .. c1 - 1, consecutive numbers, rows in z then y.
    template <class Rows>
    void forEachRowAround(const std::array<std::int64_t, 3>& c, std::int64_t reach,
                          Rows&& rows) const {
        const std::int64_t x0 = std::max<std::int64_t>(c[0] - reach, 0);
        const std::int64_t x1 = std::min(c[0] + reach, n_[0] - 1);
        const std::int64_t y0 = dim_ >= 2 ? std::max<std::int64_t>(c[1] - reach, 0) : 0;
        const std::int64_t y1 = dim_ >= 2 ? std::min(c[1] + reach, n_[1] - 1) : 0;
        const std::int64_t z0 = dim_ >= 3 ? std::max<std::int64_t>(c[2] - reach, 0) : 0;
        const std::int64_t z1 = dim_ >= 3 ? std::min(c[2] + reach, n_[2] - 1) : 0;
        for (std::int64_t cz = z0; cz <= z1; ++cz)
            for (std::int64_t cy = y0; cy <= y1; ++cy)
                rows(index(x0, cy, cz), index(x1, cy, cz) + 1);
    }
    /// The lower corner of cell c: its absolute index times the cell size, so the same point
    /// whatever box the grid covers.
    std::array<double, 3> cornerOf(const std::array<std::int64_t, 3>& c) const {
        std::array<double, 3> corner{0.0, 0.0, 0.0};
        for (int k = 0; k < dim_; ++k) corner[k] = static_cast<double>(first_[k] + c[k]) * size_;
        return corner;
    }
    /// The cells a search within `radius` must reach on each side.
    std::int64_t reachFor(double radius) const {
        return static_cast<std::int64_t>(std::ceil(radius * invSize_));
    }

private:
    int dim_ = 3;
    double size_ = 0.0, invSize_ = 0.0;
    std::array<std::int64_t, 3> first_{0, 0, 0}; // absolute index of cell 0 along each axis
    std::array<std::int64_t, 3> n_{1, 1, 1};
};

} // namespace sph
