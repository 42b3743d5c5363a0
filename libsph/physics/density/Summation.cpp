// summation (seed eq. 2.3): rho_i = sum_j m_j W_ij from the positions, after every neighbour
// search; it has no rate.

#include "physics/FluidEquations.hpp"
#include "physics/density/DensityScheme.hpp"

namespace sph {

namespace {
class Summation final : public DensityScheme {
public:
    explicit Summation(const Kernel& kernel) : kernel_(kernel) {}
    void atPositions(ParticleSet& fluid, const CellList& cells, const std::vector<Interaction>& with,
                     PairScratch& scratch) const override {
        sumDensity(fluid, cells, with, kernel_, scratch);
    }

private:
    Kernel kernel_; // a copy: the model outlives nothing it refers to
};
} // namespace

std::unique_ptr<DensityScheme> makeSummation(const DensityConfig&,
                                             const DensitySchemeContext& context) {
    return std::make_unique<Summation>(context.kernel);
}

} // namespace sph
