#pragma once
// The neighbour search of a run: the grid every set is binned on, each set's cell list, the
// relations declared once (which sets each set sees: its targets), and the neighbour lists of
// the queries that need them (particle shifting). The pair sweeps take their clusters from the
// cell lists (ClusterPairs.hpp); the function objects find a point's neighbours through it.
//
// The grid has cells of the support radius over every particle, with a margin, and is kept
// while it covers them, so that a set that never moves is binned once per grid. A few
// particles far from the rest (spray in a large domain) would make it huge: it then covers
// the bulk, and the outliers sit in its edge cells (exact: clamping keeps neighbours in
// adjacent cells).

#include "neighbors/CellGrid.hpp"
#include "neighbors/CellList.hpp"
#include "neighbors/ClusterPairs.hpp"
#include "neighbors/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <utility>
#include <vector>

namespace sph {

class NeighbourSearch {
public:
    /// `sees[q]`: the sets that set q sees, in the order of its sums.
    NeighbourSearch(std::vector<std::vector<std::size_t>> sees, double radius, int dim);
    NeighbourSearch() = default; // no sets
    // Moved, never copied: the targets' cell-list pointers point into its own lists.
    NeighbourSearch(NeighbourSearch&&) = default;
    NeighbourSearch& operator=(NeighbourSearch&&) = default;

    /// How much to redo: everything (a start) rebins every set, fixed ones included, and
    /// reorders those that move; moving rebins the moving sets (keeping the grid unless they
    /// left it); movingSorted also reorders them in memory by cell first.
    enum class Rebin { everything, movingSorted, moving };
    /// Bin `sets` at their positions. `fixed[s]`: set s never moves, and is binned once per
    /// grid; `reorder`: sort a set in memory by cell where rebin asks it (serial runs; in
    /// parallel the halo exchange sorts, sortOwned); `lists[q]`: build query q's neighbour
    /// lists.
    void update(std::vector<ParticleSet>& sets, Rebin rebin, const std::vector<char>& fixed,
                bool reorder, const std::vector<char>& lists);
    /// Sort set s's owned particles in memory by cell, on a grid of its own (a parallel run,
    /// before its ghosts are made); the next update bins it again.
    void sortOwned(ParticleSet& set, std::size_t s);

    const CellGrid& grid() const { return grid_; }
    const CellList& cells(std::size_t s) const { return cells_[s]; }
    /// The sets that q sees, and their cell lists, in the same order.
    const std::vector<std::size_t>& targets(std::size_t q) const { return sees_[q]; }
    const std::vector<const CellList*>& targetCells(std::size_t q) const { return targetCells_[q]; }
    const NeighbourLists& lists(std::size_t q) const { return lists_[q]; }

    /// fn(j, dx, dy, dz, r) for every particle j of set t (`target`, at the positions it was
    /// binned at) within the support radius of p, d = p - x_j.
    template <class Fn>
    void forEachNear(const ParticleSet& target, std::size_t t, const Vec3& p, Fn&& fn) const {
        cells_[t].forEachNear(target, p, radius_, static_cast<Fn&&>(fn));
    }

    /// The pairs within the support radius of the owned particles of set q (the particle
    /// itself included), over the sets it sees.
    std::size_t countPairs(const ParticleSet& query, std::size_t q) const;

private:
    /// Make the grid cover every particle (kept while it does).
    void updateGrid(const std::vector<ParticleSet>& sets, Rebin rebin,
                    const std::vector<char>& fixed);

    std::vector<std::vector<std::size_t>> sees_;
    double radius_ = 0.0;
    int dim_ = 3;
    CellGrid grid_;
    bool gridClipped_ = false;                  // the grid covers the bulk, not every particle
    std::vector<double> coordinates_;           // scratch for the bulk's quantiles
    std::vector<std::pair<Vec3, Vec3>> bounds_; // per set: its particles' box, last found
    int gridVersion_ = 0;
    std::vector<int> cellsVersion_; // per set: the grid version it is binned on
    std::vector<CellList> cells_;   // per set; not resized after construction
    std::vector<std::vector<const CellList*>> targetCells_; // [query]
    std::vector<NeighbourLists> lists_;                     // [query]
    mutable ClusterPairs counting_;                         // countPairs's buffers
};

} // namespace sph
