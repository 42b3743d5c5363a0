// continuity: d rho_i/dt = sum_j m_j v_ij . grad_i W_ij + D_i (the density diffusion of
// DensityModel.hpp), with the opening kick's velocities; the drift integrates it. The
// density itself comes from the time integration, so nothing is done at the positions.

#include "physics/FluidEquations.hpp"
#include "physics/density/DensityScheme.hpp"

namespace sph {

namespace {
class Continuity final : public DensityScheme {
public:
    Continuity(const DensityConfig& config, const DensitySchemeContext& context)
        : kernel_(context.kernel),
          coefficients_(config, context.eos, context.smoothingLength, context.g) {}
    bool hasRate() const override { return true; }
    void rate(ParticleSet& fluid, const CellList& cells, const std::vector<Interaction>& with,
              PairScratch& scratch) const override {
        continuityRate(fluid, cells, with, kernel_, coefficients_, scratch);
    }

private:
    Kernel kernel_;                       // a copy: the model outlives nothing it refers to
    ContinuityCoefficients coefficients_; // derived once: 2 delta h_s c0, rho0 g / c0^2, ...
};
} // namespace

std::unique_ptr<DensityScheme> makeContinuity(const DensityConfig& config,
                                              const DensitySchemeContext& context) {
    return std::make_unique<Continuity>(config, context);
}

} // namespace sph
