// summation (seed eq. 2.3): rho_i = sum_j m_j W_ij from the positions, after every neighbour
// search; it has no rate, and no coefficients.

#include "core/Dictionary.hpp"
#include "physics/FluidEquations.hpp"
#include "physics/density/DensityModel.hpp"

namespace sph {

namespace {
class Summation final : public DensityScheme {
public:
    explicit Summation(const Kernel& kernel) : kernel_(kernel) {}
    void atPositions(ParticleSet& fluid, const CellList& cells,
                     const std::vector<Interaction>& with, PairScratch& scratch) const override {
        sumDensity(fluid, cells, with, kernel_, scratch);
    }
    std::span<const ParticleField> writesAtPositions() const override { return writes; }

private:
    static constexpr ParticleField writes[] = {&ParticleSet::rho};
    Kernel kernel_; // a copy: the model outlives nothing it refers to
};

DensityConfig read(Dictionary& d) {
    if (d.getChoice("diffusion", {"fourtakas", "molteni", "none"}, "none") != "none")
        d.fail("diffusion", "needs model continuity (summation makes the density from the "
                            "positions; there is no density to diffuse)");
    return {};
}
} // namespace

DensityModelType summationDensity() {
    return {"summation", true, read,
            [](const DensityConfig&,
               const DensitySchemeContext& context) -> std::unique_ptr<DensityScheme> {
                return std::make_unique<Summation>(context.kernel);
            }};
}

} // namespace sph
