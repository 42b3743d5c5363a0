#include "geometry/Shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

namespace {
/// Lattice coordinates inside [lo, hi] at spacing dp.
std::vector<double> interiorCoordinates(double lo, double hi, double dp) {
    const long n = std::lround((hi - lo) / dp);
    std::vector<double> c;
    for (long i = 0; i < n; ++i) c.push_back(lo + (static_cast<double>(i) + 0.5) * dp);
    return c;
}
} // namespace

void forEachBoxPoint(const Vec3& min, const Vec3& max, double dp, int dim,
                     const std::function<void(const Vec3&)>& fn) {
    std::array<std::vector<double>, 3> axis;
    for (int k = 0; k < 3; ++k)
        axis[k] = k < dim ? interiorCoordinates(min[k], max[k], dp) : std::vector<double>{0.0};
    for (double z : axis[2])
        for (double y : axis[1])
            for (double x : axis[0]) fn(Vec3(x, y, z));
}

std::vector<Vec3> fillBox(const Vec3& min, const Vec3& max, double dp, int dim) {
    std::vector<Vec3> points;
    std::size_t n = 1;
    for (int k = 0; k < dim; ++k)
        n *= static_cast<std::size_t>(std::max(0L, std::lround((max[k] - min[k]) / dp)));
    points.reserve(n);
    forEachBoxPoint(min, max, dp, dim, [&](const Vec3& x) { points.push_back(x); });
    return points;
}

std::vector<Vec3> boxWalls(const Vec3& min, const Vec3& max, double dp, int layers,
                           const BoxFaces& faces, int dim) {
    std::vector<Vec3> points;
    forEachBoxWallsPoint(min, max, dp, layers, faces, dim,
                         [&](const Vec3& x) { points.push_back(x); });
    return points;
}

void forEachBoxWallsPoint(const Vec3& min, const Vec3& max, double dp, int layers,
                          const BoxFaces& faces, int dim,
                          const std::function<void(const Vec3&)>& fn) {
    // Per axis: the coordinates and whether each lies in a wall layer rather than inside.
    std::array<std::vector<std::pair<double, bool>>, 3> axis;
    for (int k = 0; k < 3; ++k) {
        if (k >= dim) {
            axis[k] = {{0.0, false}};
            continue;
        }
        if (faces[2 * k])
            for (int l = layers - 1; l >= 0; --l)
                axis[k].push_back({min[k] - (l + 0.5) * dp, true});
        for (double c : interiorCoordinates(min[k], max[k], dp)) axis[k].push_back({c, false});
        if (faces[2 * k + 1])
            for (int l = 0; l < layers; ++l) axis[k].push_back({max[k] + (l + 0.5) * dp, true});
    }
    for (const auto& [z, wz] : axis[2])
        for (const auto& [y, wy] : axis[1])
            for (const auto& [x, wx] : axis[0])
                if (wx || wy || wz) fn(Vec3(x, y, z));
}

bool WallSolid::contains(const Vec3& x, int dim) const {
    bool inOuter = true, inInner = true;
    for (int a = 0; a < dim; ++a) {
        inOuter = inOuter && x[a] > outerMin[a] && x[a] < outerMax[a];
        inInner = inInner && x[a] > innerMin[a] && x[a] < innerMax[a];
    }
    return inOuter && !inInner;
}

WallSolid boxWallsSolid(const Vec3& min, const Vec3& max, double dp, int layers,
                        const BoxFaces& faces, int dim) {
    const double far = std::numeric_limits<double>::infinity();
    const double thickness = layers * dp;
    WallSolid s{min, max, min, max};
    for (int a = 0; a < dim; ++a) {
        if (faces[2 * a])
            s.outerMin[a] -= thickness;
        else
            s.innerMin[a] = -far;
        if (faces[2 * a + 1])
            s.outerMax[a] += thickness;
        else
            s.innerMax[a] = far;
    }
    return s;
}

WallSolid boxSolid(const Vec3& min, const Vec3& max) {
    const double far = std::numeric_limits<double>::infinity();
    return {min, max, Vec3::Constant(far), Vec3::Constant(-far)};
}

} // namespace sph
