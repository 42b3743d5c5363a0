#pragma once
// Cluster pairs: how the pair sweeps find their neighbours, without neighbour lists.
//
// The query particles of one cell are taken sixteen at a time (a cluster, one particle a vector
// lane). The cluster's candidates are the particles of the 3^d cells around its cell, in every
// target set, kept only when they lie within the support radius of the cluster's bounding box
// (a box test on sixteen candidates at a time). A sweep then takes the candidates one by one
// and computes its pair term with all sixteen query particles at once: a candidate's fields are
// read once for sixteen pairs, where a neighbour list reads them once a pair, and nothing is
// stored between sweeps (no lists to build, nor the memory they took: about 400 bytes a fluid
// particle in 3D). About a fifth of the pairs computed are within the support radius; the rest
// give exactly zero, since every kernel vanishes beyond it (and x + 0 = x).
//
// What a particle's sum is, bit for bit: the sum in the cell list's fixed order (stencil rows,
// cells, ids) over its neighbours, each pair's term computed from single-precision positions
// relative to the query's cell corner. It depends on neither the cluster (a candidate left out
// is beyond the radius of every particle of the cluster, with a margin of 1e-5 of the radius
// that rounding cannot cross), nor the number of threads, nor where the particles sit in
// memory, nor the subdomain (a process's ghosts are every particle within the radius of its
// own, and the others add zeros).

#include "core/Lanes.hpp"
#include "neighbors/CellList.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sph {

/// Up to sixteen query particles of one cell and their candidates in each target.
struct PairCluster {
    std::uint32_t n = 0;                      ///< query particles in the cluster (1 .. 16)
    std::array<std::uint32_t, laneCount> i{}; ///< their set indices; lanes from n repeat the last
    FloatLanes x, y, z;                       ///< their positions relative to the cell's corner
    const float *cx = nullptr, *cy = nullptr, *cz = nullptr; ///< the candidates' positions, also
    const std::uint32_t* cj = nullptr;                       ///< relative to it; their set indices
    const std::uint32_t* begin = nullptr; ///< target t's candidates: [begin[t], begin[t + 1])
};

class ClusterPairs {
public:
    /// For every owned particle of the set binned in `query` (its first `owned`), in clusters:
    /// fn(cluster) with the candidates of each target in `targets` (binned on the same grid)
    /// within `radius`. Run inside a parallel region: each thread calls fn for the clusters of
    /// one contiguous range of the query's cells (share()), and all meet at the end.
    template <class Fn>
    void forEach(const CellList& query, std::size_t owned,
                 const std::vector<const CellList*>& targets, double radius, Fn&& fn);

private:
    /// One thread's buffers, reused from sweep to sweep (a cache line of its own).
    struct alignas(64) Scratch {
        std::array<double, 3> corner{};
        std::vector<float> x, y, z;   // the cell's candidates, target after target
        std::vector<std::uint32_t> j; // their set indices
        std::vector<std::uint32_t> targetBegin;
        std::vector<float> kx, ky, kz; // a cluster's candidates
        std::vector<std::uint32_t> kj;
        std::vector<std::uint32_t> kBegin;
        /// This thread's speed in the last sweeps: work a second, a running mean (0: unknown).
        double speed = 0.0;
        /// The candidates of cell c in every target, relative to its corner.
        void gather(const std::vector<const CellList*>& targets, const CellGrid& grid,
                    const std::array<std::int64_t, 3>& c, std::int64_t reach);
        /// Of them, those within `radius` of the cluster's box: into k*, and cluster's pointers.
        void keepNear(PairCluster& cluster, std::size_t nTargets, float radius);
    };
    /// Prepare one Scratch a thread (inside the parallel region, before the omp for).
    void prepare();
    /// The threads' ranges of the query's cells, rangeBegin_[t] .. rangeBegin_[t + 1], each of
    /// the work its thread does in the same time: the cells' work as measured in the last sweep
    /// over the same query on the same grid (it changes little from one step to the next), else
    /// estimated from each cell's clusters and the candidates of its row, shared in proportion
    /// to each thread's speed in the last sweeps (a virtual machine's cores need not be equally
    /// fast, nor equally free). One thread finds them, the others wait for it.
    void share(const CellList& query, const std::vector<const CellList*>& targets);
    /// The thread's speed, from the work of cells [b, e) that it did in `seconds`.
    void timed(Scratch& s, const std::uint32_t* start, std::uint32_t b, std::uint32_t e,
               double seconds) const;
    /// The clusters of cell c's owned query particles, fn for each.
    template <class Fn>
    void cell(Scratch& s, const CellList& query, std::size_t owned, std::uint32_t c,
              std::size_t nTargets, float radius, Fn& fn);

