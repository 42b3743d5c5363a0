#include "physics/density/DensityScheme.hpp"

#include <stdexcept>

namespace sph {

std::unique_ptr<DensityScheme> makeDensityScheme(const DensityConfig& config,
                                                 const DensitySchemeContext& context) {
    switch (config.model) { // one line a model
    case DensityModel::summation:
        return makeSummation(config, context);
    case DensityModel::continuity:
        return makeContinuity(config, context);
    }
    throw std::logic_error("makeDensityScheme: a density model without a scheme");
}

} // namespace sph
