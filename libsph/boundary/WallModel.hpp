#pragma once
// A wall model as the step uses it (system/sphSchemes.yaml's `wallModel`): built once by name
// from what it may derive its constants from, it gives every wall particle the state the fluid
// sees of it (pressure, density, ghost mass and velocity) from the fluid around it, after the
// fluid's pressure is known and before the accelerations. A new model is a class in a file of
// its own beside AdamiWall.cpp, and a line in makeWallModel (WallModel.cpp).

#include "kernels/Kernels.hpp"
#include "physics/EquationOfState.hpp"
#include "physics/Interaction.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace sph {

/// What a wall model may derive its constants from.
struct WallModelContext { // copied from by the models: they keep no reference
    const Kernel& kernel;
    const EquationOfState& eos;
    Vec3 g;
};

class WallModel {
public:
    virtual ~WallModel() = default;
    /// The state of `wall`'s owned particles from the fluids it sees (`fluids`: one Interaction
    /// a fluid set); `cells`: the wall binned on the grid the fluids' cells share.
    virtual void extrapolate(ParticleSet& wall, const CellList& cells,
                             const std::vector<Interaction>& fluids) = 0;
    /// The fields extrapolate writes: the step refreshes the wall ghosts' copies of these.
    virtual std::span<const ParticleField> writes() const = 0;
};

/// The model `name` names; an unknown name lists the valid ones (UnknownModelError).
std::unique_ptr<WallModel> makeWallModel(const std::string& name, const WallModelContext& context);
/// The model names, sorted.
std::vector<std::string> wallModelNames();

/// The models (AdamiWall.cpp).
std::unique_ptr<WallModel> makeAdamiWall(const WallModelContext& context);

} // namespace sph
