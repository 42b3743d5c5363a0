#pragma once
// Particles on the lattice in a region made of boxes and closed surfaces (a tank filled to a
// level, minus an obstacle), and wall layers along a surface. The lattice is the one fillBox
// lays from a box whose corner is at the origin: points at (i + 1/2) dp along each axis, so
// that fluid, walls and boxes generated apart mesh without gaps or overlaps. In 2D the points
// lie in the x-y plane and a surface is cut at the middle of its z extent (an extrusion along
// z, as OpenFOAM's 2D meshes are).

#include "core/Vector.hpp"
#include "geometry/Surface.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

namespace sph {

struct LatticeBox {
    Vec3 min, max;
};

/// One part of a region: an axis-aligned box or the inside of a closed surface.
using Solid = std::variant<LatticeBox, std::shared_ptr<const Surface>>;

/// Below a plane: (x - point) . normal <= 0.
struct HalfSpace {
    Vec3 point, normal;
};

/// The union of `inside`, minus the union of `subtract`, within every one of `below`.
struct Region {
    std::vector<Solid> inside;
    std::vector<Solid> subtract;
    std::vector<HalfSpace> below;
};

/// Which side of a surface its wall layers lie on.
enum class WallSide {
    outside, ///< a container: the fluid is inside, the walls around it
    inside,  ///< a solid obstacle: the walls fill its skin
    both     ///< a thin baffle, open or closed: layers on either side
};

/// Points of the lattice at spacing dp (the first `dim` axes).
struct Lattice {
    double dp = 0.0;
    int dim = 3;
    /// How many lattice points the box [lo, hi] holds, in floating point (no overflow).
    double count(const Vec3& lo, const Vec3& hi) const;
};

/// The box that holds every point a region or a surface's walls can have.
void regionBounds(const Region& region, int dim, Vec3& lo, Vec3& hi);
void wallBounds(const Surface& surface, WallSide side, double thickness, Vec3& lo, Vec3& hi);

/// The lattice points inside the region.
std::vector<Vec3> fillRegion(const Region& region, const Lattice& lattice);
/// The same points, in the same order, one at a time: fn(point), none kept beyond a slab.
void forEachRegionPoint(const Region& region, const Lattice& lattice,
                        const std::function<void(const Vec3&)>& fn);

/// The region's volume (its area in 2D), to compare with what its lattice points hold
/// (n dp^d): the cells of the lattice points, whole where a point and its 2 d face neighbours
/// lie on one side of the region's boundary, and where they do not (the cells the boundary
/// may cut) the fraction of 64 points evenly inside the cell (8 x 8 in 2D, 4 x 4 x 4 in 3D)
/// that the region holds. Features thinner than a spacing, which no lattice point sees, are
/// not counted.
double regionVolume(const Region& region, const Lattice& lattice);

/// The lattice points on `side` of the surface closer to it than `layers` spacings: the same
/// cover as boxWalls' `layers` layers where the surface is a lattice-aligned box face.
std::vector<Vec3> surfaceWalls(const Surface& surface, WallSide side, int layers,
                               const Lattice& lattice);
/// The same points, in the same order, one at a time: fn(point), none kept beyond a slab.
void forEachSurfaceWallPoint(const Surface& surface, WallSide side, int layers,
                             const Lattice& lattice, const std::function<void(const Vec3&)>& fn);

} // namespace sph
