// continuity: d rho_i/dt = sum_j m_j v_ij . grad_i W_ij + D_i (the density diffusion of
// DensityModel.hpp), with the opening kick's velocities; the drift integrates it. The
// density itself comes from the time integration, so nothing is done at the positions.
// Its block: diffusion (fourtakas, molteni or none; fourtakas by default) and delta (0.1).

#include "core/Dictionary.hpp"
#include "physics/FluidEquations.hpp"
#include "physics/density/DensityModel.hpp"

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
    std::span<const ParticleField> readsForRate() const override { return reads; }
    bool rateWithAccelerations(ParticleSet& fluid, const CellList& cells,
                               const std::vector<Interaction>& with,
                               const ViscosityModel& viscosity, const Vec3& g,
                               PairScratch& scratch) const override {
        // The diffusion with the densities a step back (FluidEquations.hpp).
        continuityRateAndAcceleration(fluid, cells, with, kernel_, coefficients_, viscosity, g,
                                      &ParticleSet::rhoPrev, scratch);
        return true;
    }

private:
    static constexpr ParticleField reads[] = {&ParticleSet::vx, &ParticleSet::vy, &ParticleSet::vz};
    Kernel kernel_;                       // a copy: the model outlives nothing it refers to
    ContinuityCoefficients coefficients_; // derived once: 2 delta h_s c0, rho0 g / c0^2, ...
};

DensityConfig read(Dictionary& d) {
    DensityConfig c;
    const std::string diffusion =
        d.getChoice("diffusion", {"fourtakas", "molteni", "none"}, "fourtakas");
    c.diffusion = diffusion == "molteni"     ? DensityDiffusion::molteni
                  : diffusion == "fourtakas" ? DensityDiffusion::fourtakas
                                             : DensityDiffusion::none;
    c.delta = d.requireNonNegative("delta", d.getScalar("delta", c.delta));
    if (c.delta > 1.0) d.fail("delta", "must be at most 1 (DualSPHysics uses 0.1)");
    return c;
}
} // namespace

DensityModelType continuityDensity() {
    return {"continuity", false, read,
            [](const DensityConfig& config,
               const DensitySchemeContext& context) -> std::unique_ptr<DensityScheme> {
                return std::make_unique<Continuity>(config, context);
            }};
}

} // namespace sph
