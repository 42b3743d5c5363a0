#pragma once
// Neighbour lists: for every particle of a query set, the particles of each target set within
// the support radius, found once per evaluation by scanning the targets' cell lists and then
// reused by the pair loops written over them: particle shifting's (the density, wall and force
// sweeps use cluster pairs instead, ClusterPairs.hpp, and keep no lists).
//
// The particles of one cell share their candidates (the particles of the cells around it, in
// every target set: they share the grid), gathered once and scanned for each of them, in
// single precision relative to the cell's corner.
// The lists are kept in blocks of consecutive query particles, each block in storage of its
// own that grows to fit and is reused from one search to the next, so the time loop does not
// allocate once the lists have reached their size, and blocks are filled in parallel without
// a second counting pass. A particle's list is in the fixed order of the cell list (stencil
// rows, cells, ids), whatever the number of threads and wherever the particles sit in memory.

#include "neighbors/CellList.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace sph {

class NeighbourLists {
public:
    /// For each particle of `query`, the particles of each target (binned on one grid at
    /// their current positions) within `radius`.
    void build(const ParticleSet& query, const std::vector<const CellList*>& targets,
               double radius);

    std::size_t nTargets() const { return lists_.size(); }
    std::size_t size() const { return n_; }
    /// The neighbours of query particle i in target t: [begin(t, i), end(t, i)).
    const std::uint32_t* begin(std::size_t t, std::size_t i) const {
        const List& l = lists_[t];
        return l.blocks[i >> blockShift].data() + ((i & blockMask) ? l.end[i - 1] : 0u);
    }
    const std::uint32_t* end(std::size_t t, std::size_t i) const {
        const List& l = lists_[t];
        return l.blocks[i >> blockShift].data() + l.end[i];
    }
    /// The number of (query, target) pairs in the lists of target t.
    std::size_t pairs(std::size_t t) const;

    static constexpr unsigned blockShift = 8; // 256 query particles a block
    static constexpr std::size_t blockMask = (std::size_t{1} << blockShift) - 1;

private:
    struct List {
        std::vector<std::vector<std::uint32_t>> blocks;
        std::vector<std::uint32_t> end; // per query particle: the end of its list in its block
    };
    std::vector<List> lists_;
    std::size_t n_ = 0;
    /// One cell's candidates in every target (per thread; reused, so it stops allocating once
    /// it has reached the largest cell's size). A cache line of its own: the threads' buffers
    /// are side by side, and their vectors' ends change with every candidate.
    struct alignas(64) Candidates {
        std::array<double, 3> corner{}; // the cell's lower corner: fx, fy, fz relative to it
        std::vector<double> x, y, z;
        std::vector<float> fx, fy, fz;
        std::vector<std::uint32_t> index;
        std::vector<std::size_t> targetBegin; // per target, then the end
        void gather(const std::vector<const CellList*>& targets, const CellGrid& grid,
                    const std::array<std::int64_t, 3>& cell, std::int64_t reach);
    };
    std::vector<Candidates> scratch_;
};

/// One query particle's neighbours in one target set, for a pair loop written out in full
/// (so that it can be vectorised): j[0 .. n) index the target, d(k) = x_i - x_j[k].
struct NeighbourRange {
    const std::uint32_t* j;
    std::size_t n;
    double xi, yi, zi;
    const double *tx, *ty, *tz;

    double dx(std::uint32_t jj) const { return xi - tx[jj]; }
    double dy(std::uint32_t jj) const { return yi - ty[jj]; }
    double dz(std::uint32_t jj) const { return zi - tz[jj]; }
};

/// What a pair loop sees of one query set's neighbours in one target set: the lists and both
/// sets' positions. Cheap to make; make it again after a search.
struct Neighbourhood {
    Neighbourhood(const ParticleSet& query, const ParticleSet& target, const NeighbourLists& lists,
                  std::size_t targetIndex)
        : qx(query.x.data()), qy(query.y.data()), qz(query.z.data()), tx(target.x.data()),
          ty(target.y.data()), tz(target.z.data()), lists(&lists), t(targetIndex) {}

    /// The neighbours of query particle i: every target particle with r = |x_i - x_j| below
    /// the support radius, in the list's fixed order.
    NeighbourRange of(std::size_t i) const {
        const std::uint32_t* b = lists->begin(t, i);
        return {b, static_cast<std::size_t>(lists->end(t, i) - b), qx[i], qy[i], qz[i], tx, ty, tz};
    }

    /// Call fn(j, dx, dy, dz, r) for every neighbour j of query particle i, in the list's fixed
    /// order (so sums are the same whatever the number of threads); d = x_i - x_j.
    template <class Fn> void forEach(std::size_t i, Fn&& fn) const {
        const NeighbourRange nb = of(i);
        for (std::size_t k = 0; k < nb.n; ++k) {
            const std::uint32_t j = nb.j[k];
            const double dx = nb.dx(j), dy = nb.dy(j), dz = nb.dz(j);
            fn(j, dx, dy, dz, std::sqrt(dx * dx + dy * dy + dz * dz));
        }
    }

    const double *qx, *qy, *qz, *tx, *ty, *tz;
    const NeighbourLists* lists;
    std::size_t t;
};

} // namespace sph
