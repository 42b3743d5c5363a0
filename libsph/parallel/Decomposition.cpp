#include "parallel/Decomposition.hpp"

#include <algorithm>
#include <numeric>

namespace sph {

namespace {
/// `members` (indices of points) cut into `parts` groups of equal count by the coordinate
/// `axis`, as lists of indices; the first size % parts groups get one point more.
std::vector<std::vector<std::size_t>> split(const std::vector<Vec3>& points,
                                            std::vector<std::size_t> members, int axis, int parts) {
    std::stable_sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
        return points[a][axis] < points[b][axis];
    });
    std::vector<std::vector<std::size_t>> groups(static_cast<std::size_t>(parts));
    const std::size_t n = members.size(), each = n / parts, extra = n % parts;
    std::size_t first = 0;
    for (int g = 0; g < parts; ++g) {
        const std::size_t count = each + (static_cast<std::size_t>(g) < extra ? 1 : 0);
        groups[g].assign(members.begin() + static_cast<std::ptrdiff_t>(first),
                         members.begin() + static_cast<std::ptrdiff_t>(first + count));
        first += count;
    }
    return groups;
}
} // namespace

const std::vector<std::string>& decompositionMethodNames() {
    static const std::vector<std::string> names = {"simple", "hierarchical"};
    return names;
}

std::vector<int> decompose(const std::vector<Vec3>& points, const DecompositionConfig& config) {
    const std::array<int, 3>& n = config.n;
    const std::array<int, 3> stride = {1, n[0], n[0] * n[1]}; // id = ix + nx (iy + ny iz)
    std::vector<int> id(points.size(), 0);
    std::vector<std::size_t> all(points.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    if (config.method == DecompositionConfig::Method::simple) {
        for (int axis = 0; axis < 3; ++axis) {
            const auto groups = split(points, all, axis, n[axis]);
            for (int g = 0; g < n[axis]; ++g)
                for (std::size_t i : groups[g]) id[i] += g * stride[axis];
        }
        return id;
    }
    // hierarchical: each group of the previous cuts is cut along the next axis of `order`
    std::vector<std::vector<std::size_t>> groups = {all};
    for (int axis : config.order) {
        std::vector<std::vector<std::size_t>> next;
        for (const auto& g : groups) {
            auto parts = split(points, g, axis, n[axis]);
            for (int p = 0; p < n[axis]; ++p) {
                for (std::size_t i : parts[p]) id[i] += p * stride[axis];
                next.push_back(std::move(parts[p]));
            }
        }
        groups = std::move(next);
    }
    return id;
}

} // namespace sph
