// The density models' registry: the one place that lists them.

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "physics/density/DensityModel.hpp"

#include <algorithm>

namespace sph {

// Each model's file defines one function that says what the model is (DensityModel.hpp's
// DensityModelType): a new model is a file beside these and its line here.
DensityModelType summationDensity();  // Summation.cpp
DensityModelType continuityDensity(); // Continuity.cpp

namespace {
const std::vector<DensityModelType>& models() {
    static const std::vector<DensityModelType> all = {summationDensity(), continuityDensity()};
    return all;
}

std::vector<std::string> sortedNames() {
    std::vector<std::string> names;
    for (const DensityModelType& m : models()) names.push_back(m.name);
    std::sort(names.begin(), names.end());
    return names;
}
} // namespace

std::string densityModelNames() {
    std::string s;
    for (const std::string& n : sortedNames()) s += (s.empty() ? "" : " ") + n;
    return s;
}

const DensityModelType& densityModelType(const std::string& name) {
    for (const DensityModelType& m : models())
        if (m.name == name) return m;
    throw UnknownModelError("Unknown density type '" + name +
                            "'. Valid density types are: " + densityModelNames());
}

DensityConfig readDensity(Dictionary& d) {
    const std::string name = d.getChoice("model", sortedNames(), "summation");
    DensityConfig c = densityModelType(name).read(d);
    c.model = name;
    d.finish();
    return c;
}

std::unique_ptr<DensityScheme> makeDensityScheme(const DensityConfig& config,
                                                 const DensitySchemeContext& context) {
    return densityModelType(config.model).make(config, context);
}

} // namespace sph
