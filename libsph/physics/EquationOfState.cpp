#include "physics/EquationOfState.hpp"

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"

namespace sph {

namespace {
// What each equation of state reads of its own block (OpenFOAM's Model::New(dict)): its
// exponent; the stiffness (or c0) and the clamp are read for both.
Registry<EquationOfStateConfig, Dictionary&> eosRegistry() {
    Registry<EquationOfStateConfig, Dictionary&> r("equationOfState");
    r.add("tait", [](Dictionary& d) {
        EquationOfStateConfig c;
        c.exponent = d.requirePositive("exponent", d.getScalar("exponent", c.exponent));
        return c;
    });
    r.add("linear", [](Dictionary&) {
        EquationOfStateConfig c;
        c.model = "linear";
        return c;
    });
    return r;
}
} // namespace

EquationOfStateConfig readEquationOfState(Dictionary& e, double rho0, bool clampByDefault) {
    const auto models = eosRegistry();
    EquationOfStateConfig eos = models.create(e.getChoice("model", models.names(), "tait"), e);
    eos.rho0 = rho0;
    if (e.has("c0") == e.has("stiffness"))
        e.fail("c0", "give either c0 (speed of sound, m/s) or stiffness (k1, Pa), one of the two");
    if (e.has("c0")) {
        eos.c0 = e.requirePositive("c0", e.getScalar("c0"));
        eos.stiffness = EquationOfState::stiffnessFor(eos.model, eos.rho0, eos.c0, eos.exponent);
    } else {
        eos.stiffness = e.requirePositive("stiffness", e.getScalar("stiffness"));
    }
    eos.clampNegativePressure = e.getBool("clampNegativePressure", clampByDefault);
    e.finish();
    return eos;
}

EquationOfState::EquationOfState(const EquationOfStateConfig& c)
    : tait_(c.model == "tait"), rho0_(c.rho0), invRho0_(1.0 / c.rho0), stiffness_(c.stiffness),
      exponent_(tait_ ? c.exponent : 1.0), invExponent_(1.0 / exponent_),
      c0_(c.c0 > 0.0 ? c.c0 : std::sqrt(c.stiffness * exponent_ / c.rho0)),
      clamp_(c.clampNegativePressure),
      wholeExponent_(exponent_ >= 1.0 && exponent_ <= 8.0 && exponent_ == std::floor(exponent_)
                         ? static_cast<int>(exponent_)
                         : 0) {}

double EquationOfState::stiffnessFor(const std::string& model, double rho0, double c0,
                                     double exponent) {
    return rho0 * c0 * c0 / (model == "tait" ? exponent : 1.0);
}

} // namespace sph
