#pragma once
// How the fluid's density is found (system/sphSchemes.yaml `density`), one model a file beside
// this one, each registered by one line in DensityModels.cpp:
//   summation   (seed eq. 2.3):  rho_i = sum_j m_j W_ij, from the positions at every evaluation
//   continuity:                  d rho_i/dt = sum_j m_j v_ij . grad_i W_ij + D_i, integrated in
//                                time with the velocities
// with the density diffusion D_i of delta-SPH (none, Molteni & Colagrossi 2009, or Fourtakas et
// al. 2019, which leaves the hydrostatic density gradient alone):
//   D_i = 2 delta h_s c0 sum_j psi_ij (x_ij . grad_i W_ij) / (|x_ij|^2 + 0.01 h_s^2) m_j / rho_j
//   psi_ij = rho_i - rho_j                            (molteni)
//   psi_ij = rho_i - rho_j - rho0 g . x_ij / c0^2     (fourtakas: less the hydrostatic part)
// over the fluid neighbours (a wall's density is extrapolated, not a state).
//
// A model takes part in the step in the stage where its density is found:
//   atPositions  after each neighbour search, before the equation of state (summation: the
//                density from the positions);
//   rate         after the opening kick, for the drift to integrate (continuity: d rho/dt
//                with the kicked velocities); with the verlet integrator, at the state of
//                each evaluation, in the accelerations' sweep where the model has one.
// Simulation::step calls both stages for every model; a model does nothing in the stage it has
// no part in. Each declares the fields it writes at the positions and reads of its neighbours
// for its rate: the step refreshes those of the ghosts (parallel runs), and only those.

#include "kernels/Kernels.hpp"
#include "physics/EquationOfState.hpp"
#include "physics/Interaction.hpp"
#include "physics/PairFields.hpp"
#include "physics/Viscosity.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

enum class DensityDiffusion { none, molteni, fourtakas };

/// The density block as read: the model's name and the coefficients the models read.
struct DensityConfig {
    std::string model = "summation";
    DensityDiffusion diffusion = DensityDiffusion::none;
    double delta = 0.1; ///< the diffusion coefficient (DualSPHysics' default)
};

/// What a density model may derive its constants from.
struct DensitySchemeContext { // copied from by the models: they keep no reference
    const Kernel& kernel;
    const EquationOfState& eos;
    double smoothingLength; ///< h_s, half the support radius
    Vec3 g;
};

/// A density model as the step uses it, built once from its configuration and holding what it
/// derives from it.
class DensityScheme {
public:
    virtual ~DensityScheme() = default;
    /// The density of `fluid` at its current positions, if this model finds it there.
    /// `cells`: the fluid binned on the grid of its targets' cells.
    virtual void atPositions(ParticleSet& /*fluid*/, const CellList& /*cells*/,
                             const std::vector<Interaction>& /*with*/,
                             PairScratch& /*scratch*/) const {}
    /// The fields atPositions writes.
    virtual std::span<const ParticleField> writesAtPositions() const { return {}; }
    /// Whether this model has a rate: then rate() writes drho, with the current velocities.
    virtual bool hasRate() const { return false; }
    virtual void rate(ParticleSet& /*fluid*/, const CellList& /*cells*/,
                      const std::vector<Interaction>& /*with*/, PairScratch& /*scratch*/) const {}
    /// The fields of the neighbours that rate reads and the step changed since the last
    /// evaluation (the velocities after the opening kick).
    virtual std::span<const ParticleField> readsForRate() const { return {}; }
    /// The rate and the accelerations (FluidEquations.hpp's computeAcceleration) in one sweep,
    /// at the current state, for an integrator that takes both there (verlet); false when this
    /// model has no such sweep, and the step then runs the two apart.
    virtual bool rateWithAccelerations(ParticleSet& /*fluid*/, const CellList& /*cells*/,
                                       const std::vector<Interaction>& /*with*/,
                                       const ViscosityModel& /*viscosity*/, const Vec3& /*g*/,
                                       PairScratch& /*scratch*/) const {
        return false;
    }
};

/// A model, as its own file defines it (DensityModels.cpp lists them): its name, whether its
/// density is found from the positions (summation) rather than integrated in time (the
/// equation of state's default clamp and the hydrostatic start depend on it), what it reads of
/// its block (OpenFOAM's Model::New(dict): its own keys, anything else an error), and its
/// making.
struct DensityModelType {
    std::string name;
    bool fromPositions;
    DensityConfig (*read)(Dictionary& density);
    std::unique_ptr<DensityScheme> (*make)(const DensityConfig&, const DensitySchemeContext&);
};

/// The model of this name; throws UnknownModelError (core/Registry.hpp), listing the valid
/// names, for any other.
const DensityModelType& densityModelType(const std::string& name);
/// The names of the models, sorted, space-separated.
std::string densityModelNames();

/// system/sphSchemes.yaml's `density` block: `model` (default summation), and the chosen
/// model's own keys; anything else is an error naming the file and line.
DensityConfig readDensity(Dictionary& density);

/// The model `config.model` names, built for this run.
std::unique_ptr<DensityScheme> makeDensityScheme(const DensityConfig& config,
                                                 const DensitySchemeContext& context);

} // namespace sph
