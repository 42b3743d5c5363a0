#include "parallel/Decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();
/// Bisection steps for a cut: the interval halves each step, to the spacing of doubles.
constexpr int bisectionSteps = 64;
} // namespace

const std::vector<std::string>& decompositionMethodNames() {
    static const std::vector<std::string> names = {"simple", "hierarchical"};
    return names;
}

std::array<int, 3> Decomposition::axes() const {
    return nested() ? config_.order : std::array<int, 3>{0, 1, 2};
}

int Decomposition::partAt(int level, int group, double coordinate) const {
    const int parts = config_.n[axes()[level]];
    if (parts == 1) return 0;
    const std::vector<double>& c = cuts_[level];
    const auto first = c.begin() + (nested() ? group : 0) * (parts - 1);
    return static_cast<int>(std::upper_bound(first, first + (parts - 1), coordinate) - first);
}

Decomposition::Decomposition(const DecompositionConfig& config, std::span<const PointBlock> blocks,
                             const Communicator& comm)
    : config_(config) {
    // Level by level: each point's group (its parts at the levels before), then the cuts of
    // every group at this level, all bisected together, one reduction a step. A cut is found
    // three times: at its work quantile, and at the least and the most particles below it that
    // the memory bound allows; the cut is the first, moved within the other two.
    std::size_t points = 0;
    for (const PointBlock& b : blocks) points += b.size;
    const auto forEachPoint = [&](auto&& fn) {
        std::size_t n = 0;
        for (const PointBlock& b : blocks)
            for (std::size_t i = 0; i < b.size; ++i, ++n) fn(n, b, i);
    };
    std::vector<int> group(points, 0);
    int groups = 1;
    int cutLevels = 0;
    for (int level = 0; level < 3; ++level) cutLevels += config_.n[level] > 1;
    // Each level's share of the memory bound: nested, the bounds multiply.
    const double levelBound =
        cutLevels > 0 ? std::pow(1.0 + config_.maxMemoryImbalance, 1.0 / cutLevels) - 1.0 : 0.0;
    for (int level = 0; level < 3; ++level) {
        const int axis = axes()[level], parts = config_.n[axis];
        const int cutGroups = nested() ? groups : 1;
        const auto g = [&](std::size_t n) { return nested() ? group[n] : 0; };
        if (parts > 1) {
            const std::size_t nCuts = static_cast<std::size_t>(cutGroups) * (parts - 1);
            // Each group's extent, work and particles.
            std::vector<double> lo(cutGroups, infinity), hi(cutGroups, infinity);
            std::vector<std::int64_t> total(2 * cutGroups, 0); // work, then particles
            forEachPoint([&](std::size_t n, const PointBlock& b, std::size_t i) {
                const double x = b.at(axis, i);
                lo[g(n)] = std::min(lo[g(n)], x);
                hi[g(n)] = std::min(hi[g(n)], -x);
                total[g(n)] += b.workOf(i);
                total[cutGroups + g(n)] += 1;
            });
            comm.min(lo);
            comm.min(hi);
            comm.sum(total);
            // Query 3 j + m of cut j: m = 0 its work quantile, 1 the least particles below it
            // (target: fewer below is short), 2 one more than the most (fewer below is within).
            // A slab between two cuts has the slack of both: each takes half, an end cut all.
            const double slack = parts == 2 ? levelBound : 0.5 * levelBound;
            const std::size_t nQueries = 3 * nCuts;
            std::vector<double> below(nQueries), above(nQueries), target(nQueries), mid(nQueries);
            std::vector<std::int64_t> sumBelow(nQueries), sumBelowLo(nQueries, 0),
                sumBelowHi(nQueries);
            for (int c = 0; c < cutGroups; ++c)
                for (int k = 0; k < parts - 1; ++k) {
                    const std::size_t j = static_cast<std::size_t>(c) * (parts - 1) + k;
                    const bool empty = !(lo[c] <= -hi[c]);
                    const double particles = static_cast<double>(total[cutGroups + c]);
                    const double share = particles * (k + 1) / parts;
                    const double room = slack * particles / parts;
                    target[3 * j] = static_cast<double>(total[c]) * (k + 1) / parts;
                    target[3 * j + 1] = share - room;
                    target[3 * j + 2] = std::floor(share + room) + 1.0;
                    for (std::size_t q = 3 * j; q < 3 * j + 3; ++q) {
                        below[q] = empty ? 0.0 : lo[c];
                        above[q] = empty ? 0.0 : std::nextafter(-hi[c], infinity);
                        sumBelowHi[q] = q == 3 * j ? total[c] : total[cutGroups + c];
                    }
                }
            // Invariant: the sum below `below` is short of the target, below `above` not.
            for (int step = 0; step < bisectionSteps; ++step) {
                for (std::size_t q = 0; q < nQueries; ++q) mid[q] = 0.5 * (below[q] + above[q]);
                std::fill(sumBelow.begin(), sumBelow.end(), 0);
                forEachPoint([&](std::size_t n, const PointBlock& b, std::size_t i) {
                    const double x = b.at(axis, i);
                    const std::int64_t w = b.workOf(i);
                    const std::size_t first = 3 * static_cast<std::size_t>(g(n)) * (parts - 1);
                    for (std::size_t q = first; q < first + 3 * (parts - 1); q += 3) {
                        if (x < mid[q]) sumBelow[q] += w;
                        if (x < mid[q + 1]) sumBelow[q + 1] += 1;
                        if (x < mid[q + 2]) sumBelow[q + 2] += 1;
                    }
                });
                comm.sum(sumBelow);
                for (std::size_t q = 0; q < nQueries; ++q) {
                    if (static_cast<double>(sumBelow[q]) < target[q]) {
                        below[q] = mid[q];
                        sumBelowLo[q] = sumBelow[q];
                    } else {
                        above[q] = mid[q];
                        sumBelowHi[q] = sumBelow[q];
                    }
                }
            }
            // The work's cut goes on whichever side of the last particles it crossed leaves the
            // work nearer the target (a lattice column goes whole to one side); then within the
            // memory bound: at least `above` of query 1, at most `below` of query 2 (where a
            // column is wider than the bound allows, the nearest of the two).
            cuts_[level].resize(nCuts);
            for (std::size_t j = 0; j < nCuts; ++j) {
                const std::size_t q = 3 * j;
                const double work = std::abs(static_cast<double>(sumBelowLo[q]) - target[q]) <=
                                            std::abs(static_cast<double>(sumBelowHi[q]) - target[q])
                                        ? below[q]
                                        : above[q];
                const double least = above[q + 1], most = below[q + 2];
                cuts_[level][j] = std::clamp(work, std::min(least, most), std::max(least, most));
            }
            // Each cut midway between the particles either side of it (one reduction), not an
            // ulp above a lattice row: the same split of the particles, which then keeps its
            // rows through the small motions of the next steps.
            std::vector<double> nearestBelow(nCuts, infinity), nearestAbove(nCuts, infinity);
            forEachPoint([&](std::size_t n, const PointBlock& b, std::size_t i) {
                const double x = b.at(axis, i);
                const std::size_t first = static_cast<std::size_t>(g(n)) * (parts - 1);
                for (std::size_t j = first; j < first + (parts - 1); ++j)
                    if (x < cuts_[level][j])
                        nearestBelow[j] = std::min(nearestBelow[j], -x);
                    else
                        nearestAbove[j] = std::min(nearestAbove[j], x);
            });
            comm.min(nearestBelow);
            comm.min(nearestAbove);
            for (std::size_t j = 0; j < nCuts; ++j) {
                const double lower = -nearestBelow[j], upper = nearestAbove[j];
                if (const double mid = 0.5 * (lower + upper); lower < mid && mid <= upper)
                    cuts_[level][j] = mid; // (else two doubles apart: as it was)
            }
        }
        forEachPoint([&](std::size_t n, const PointBlock& b, std::size_t i) {
            group[n] = group[n] * parts + partAt(level, group[n], b.at(axis, i));
        });
        groups *= parts;
    }
}

