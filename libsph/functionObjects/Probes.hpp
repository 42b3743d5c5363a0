#pragma once
// probes: pressure (p), velocity (U) and density (rho) at fixed points, Shepard-interpolated
// from the fluid (FunctionObject.hpp: interpolate). One file per field, OpenFOAM's layout:
// "# Probe i (x y z)" lines, then "# Time" and a row per sample. A probe with no fluid within
// the support radius gets nan and one warning in the log.

#include "functionObjects/FunctionObject.hpp"

namespace sph {

/// The fields at a point as a probe reads them (shared with sets): p and rho over the fluid
/// and the walls' extrapolated state (a point on or near a wall reads the wall's pressure, not
/// a one-sided mean of the fluid above it), U over the fluid. Every value is nan when no fluid
/// lies within the support radius (`dry`).
struct PointValues {
    double p, rho;
    Vec3 U;
    bool dry;
    /// A scalar field by name: p or rho.
    double scalar(const std::string& field) const { return field == "p" ? p : rho; }
};
/// The fields at each of the points, the serial values on every process: each point is read
/// by the process whose subdomain holds it, and one reduction hands them to all. Every process
/// must call it, with the same points.
std::vector<PointValues> sampleAt(const FieldView& f, const std::vector<Vec3>& points);

class Probes : public FunctionObject {
public:
    Probes(const FunctionObjectConfig& config, const std::filesystem::path& dir, std::ostream& log,
           const Communicator& comm = Communicator{});
    void sample(double time, const FieldView& fields) override;

private:
    ProbesConfig probes_;
    std::vector<std::ostream*> files_; // one per field
    std::vector<char> warned_;
};

} // namespace sph