    std::vector<Scratch> scratch_;
    /// Each query's work per cell in its last sweep: pair terms and box tests, counted by the
    /// thread that had the cell.
    struct Measured {
        const CellList* query = nullptr;
        std::vector<std::uint32_t> work;
    };
    std::vector<Measured> measured_;
    std::uint32_t* work_ = nullptr; // this sweep's query's
    std::vector<std::uint64_t> cumulative_;
    std::vector<std::uint32_t> rangeBegin_;
    std::vector<double> share_; // each thread's share of the work, before normalising
};

int teamSize();    // omp_get_num_threads, kept out of the header
double wallTime(); // omp_get_wtime, kept out of the header

template <class Fn>
void ClusterPairs::forEach(const CellList& query, std::size_t owned,
                           const std::vector<const CellList*>& targets, double radius, Fn&& fn) {
    prepare();
    const CellGrid& grid = query.grid();
    const std::int64_t reach = grid.reachFor(radius);
    // A margin that rounding cannot cross: a candidate is left out only when it is beyond the
    // radius of every particle of the cluster by far more than single precision's error.
    const auto keepRadius = static_cast<float>(radius * (1.0 + 1e-5));
    // Each thread takes one contiguous range of cells, the ranges of equal estimated work
    // (share()): neighbouring cells read the same candidates, so a thread finds them in its
    // cache, and the copies a sweep made just before (PairFields.hpp, split the same way by
    // the set's order, which is the cells') are mostly its own. Chunks of a few cells dealt
    // out on demand scaled 1.66 times on two threads; ranges of equal particle counts 1.78
    // (the free surface's cells have less work); ranges of equal work about 1.9 where the two
    // cores were equally fast; these, of the work each thread does in the same time.
    const std::uint32_t* start = query.cellStart();
    share(query, targets);
#pragma omp for schedule(static)
    for (int t = 0; t < teamSize(); ++t) {
        Scratch& s = scratch_[static_cast<std::size_t>(t)];
        const double began = wallTime();
        const std::uint32_t b = rangeBegin_[static_cast<std::size_t>(t)],
                            e = rangeBegin_[static_cast<std::size_t>(t) + 1];
        for (std::uint32_t c = b; c < e; ++c) {
            if (start[c] == start[c + 1]) continue;
            const CellList::Binned& first = query.binned()[start[c]];
            s.gather(targets, grid, grid.cellOf(first.x, first.y, first.z), reach);
            cell(s, query, owned, c, targets.size(), keepRadius, fn);
        }
        timed(s, start, b, e, wallTime() - began);
    }
}

template <class Fn>
void ClusterPairs::cell(Scratch& s, const CellList& query, std::size_t owned, std::uint32_t c,
                        std::size_t nTargets, float radius, Fn& fn) {
    const CellList::Binned* b = query.binned();
    const std::uint32_t* start = query.cellStart();
    PairCluster cluster;
    // The cell's work: the box tests (a sixteenth of a pair term each) and the pair terms.
    std::uint32_t work = s.targetBegin[nTargets] / laneCount;
    auto flush = [&] {
        if (cluster.n == 0) return;
        for (std::uint32_t l = cluster.n; l < laneCount; ++l) {
            cluster.i[l] = cluster.i[cluster.n - 1];
            cluster.x.set(static_cast<int>(l), cluster.x[static_cast<int>(cluster.n - 1)]);
            cluster.y.set(static_cast<int>(l), cluster.y[static_cast<int>(cluster.n - 1)]);
            cluster.z.set(static_cast<int>(l), cluster.z[static_cast<int>(cluster.n - 1)]);
        }
        s.keepNear(cluster, nTargets, radius);
        fn(static_cast<const PairCluster&>(cluster));
        work += cluster.begin[nTargets] + laneCount;
        cluster.n = 0;
    };
    for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
        if (b[k].index >= owned) continue; // a ghost: its owner sums it
        const auto l = static_cast<int>(cluster.n++);
        cluster.i[static_cast<std::size_t>(l)] = b[k].index;
        cluster.x.set(l, static_cast<float>(b[k].x - s.corner[0]));
        cluster.y.set(l, static_cast<float>(b[k].y - s.corner[1]));
        cluster.z.set(l, static_cast<float>(b[k].z - s.corner[2]));
        if (cluster.n == laneCount) flush();
    }
    flush();
    work_[c] = work;
}

} // namespace sph
