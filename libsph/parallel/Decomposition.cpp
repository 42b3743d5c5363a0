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

Decomposition::Decomposition(const DecompositionConfig& config, std::span<const Vec3> points,
                             std::span<const std::int64_t> work, const Communicator& comm)
    : config_(config) {
    // Level by level: each point's group (its parts at the levels before), then the cuts of
    // every group at this level, all bisected together, one reduction a step.
    std::vector<int> group(points.size(), 0);
    int groups = 1;
    for (int level = 0; level < 3; ++level) {
        const int axis = axes()[level], parts = config_.n[axis];
        const int cutGroups = nested() ? groups : 1;
        const auto g = [&](std::size_t i) { return nested() ? group[i] : 0; };
        if (parts > 1) {
            const std::size_t nCuts = static_cast<std::size_t>(cutGroups) * (parts - 1);
            // Each group's extent and work.
            std::vector<double> lo(cutGroups, infinity), hi(cutGroups, infinity);
            std::vector<std::int64_t> total(cutGroups, 0);
            for (std::size_t i = 0; i < points.size(); ++i) {
                lo[g(i)] = std::min(lo[g(i)], points[i][axis]);
                hi[g(i)] = std::min(hi[g(i)], -points[i][axis]);
                total[g(i)] += work[i];
            }
            comm.min(lo);
            comm.min(hi);
            comm.sum(total);
            std::vector<double> below(nCuts), above(nCuts), target(nCuts), mid(nCuts);
            std::vector<std::int64_t> workBelow(nCuts), workBelowLo(nCuts, 0), workBelowHi(nCuts);
            for (int c = 0; c < cutGroups; ++c)
                for (int k = 0; k < parts - 1; ++k) {
                    const std::size_t j = static_cast<std::size_t>(c) * (parts - 1) + k;
                    const bool empty = !(lo[c] <= -hi[c]);
                    below[j] = empty ? 0.0 : lo[c];
                    above[j] = empty ? 0.0 : std::nextafter(-hi[c], infinity);
                    target[j] = static_cast<double>(total[c]) * (k + 1) / parts;
                    workBelowHi[j] = total[c];
                }
            // Invariant: the work below `below` is short of the target, below `above` not.
            for (int step = 0; step < bisectionSteps; ++step) {
                for (std::size_t j = 0; j < nCuts; ++j) mid[j] = 0.5 * (below[j] + above[j]);
                std::fill(workBelow.begin(), workBelow.end(), 0);
                for (std::size_t i = 0; i < points.size(); ++i) {
                    const std::size_t first = static_cast<std::size_t>(g(i)) * (parts - 1);
                    for (int k = 0; k < parts - 1; ++k)
                        if (points[i][axis] < mid[first + k]) workBelow[first + k] += work[i];
                }
                comm.sum(workBelow);
                for (std::size_t j = 0; j < nCuts; ++j) {
                    if (static_cast<double>(workBelow[j]) < target[j]) {
                        below[j] = mid[j];
                        workBelowLo[j] = workBelow[j];
                    } else {
                        above[j] = mid[j];
                        workBelowHi[j] = workBelow[j];
                    }
                }
            }
            // The cut goes on whichever side of the last particles it crossed leaves the work
            // nearer the target (a lattice column goes whole to one side).
            cuts_[level].resize(nCuts);
            for (std::size_t j = 0; j < nCuts; ++j)
                cuts_[level][j] = std::abs(static_cast<double>(workBelowLo[j]) - target[j]) <=
                                          std::abs(static_cast<double>(workBelowHi[j]) - target[j])
                                      ? below[j]
                                      : above[j];
        }
        for (std::size_t i = 0; i < points.size(); ++i)
            group[i] = group[i] * parts + partAt(level, group[i], points[i][axis]);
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

Decomposition decomposeParticles(const DecompositionConfig& config,
                                 const std::vector<ParticleSet>& sets, const Communicator& comm) {
    std::vector<Vec3> points;
    std::vector<std::int64_t> work;
    for (const ParticleSet& s : sets)
        for (std::size_t i = 0; i < s.owned(); ++i) {
            points.push_back(s.position(i));
            work.push_back(s.isWall() ? wallWorkUnits : fluidWorkUnits);
        }
    return Decomposition(config, points, work, comm);
}

std::vector<int> decompose(const std::vector<Vec3>& points, const std::vector<double>& weight,
                           const DecompositionConfig& config) {
    std::vector<std::int64_t> work(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        work[i] = std::llround(weight[i] / wallParticleWork);
    const Decomposition d(config, points, work);
    std::vector<int> id(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) id[i] = d.subdomainOf(points[i]);
    return id;
}

std::vector<int> decompose(const std::vector<Vec3>& points, const DecompositionConfig& config) {
    return decompose(points, std::vector<double>(points.size(), 1.0), config);
}

} // namespace sph
