#pragma once
// integrals: over the fluid, the total mass sum m, kinetic energy sum m |v|^2 / 2, potential
// energy sum -m g.x (zero at the origin), the particle count, and the particles removed so far
// because they left the domain. File "integrals".

#include "functionObjects/FunctionObject.hpp"

namespace sph {

class Integrals : public FunctionObject {
public:
    Integrals(const FunctionObjectConfig& config, const std::filesystem::path& dir,
              std::ostream& log, const Communicator& comm = Communicator{});
    void sample(double time, const FieldView& fields) override;

    struct Result {
        double mass = 0.0, kineticEnergy = 0.0, potentialEnergy = 0.0;
        std::size_t particles = 0;
    };
    /// Over every process's owned particles, on every process (collective).
    static Result measure(const FieldView& fields);

private:
    std::ostream* file_;
};

} // namespace sph
