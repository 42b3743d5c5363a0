#pragma once
// What one particle set sees of another in the pair loops: the target's particles, binned on
// the grid every set shares (the pair sweeps' clusters, neighbors/ClusterPairs.hpp), the
// neighbour lists into it (particle shifting's loops), and the mass and velocity it shows in
// the momentum equation.

#include "neighbors/CellList.hpp"
#include "neighbors/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

namespace sph {

struct Interaction {
    const ParticleSet& target;
    Neighbourhood neighbours;
    /// The target's mass in the momentum and continuity equations: its own for fluid, the
    /// ghost's rho_w V_w for a wall (Adami 2012).
    const double* m;
    /// The target's velocity in the viscous term: its own for fluid, the mirrored ghost velocity
    /// for a no-slip wall (Adami 2012, eq. 23).
    const double *ux, *uy, *uz;
    /// False for a slip wall, which is left out of the viscous term.
    bool viscous;
    /// The target binned, on the query's grid.
    const CellList* cells;
};

} // namespace sph
