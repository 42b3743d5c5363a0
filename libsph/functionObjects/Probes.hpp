#pragma once
// probes: pressure (p), velocity (U) and density (rho) at fixed points, Shepard-interpolated
// from the fluid (FunctionObject.hpp: interpolate). One file per field, OpenFOAM's layout:
// "# Probe i (x y z)" lines, then "# Time" and a row per sample. A probe with no fluid within
// the support radius gets nan and one warning in the log.

#include "functionObjects/FunctionObject.hpp"

namespace sph {

class Probes : public FunctionObject {
public:
    Probes(const FunctionObjectConfig& config, const std::filesystem::path& dir, std::ostream& log);
    void sample(double time, const FieldView& fields) override;

private:
    ProbesConfig probes_;
    std::vector<std::ofstream*> files_; // one per field
    std::vector<char> warned_;
};

} // namespace sph
