#pragma once
// The generalized wall boundary of Adami, Hu & Adams (2012), J. Comput. Phys. 231:7057-7075.
// Wall particles are fixed (or moving) layers as deep as the kernel's support. Each evaluation,
// after the fluid's pressure is known, every wall particle w takes from its fluid neighbours f:
//   p_w   = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf    (eq. 27)
//           and at least 0: a wall pushes and never pulls, even where the fluid may
//           (clampNegativePressure off) hold tension
//   rho_w = rho(p_w), the inverted equation of state                              (eq. 28)
//   m_w   = rho_w V_w, the ghost's mass, with the wall particle's volume V_w fixed
//   u_w   = 2 v_w - sum_f v_f W_wf / sum_f W_wf, the no-slip ghost velocity       (eqs. 22-23)
// with r_wf = x_w - x_f, v_w and a_w the wall's own velocity and acceleration. A wall particle
// without fluid neighbours has p_w = 0. The wall then enters the fluid's density sum and
// momentum equation like fluid. Its volume m_w / rho_w stays V_w, the one of its uncompressed
// lattice (mass = rho0 V_w at rest), as Adami et al.'s does: were m_w fixed instead, a wall
// under pressure p would fill a share p / (rho0 c0^2) less of a fluid particle's support than
// the fluid it mirrors and pull the fluid toward it (measured: 0.08 g at the foot of a 0.3 m
// column at c0 = 25 m/s). The density sum, which comes before p_w, counts the wall at rest.

#include "kernels/Kernels.hpp"
#include "neighbors/ClusterPairs.hpp"
#include "physics/EquationOfState.hpp"
#include "physics/Interaction.hpp"

#include <vector>

namespace sph {

/// How a wall acts on the fluid's velocity: noSlip (mirrored ghost velocity) or slip (left out
/// of the viscous term). The names are OpenFOAM's.
enum class WallCondition { noSlip, slip };

/// Extrapolate pressure, density and ghost velocity onto every particle of a wall set from the
/// fluid sets in `fluids` (interactions from the wall into each fluid set).
/// `cells`: the wall binned on the grid its fluids' cells share; `clusters` and `fluidCells`,
/// the search's buffers, kept from step to step.
void extrapolateWallState(ParticleSet& wall, const CellList& cells,
                          const std::vector<Interaction>& fluids, const Kernel& kernel,
                          const EquationOfState& eos, const Vec3& g, ClusterPairs& clusters,
                          std::vector<const CellList*>& fluidCells);

} // namespace sph
