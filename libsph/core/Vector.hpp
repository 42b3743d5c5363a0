#pragma once
// Geometric vector types. Particles themselves are stored as structure of arrays
// (particles/ParticleSet.hpp); Eigen vectors are used for configuration and geometry.

#include <Eigen/Core>

namespace sph {

using Vec3 = Eigen::Vector3d;

} // namespace sph
