#pragma once
// Particle generators for simple shapes, on a lattice of spacing dp. In 2D everything lies in
// the x-y plane (z = 0); only the first `dim` components of a vector are used.

#include "core/Vector.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <vector>

namespace sph {

/// The faces of an axis-aligned box, in the order xMin, xMax, yMin, yMax, zMin, zMax.
using BoxFaces = std::array<bool, 6>;

/// Particles filling the box [min, max]: centres at min + (i + 1/2) dp along each axis, with
/// round(L/dp) particles along an edge of length L, x fastest, then y, then z.
std::vector<Vec3> fillBox(const Vec3& min, const Vec3& max, double dp, int dim);
/// The same points, one at a time: fn(point), none stored.
void forEachBoxPoint(const Vec3& min, const Vec3& max, double dp, int dim,
                     const std::function<void(const Vec3&)>& fn);

/// `layers` layers of wall particles outside the chosen faces of the box [min, max] (its
/// inside is the fluid's space): centres at min - (l + 1/2) dp below a face, max + (l + 1/2) dp
/// above it, and along the faces at the fluid's lattice, corners included. A tank is all faces
/// but the top; a floor is one face.
std::vector<Vec3> boxWalls(const Vec3& min, const Vec3& max, double dp, int layers,
                           const BoxFaces& faces, int dim);
/// The same points, one at a time: fn(point), none stored.
void forEachBoxWallsPoint(const Vec3& min, const Vec3& max, double dp, int layers,
                          const BoxFaces& faces, int dim,
                          const std::function<void(const Vec3&)>& fn);

/// The solid a box-shaped wall stands for (the no-penetration condition's wall surface, exact
/// where the lattice is not): the points inside `outer` and not inside `inner`. boxWalls: its
/// layers around the box, `inner` the box itself, without end through its open faces; box: the
/// whole box, `inner` empty. Only the first `dim` axes count.
struct WallSolid {
    Vec3 outerMin, outerMax, innerMin, innerMax;
    bool contains(const Vec3& x, int dim) const;
    /// The points just outside it nearest x along each way out (a millionth of dp beyond a
    /// face): fn(point) for each.
    template <class Fn> void forEachWayOut(const Vec3& x, int dim, double dp, Fn&& fn) const {
        const double hair = 1e-6 * dp;
        if (innerMin.x() <= innerMax.x()) { // into the inner box: its nearest point to x
            Vec3 p = x;
            for (int a = 0; a < dim; ++a)
                p[a] = std::clamp(x[a], innerMin[a] + hair, innerMax[a] - hair);
            fn(p);
        }
        for (int a = 0; a < dim; ++a) { // out of the outer box through each of its faces
            Vec3 p = x;
            p[a] = outerMin[a] - hair;
            fn(p);
            p[a] = outerMax[a] + hair;
            fn(p);
        }
    }
};

/// The solid of boxWalls(min, max, dp, layers, faces, dim) and of a box wall [min, max].
WallSolid boxWallsSolid(const Vec3& min, const Vec3& max, double dp, int layers,
                        const BoxFaces& faces, int dim);
WallSolid boxSolid(const Vec3& min, const Vec3& max);

} // namespace sph