int Decomposition::subdomainOf(const Vec3& x) const {
    const std::array<int, 3>& n = config_.n;
    const std::array<int, 3> stride = {1, n[0], n[0] * n[1]}; // id = ix + nx (iy + ny iz)
    int id = 0, group = 0;
    for (int level = 0; level < 3; ++level) {
        const int axis = axes()[level];
        const int p = partAt(level, group, x[axis]);
        id += p * stride[axis];
        group = group * n[axis] + p;
    }
    return id;
}

Box Decomposition::box(int r) const {
    const std::array<int, 3>& n = config_.n;
    const std::array<int, 3> index = {r % n[0], (r / n[0]) % n[1], r / (n[0] * n[1])};
    Box b{Vec3::Constant(-infinity), Vec3::Constant(infinity)};
    int group = 0;
    for (int level = 0; level < 3; ++level) {
        const int axis = axes()[level], parts = n[axis], p = index[axis];
        const auto first = cuts_[level].begin() + (nested() ? group : 0) * (parts - 1);
        if (p > 0) b.lo[axis] = first[p - 1];
        if (p < parts - 1) b.hi[axis] = first[p];
        group = group * parts + p;
    }
    return b;
}

PointBlock pointBlock(const ParticleSet& s) {
    return {{s.x.data(), s.y.data(), s.z.data()},
            1,
            s.owned(),
            s.isWall() ? wallWorkUnits : fluidWorkUnits};
}

PointBlock pointBlock(const Vec3* first, std::size_t n, std::int64_t work) {
    // Eigen's Vector3d is three packed doubles: the coordinates of an array of them, stride 3.
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    const double* x = n > 0 ? first->data() : nullptr;
    return {{x, x ? x + 1 : nullptr, x ? x + 2 : nullptr}, 3, n, work};
}

Decomposition decomposeParticles(const DecompositionConfig& config,
                                 const std::vector<ParticleSet>& sets, const Communicator& comm) {
    std::vector<PointBlock> blocks;
    for (const ParticleSet& s : sets) blocks.push_back(pointBlock(s));
    return Decomposition(config, blocks, comm);
}

std::vector<int> decompose(const std::vector<Vec3>& points, const std::vector<double>& weight,
                           const DecompositionConfig& config) {
    std::vector<std::int64_t> work(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        work[i] = std::llround(weight[i] / wallParticleWork);
    PointBlock all = pointBlock(points.data(), points.size(), 1);
    all.works = work.data();
    const Decomposition d(config, std::span<const PointBlock>(&all, 1));
    std::vector<int> id(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) id[i] = d.subdomainOf(points[i]);
    return id;
}

std::vector<int> decompose(const std::vector<Vec3>& points, const DecompositionConfig& config) {
    return decompose(points, std::vector<double>(points.size(), 1.0), config);
}

} // namespace sph
