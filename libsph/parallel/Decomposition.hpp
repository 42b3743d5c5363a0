#pragma once
// Domain decomposition, as OpenFOAM's decomposePar splits a mesh: which subdomain (MPI rank)
// each particle belongs to, from system/decomposeParDict.yaml. Geometric methods, on the
// particles' positions:
//  - simple: along each axis separately, the particles sorted by that coordinate and cut into
//    n[axis] groups of equal count; the subdomain is (ix, iy, iz), ix + nx (iy + ny iz);
//  - hierarchical: the same cuts nested in `order` (xyz: into nx slabs by x, each slab into ny
//    by y, each of those into nz by z), so that every subdomain holds the same count, whatever
//    the particles' distribution (a dam break collapsed to one side).
// Counts may be weighted: a wall particle does a twelfth of a fluid particle's work.

#include "core/Vector.hpp"

#include <array>
#include <string>
#include <vector>

namespace sph {

struct DecompositionConfig {
    enum class Method { simple, hierarchical };
    int numberOfSubdomains = 1;
    Method method = Method::simple;
    std::array<int, 3> n{1, 1, 1};     ///< cuts along x, y, z; their product is numberOfSubdomains
    std::array<int, 3> order{0, 1, 2}; ///< hierarchical: the axes in the order they are cut
};

/// The names the case file may give `method`, in the order of DecompositionConfig::Method.
const std::vector<std::string>& decompositionMethodNames();

/// The subdomain of each point, 0 to numberOfSubdomains - 1, each cut holding equal counts.
/// Ties in a coordinate are broken by the points' order, so the result depends only on the
/// positions and their order.
std::vector<int> decompose(const std::vector<Vec3>& points, const DecompositionConfig& config);
/// The same with each cut holding equal sums of `weight` (a particle's share of a step's work).
std::vector<int> decompose(const std::vector<Vec3>& points, const std::vector<double>& weight,
                           const DecompositionConfig& config);

/// A wall particle's work in a step over a fluid particle's: its wall-state extrapolation and
/// its neighbour list, against the fluid's density and momentum sweeps and longer list
/// (perf on tutorials/damBreak, one thread: 1.8 % + about a fifth of the neighbour search's
/// 15 % for 2043 wall particles, 78 % + the rest for 3200 fluid ones: 1/12).
constexpr double wallParticleWork = 1.0 / 12.0;

} // namespace sph
