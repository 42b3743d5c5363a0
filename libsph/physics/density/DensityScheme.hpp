#pragma once
// A density model as the step uses it (system/sphSchemes.yaml's `density`, read by
// physics/DensityModel.hpp): built once from its configuration, holding what it derives from
// it, and taking part in the stage of the step where its density is found:
//   atPositions  after each neighbour search, before the equation of state (summation: the
//                density from the positions);
//   rate         after the opening kick, for the drift to integrate (continuity: d rho/dt
//                with the kicked velocities).
// Simulation::step calls both stages for every model; a model does nothing in the stage it has
// no part in. A new model is a class in a file of its own beside these, and a line in
// makeDensityScheme (DensityScheme.cpp).

#include "kernels/Kernels.hpp"
#include "physics/DensityModel.hpp"
#include "physics/EquationOfState.hpp"
#include "physics/Interaction.hpp"
#include "physics/PairFields.hpp"

#include <memory>
#include <vector>

namespace sph {

/// What a density model may derive its constants from.
struct DensitySchemeContext { // copied from by the models: they keep no reference
    const Kernel& kernel;
    const EquationOfState& eos;
    double smoothingLength; ///< h_s, half the support radius
    Vec3 g;
};

class DensityScheme {
public:
    virtual ~DensityScheme() = default;
    /// The density of `fluid` at its current positions, if this model finds it there.
    /// `cells`: the fluid binned on the grid of its targets' cells.
    virtual void atPositions(ParticleSet& /*fluid*/, const CellList& /*cells*/,
                             const std::vector<Interaction>& /*with*/,
                             PairScratch& /*scratch*/) const {}
    /// Whether this model has a rate: then rate() writes drho, with the current velocities.
    virtual bool hasRate() const { return false; }
    virtual void rate(ParticleSet& /*fluid*/, const CellList& /*cells*/,
                      const std::vector<Interaction>& /*with*/, PairScratch& /*scratch*/) const {}
};

/// The model `config.model` names, built for this run.
std::unique_ptr<DensityScheme> makeDensityScheme(const DensityConfig& config,
                                                 const DensitySchemeContext& context);

/// The two models (Summation.cpp, Continuity.cpp).
std::unique_ptr<DensityScheme> makeSummation(const DensityConfig&, const DensitySchemeContext&);
std::unique_ptr<DensityScheme> makeContinuity(const DensityConfig&, const DensitySchemeContext&);

} // namespace sph
