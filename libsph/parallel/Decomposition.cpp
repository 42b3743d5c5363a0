#include "parallel/Decomposition.hpp"

#include <algorithm>
#include <numeric>

namespace sph {

namespace {
/// `members` (indices of points) cut into `parts` groups of equal weight by the coordinate
/// `axis`, as lists of indices: a point goes to the group whose share of the total weight holds
/// the middle of its own (equal weights: equal counts, to one point).
std::vector<std::vector<std::size_t>> split(const std::vector<Vec3>& points,
                                            const std::vector<double>& weight,
                                            std::vector<std::size_t> members, int axis, int parts) {
    std::stable_sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
        return points[a][axis] < points[b][axis];
    });
    double total = 0.0;
    for (std::size_t i : members) total += weight[i];
    std::vector<std::vector<std::size_t>> groups(static_cast<std::size_t>(parts));
    double before = 0.0;
    for (std::size_t i : members) {
        const double middle = before + 0.5 * weight[i];
        const int g = total > 0.0 ? static_cast<int>(middle / total * parts) : 0;
        groups[static_cast<std::size_t>(std::min(g, parts - 1))].push_back(i);
        before += weight[i];
    }
    return groups;
}
} // namespace

const std::vector<std::string>& decompositionMethodNames() {
    static const std::vector<std::string> names = {"simple", "hierarchical"};
    return names;
}

std::vector<int> decompose(const std::vector<Vec3>& points, const DecompositionConfig& config) {
    return decompose(points, std::vector<double>(points.size(), 1.0), config);
}

std::vector<int> decompose(const std::vector<Vec3>& points, const std::vector<double>& weight,
                           const DecompositionConfig& config) {
    const std::array<int, 3>& n = config.n;
    const std::array<int, 3> stride = {1, n[0], n[0] * n[1]}; // id = ix + nx (iy + ny iz)
    std::vector<int> id(points.size(), 0);
    std::vector<std::size_t> all(points.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    if (config.method == DecompositionConfig::Method::simple) {
        for (int axis = 0; axis < 3; ++axis) {
            const auto groups = split(points, weight, all, axis, n[axis]);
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
            auto parts = split(points, weight, g, axis, n[axis]);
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
