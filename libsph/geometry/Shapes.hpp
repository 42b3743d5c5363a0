#pragma once
// Particle generators for simple shapes, on a lattice of spacing dp. In 2D everything lies in
// the x-y plane (z = 0); only the first `dim` components of a vector are used.

#include "core/Vector.hpp"

#include <array>
#include <vector>

namespace sph {

/// The faces of an axis-aligned box, in the order xMin, xMax, yMin, yMax, zMin, zMax.
using BoxFaces = std::array<bool, 6>;

/// Particles filling the box [min, max]: centres at min + (i + 1/2) dp along each axis, with
/// round(L/dp) particles along an edge of length L.
std::vector<Vec3> fillBox(const Vec3& min, const Vec3& max, double dp, int dim);

/// `layers` layers of wall particles outside the chosen faces of the box [min, max] (its
/// inside is the fluid's space): centres at min - (l + 1/2) dp below a face, max + (l + 1/2) dp
/// above it, and along the faces at the fluid's lattice, corners included. A tank is all faces
/// but the top; a floor is one face.
std::vector<Vec3> boxWalls(const Vec3& min, const Vec3& max, double dp, int layers,
                           const BoxFaces& faces, int dim);

} // namespace sph
