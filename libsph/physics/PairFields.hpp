#pragma once
// Single-precision copies of what a pair sweep reads of its target sets, made once per sweep
// (one pass over the targets' particles), and the sweeps' cluster search
// (neighbors/ClusterPairs.hpp), which gives the positions.
//
// What keeps single precision from costing accuracy:
// - positions are relative to the query particle's cell corner (ClusterPairs), so x_ij keeps
//   about 1e-7 of the support radius wherever the particles are (a float of x itself keeps
//   1e-7 of the distance from the origin: 1e-3 of a spacing 10^4 spacings away);
// - densities are stored as rho - rho0, so that the density differences of the diffusion term
//   keep their digits (rho itself would lose four of them);
// - each particle's sums come back to double, and everything the time integration holds
//   (positions, velocities, densities) stays double.

#include "neighbors/ClusterPairs.hpp"
#include "physics/Interaction.hpp"

#include <vector>

namespace sph {

/// The most fields a sweep copies of a target (the fused continuity and acceleration sweep's).
constexpr int maxPairFields = 12;

/// What one target set shows a pair sweep, in float: up to maxPairFields fields of the sweep's
/// own, in the set's order.
struct PairFields {
    std::vector<float> f[maxPairFields];
};

/// The sweeps' working storage, kept from sweep to sweep (the time loop does not allocate once
/// it has grown to fit): the copies, one PairFields per target of a query set, the targets'
/// cell lists, and the cluster search's buffers.
class PairScratch {
public:
    /// Room for the copies of `with`'s targets, and their cells.
    std::vector<PairFields>& forTargets(const std::vector<Interaction>& with) {
        if (targets_.size() < with.size()) targets_.resize(with.size());
        cells_.clear();
        for (const Interaction& t : with) cells_.push_back(t.cells);
        return targets_;
    }
    std::vector<PairFields>& targets() { return targets_; }
    /// The cells of the targets of the last forTargets.
    const std::vector<const CellList*>& targetCells() const { return cells_; }
    ClusterPairs& clusters() { return clusters_; }

private:
    std::vector<PairFields> targets_;
    std::vector<const CellList*> cells_;
    ClusterPairs clusters_;
};

/// Copy the fields that `field(k, j, values)` gives for target k's particle j into the f[a]
/// whose bit a is set in `fields`. Run inside a parallel region (an `omp for` over each
/// target's particles, then a barrier).
template <class Field>
void copyPairFields(const std::vector<Interaction>& with, PairScratch& scratch,
                    std::uint32_t fields, Field&& field) {
    std::vector<PairFields>& copies = scratch.targets();
    int which[maxPairFields], n = 0; // the arrays of `fields`
    for (int a = 0; a < maxPairFields; ++a)
        if (fields >> a & 1u) which[n++] = a;
    for (std::size_t k = 0; k < with.size(); ++k) {
        PairFields& c = copies[k];
        const std::size_t size = with[k].target.size();
#pragma omp single
        for (int b = 0; b < n; ++b) c.f[which[b]].resize(size);
        float* to[maxPairFields];
        for (int b = 0; b < n; ++b) to[b] = c.f[which[b]].data();
        float values[maxPairFields] = {};
#pragma omp for schedule(static)
        for (std::size_t j = 0; j < size; ++j) {
            field(k, j, values);
            for (int b = 0; b < n; ++b) to[b][j] = values[which[b]];
        }
    }
}

} // namespace sph
