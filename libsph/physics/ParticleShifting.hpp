#pragma once
// Particle shifting (system/sphSchemes.yaml `shifting`): each step moves the fluid particles a
// little down the gradient of their concentration, so that they stay evenly spaced where the
// flow would stretch or bunch them (Lind et al. 2012; the free-surface treatment of Sun et al.
// 2017's delta+-SPH). The shift is a velocity added to the drift, x += dt (v + v_shift):
//   v_shift_i = -A h_s |v|max grad C_i,
//   grad C_i  = sum_j V_j (1 + R (W_ij / W(dp))^n) grad_i W_ij      over the fluid and the walls
// with V_j = m_j / rho_j, R = 0.2 and n = 4 (Lind's term against pairing). A free surface has no
// particles beyond it, so grad C there points into the fluid and would push particles out
// through the surface: the particles of the surface and those within a support of it shift only
// along the surface, v_shift -= (v_shift . n) n with n = grad C / |grad C|, and a particle alone
// in a splash does not shift. A particle is at the surface when the divergence of the position,
//   div r_i = -sum_j V_j x_ij . grad_i W_ij     (d inside the fluid, about d/2 at its surface)
// is below freeSurfaceThreshold (DualSPHysics' 1.5 in 2D, 2.75 in 3D), and alone below d/2. The
// shift is at most half the fastest particle's speed, so the time-step bound on |v|max holds.
// The fields are not corrected for the shift (as in DualSPHysics): it is small, a fraction of dp
// over the time a particle takes to cross dp.

#include "kernels/Kernels.hpp"
#include "parallel/Halo.hpp"
#include "physics/Interaction.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

struct ShiftingConfig {
    std::string model = "none";        ///< none | fickian
    double coefficient = 2.0;          ///< A (DualSPHysics' ShiftCoef, with the sign of a gain)
    double freeSurfaceThreshold = 0.0; ///< div r below it: free surface; 0: 1.5 (2D), 2.75 (3D)

    double thresholdFor(int dim) const {
        return freeSurfaceThreshold > 0.0 ? freeSurfaceThreshold : dim == 2 ? 1.5 : 2.75;
    }
};

/// system/sphSchemes.yaml's `shifting` block: `model`, and with fickian its coefficient and
/// freeSurfaceThreshold; anything else is an error naming the file and line.
ShiftingConfig readShifting(Dictionary& shifting);

/// What a shifting model may derive its constants from.
struct ShiftingContext { // copied from: the models keep no reference
    const Kernel& kernel;
    double spacing;         ///< dp
    double smoothingLength; ///< h_s
    int dim;
};

/// A shifting model as the step uses it, built once from its configuration: `none` (this
/// class: no shift, and no neighbour lists), `fickian` (ParticleShifting.cpp).
class Shifting {
public:
    virtual ~Shifting() = default;
    /// Whether it reads the fluid's neighbour lists (built by the search for it).
    virtual bool needsNeighbourLists() const { return false; }
    /// The shifting velocity (sx, sy, sz) of every owned fluid particle at the current
    /// positions; `with[q]`: what set q sees; `halo` refreshes the ghosts' copies of what the
    /// model finds before it reads its neighbours' (parallel runs); `vMax()`, the fastest
    /// fluid particle's speed over every process.
    virtual void velocities(std::vector<ParticleSet>& /*sets*/,
                            const std::vector<std::vector<Interaction>>& /*with*/, Halo& /*halo*/,
                            const std::function<double()>& /*vMax*/) {}
};

/// The model `config.model` names, built for this run.
std::unique_ptr<Shifting> makeShifting(const ShiftingConfig& config,
                                       const ShiftingContext& context);

/// div r_i into `divR`, and grad C_i (with Lind's term) into the set's shifting velocity
/// sx, sy, sz, summed over every target set (fluid and walls).
void concentrationGradient(ParticleSet& fluid, const std::vector<Interaction>& with,
                           const Kernel& kernel, double spacing, std::vector<double>& divR);

/// Turn grad C_i (in sx, sy, sz) into the shifting velocity, with the free-surface treatment:
/// `targetDivR[k]` is div r of the k-th target of `with` (nullptr for a wall, which has no
/// surface), `vMax` the fastest fluid particle's speed, `h` the smoothing length h_s.
void shiftingVelocity(ParticleSet& fluid, const std::vector<Interaction>& with,
                      const std::vector<double>& divR, const std::vector<const double*>& targetDivR,
                      const ShiftingConfig& shifting, int dim, double h, double vMax);

} // namespace sph
