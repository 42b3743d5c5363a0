#pragma once
// Particle sets as VTK XML PolyData (.vtp), written and read with VTK's own XML classes:
// points, one vertex cell per particle, and point arrays velocity (3 components), pressure,
// density, mass and id, plus a TimeValue field array that carries the file's time.

#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

enum class WriteFormat { ascii, binary };

/// Write a set to `file`, through a temporary file renamed into place, so a reader never sees
/// a half-written file. Throws SimulationError when the file cannot be written.
/// `deltaT` is the last time step, stored (as the field array deltaT) so that a restart goes on
/// with the same steps.
void writeVtp(const ParticleSet& set, const std::filesystem::path& file, double time,
              WriteFormat format, double deltaT = 0.0);

/// The fields of a .vtp written by writeVtp, or only the points of any other .vtp.
struct VtpParticles {
    std::vector<Vec3> points;
    std::vector<Vec3> velocity; ///< empty when the file has no velocity array
    std::vector<double> pressure, density, mass;
    std::vector<std::int64_t> id;
    bool hasTime = false;
    double time = 0.0;
    double deltaT = 0.0; ///< 0 when the file has none
};

/// Read a .vtp; throws InputError naming the file when it cannot be read or holds no points.
VtpParticles readVtp(const std::filesystem::path& file);

} // namespace sph
