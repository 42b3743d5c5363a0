#include "neighbors/CellGrid.hpp"

#include <algorithm>

namespace sph {

CellGrid::CellGrid(const Vec3& lo, const Vec3& hi, double cellSize, int dim, std::size_t maxCells)
    : dim_(dim) {
    // 2^21 cells an axis at most keep every index in 64 bits and far from overflow.
    constexpr double maxPerAxis = 2097152.0;
    for (double size = cellSize;; size *= 1.25) {
        double cells = 1.0;
        for (int k = 0; k < dim; ++k) {
            const double first = std::floor(lo[k] / size), last = std::floor(hi[k] / size);
            const double n = std::isfinite(first) && std::isfinite(last)
                                 ? std::clamp(last - first + 1.0, 1.0, maxPerAxis)
                                 : 1.0;
            first_[k] = std::isfinite(first) ? static_cast<std::int64_t>(first) : 0;
            n_[k] = static_cast<std::int64_t>(n);
            cells *= n;
        }
        size_ = size;
        if (cells <= static_cast<double>(std::max<std::size_t>(maxCells, 1))) break;
    }
    invSize_ = 1.0 / size_;
    for (int k = dim; k < 3; ++k) {
        first_[k] = 0;
        n_[k] = 1;
    }
}

bool CellGrid::covers(const Vec3& lo, const Vec3& hi) const {
    if (empty()) return false;
    for (int k = 0; k < dim_; ++k) {
        const double first = std::floor(lo[k] * invSize_), last = std::floor(hi[k] * invSize_);
        if (!(first >= static_cast<double>(first_[k]) &&
              last <= static_cast<double>(first_[k] + n_[k] - 1)))
            return false;
    }
    return true;
}

} // namespace sph
