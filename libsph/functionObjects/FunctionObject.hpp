#pragma once
// Function objects: run-time post-processing, as OpenFOAM's. Each samples the particle fields
// on its own schedule (writeControl, writeInterval) and writes OpenFOAM's column format to
// postProcessing/<name>/<startTime>/<file>: header lines starting with '#', then one row per
// sample, the time first.

#include "boundary/AdamiWall.hpp"
#include "functionObjects/FunctionObjectConfig.hpp"
#include "kernels/Kernels.hpp"
#include "motion/RigidMotion.hpp"
#include "neighbors/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "physics/Viscosity.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sph {

/// What a function object may read: every set, their cell lists (sorted, current) and the
/// constants of the run.
struct FieldView {
    const std::vector<ParticleSet>& sets;
    const std::vector<CellList>& cells;
    const Kernel& kernel;
    double supportRadius;
    double spacing;
    Vec3 g;
    std::size_t removedParticles; ///< fluid particles removed so far (left the domain)
    double time;
    const std::vector<const RigidMotion*>& motions; ///< per set; nullptr for a fixed set
    const ViscosityModel& viscosity;                ///< the momentum equation's viscous term
    const std::vector<WallCondition>& conditions;   ///< per set (walls only)

    /// A point given in the frame of the set named `frame` (moving with its motion), now;
    /// `direction`, when given, is turned with it. An empty or fixed frame changes nothing.
    Vec3 inFrame(const std::string& frame, const Vec3& point, Vec3* direction = nullptr) const;
};

class FunctionObject {
public:
    /// `dir` is postProcessing/<name>/<startTime>; `log` takes warnings.
    FunctionObject(const FunctionObjectConfig& config, std::filesystem::path dir,
                   std::ostream& log);
    virtual ~FunctionObject() = default;

    const std::string& name() const { return config_.name; }
    /// Whether this step is one to sample at (each function object on its own schedule).
    bool due(std::size_t step, double time, bool fieldsWritten, double eps);
    /// Sample the fields at `time` and append a row to each file.
    virtual void sample(double time, const FieldView& fields) = 0;
    /// Hand the rows to the system and check that every file took them: WriteError naming the
    /// file otherwise (a full disk, a file-size limit).
    void flush();

protected:
    /// Open postProcessing/<name>/<startTime>/<file> and write its header lines.
    std::ofstream& open(const std::string& file, const std::vector<std::string>& header);
    std::ostream& log() { return log_; }

private:
    FunctionObjectConfig config_;
    std::filesystem::path dir_;
    std::ostream& log_;
    std::vector<std::pair<std::filesystem::path, std::unique_ptr<std::ofstream>>> files_;
    double nextTime_ = -1.0;
};

/// Function object by type name; an unknown type lists the valid ones.
std::unique_ptr<FunctionObject> makeFunctionObject(const FunctionObjectConfig& config,
                                                   const std::filesystem::path& dir,
                                                   std::ostream& log);
/// The registered type names, sorted: damBreakFront forces integrals probes sets
/// surfaceElevation.
std::string functionObjectTypes();
/// The type name of a configuration.
std::string functionObjectType(const FunctionObjectConfig& config);

/// Which sets a kernel interpolation reads: the fluid only, or the walls' extrapolated state too.
enum class Support { fluid, fluidAndWalls };

/// Shepard-normalised kernel interpolation at a point:
/// phi(x) = sum_j phi_j V_j W(x - x_j) / sum_j V_j W(x - x_j), V_j = m_j / rho_j,
/// over the fluid sets, and with Support::fluidAndWalls over the wall sets too, whose particles
/// hold the wall state extrapolated from the fluid (Adami et al. 2012, V_w = m_w / rho_w with
/// the ghost's mass): a point at or near a wall then has a whole support, not half of one, and
/// a linear field (the hydrostatic pressure) comes out unbiased. `weight` is sum_j V_j W over
/// the fluid alone (0: no fluid within the support). `value(set, j)` gives phi_j; `zero` is
/// phi's zero (a number or an Eigen vector).
template <class T, class Value>
T interpolate(const FieldView& f, const Vec3& x, double& weight, const T& zero, Value&& value,
              Support support = Support::fluid) {
    T sum = zero;
    weight = 0.0;
    double total = 0.0;
    for (std::size_t s = 0; s < f.sets.size(); ++s) {
        const ParticleSet& set = f.sets[s];
        const bool wall = set.isWall();
        if ((wall && support == Support::fluid) || set.empty()) continue;
        const double* m = wall ? set.gm.data() : set.mass.data();
        std::visit(
            [&](const auto& W) {
                f.cells[s].forEachNear(set, x, f.supportRadius,
                                       [&](std::uint32_t j, double, double, double, double r) {
                                           const double w = m[j] / set.rho[j] * W.W(r);
                                           if (!wall) weight += w;
                                           total += w;
                                           sum += w * value(set, j);
                                       });
            },
            f.kernel);
    }
    return weight > 0.0 ? T(sum / total) : zero;
}

} // namespace sph
