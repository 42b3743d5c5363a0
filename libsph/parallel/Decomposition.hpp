#pragma once
// Domain decomposition, as OpenFOAM's decomposePar splits a mesh: the subdomain (MPI rank) of
// every point, from system/decomposeParDict.yaml. The subdomains are boxes between cut planes,
// so a particle's owner is found from its position alone (after it moves, a restart, a
// repartition), and the particles within the support radius of a box are the halo its rank
// needs. Geometric methods:
//  - simple: each axis cut separately into n[axis] slabs of equal work; the subdomain is
//    (ix, iy, iz), ix + nx (iy + ny iz);
//  - hierarchical: the same cuts nested in `order` (xyz: into nx slabs by x, each slab into ny
//    by y, each of those into nz by z), so that every subdomain does the same work, whatever the
//    particles' distribution (a dam break collapsed to one side).
// Work is counted in whole units, the same sum on every process: a fluid particle does 12, a
// wall particle 1 (wallParticleWork). The cuts are weighted quantiles found by bisection, each
// step one reduction over every process's particles, so a running parallel job repartitions
// (dynamic load balancing) without gathering its particles anywhere.
// Memory follows the particles, not the work (every particle holds the same fields): a cut at
// the work's quantile is moved, where it must be, so that no part holds more than
// 1 + maxMemoryImbalance times its share of the particles (each level of nested cuts its
// share of that bound), and the work is balanced within what that allows.

#include "core/Vector.hpp"
#include "parallel/Communicator.hpp"
#include "particles/ParticleSet.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sph {

struct DecompositionConfig {
    enum class Method { simple, hierarchical };
    int numberOfSubdomains = 1;
    Method method = Method::simple;
    std::array<int, 3> n{1, 1, 1};     ///< cuts along x, y, z; their product is numberOfSubdomains
    std::array<int, 3> order{0, 1, 2}; ///< hierarchical: the axes in the order they are cut
    /// Dynamic load balancing: repartition when the largest subdomain's work exceeds the mean
    /// by more than this fraction (OpenFOAM's loadBalancer maxImbalance); 0 turns it off.
    double maxImbalance = 0.1;
    /// Steps between two checks of the imbalance (OpenFOAM's redistributionInterval).
    int redistributionInterval = 16;
    /// The largest subdomain's particles (its memory) over the mean, minus 1, that the cuts
    /// allow: within it they balance the work. Exact for hierarchical cuts and for simple cuts
    /// along one axis; simple cuts along several bound each axis's slabs.
    double maxMemoryImbalance = 0.1;
};

/// The names the case file may give `method`, in the order of DecompositionConfig::Method.
const std::vector<std::string>& decompositionMethodNames();

/// A wall particle's work in a step over a fluid particle's: its wall-state extrapolation and
/// its neighbour list, against the fluid's density and momentum sweeps and longer list
/// (perf on tutorials/damBreak, one thread: 1.8 % + about a fifth of the neighbour search's
/// 15 % for 2043 wall particles, 78 % + the rest for 3200 fluid ones: 1/12).
constexpr double wallParticleWork = 1.0 / 12.0;
/// The same in whole work units.
constexpr std::int64_t fluidWorkUnits = 12, wallWorkUnits = 1;

struct Box {
    Vec3 lo, hi; ///< a point x is inside when lo <= x < hi on every axis
};

/// Points to cut, read where they are: `size` points whose coordinate a is
/// coordinate[a][i * stride] (a particle set's x, y, z: stride 1; an array of Vec3: 3), each
/// doing `work` units, or works[i] where given.
struct PointBlock {
    std::array<const double*, 3> coordinate{};
    std::size_t stride = 1;
    std::size_t size = 0;
    std::int64_t work = 1;
    const std::int64_t* works = nullptr;
    double at(int axis, std::size_t i) const { return coordinate[axis][i * stride]; }
    std::int64_t workOf(std::size_t i) const { return works ? works[i] : work; }
};
/// The owned particles of a set, each doing its kind's work units.
PointBlock pointBlock(const ParticleSet& s);
/// Points [first, first + n) of an array, each doing `work` units.
PointBlock pointBlock(const Vec3* first, std::size_t n, std::int64_t work);

class Decomposition {
public:
    /// One subdomain: everything.
    Decomposition() = default;
    /// Cuts that give every subdomain an equal share of the work of the points of every process
    /// of `comm` (each passes its own; with the default communicator, every point is here),
    /// within the memory bound maxMemoryImbalance on its share of the points.
    Decomposition(const DecompositionConfig& config, std::span<const PointBlock> blocks,
                  const Communicator& comm = {});

    int size() const { return config_.numberOfSubdomains; }
    /// The subdomain a point lies in.
    int subdomainOf(const Vec3& x) const;
    /// Subdomain r's box; the outer faces are at infinity, so the boxes fill all space.
    Box box(int r) const;
    const DecompositionConfig& config() const { return config_; }

private:
    /// The axes in the order they are cut, and whether each level's cuts are the same for every
    /// group of the levels before (simple) or each group's own (hierarchical).
    std::array<int, 3> axes() const;
    bool nested() const { return config_.method == DecompositionConfig::Method::hierarchical; }
    /// The group (of the levels before `level`) a point lies in, and its part at that level.
    int partAt(int level, int group, double coordinate) const;

    DecompositionConfig config_;
    std::array<std::vector<double>, 3> cuts_; // [level][group * (parts - 1) + k]
};

/// The cuts of `config` balancing the work of the owned particles of `sets` on every process of
/// `comm` (a fluid particle fluidWorkUnits, a wall particle wallWorkUnits).
Decomposition decomposeParticles(const DecompositionConfig& config,
                                 const std::vector<ParticleSet>& sets,
                                 const Communicator& comm = {});

/// The subdomain of each point, each subdomain holding an equal share of `weight` (a particle's
/// share of a step's work, in multiples of wallParticleWork), or of the count.
std::vector<int> decompose(const std::vector<Vec3>& points, const std::vector<double>& weight,
                           const DecompositionConfig& config);
std::vector<int> decompose(const std::vector<Vec3>& points, const DecompositionConfig& config);

} // namespace sph
