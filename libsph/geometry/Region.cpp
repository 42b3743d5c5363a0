#include "geometry/Region.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace sph {

namespace {
/// The lattice's indices i with (i + 1/2) dp in [lo, hi].
std::pair<long, long> indexRange(double lo, double hi, double dp) {
    return {static_cast<long>(std::ceil(lo / dp - 0.5 - 1e-9)),
            static_cast<long>(std::floor(hi / dp - 0.5 + 1e-9))};
}

/// Calls visit(points, rowLength) with the lattice points of [lo, hi], a slab of the last
/// axis at a time (so that a large box is never held whole), in rows along x.
template <class Visit>
void forEachSlab(const Vec3& lo, const Vec3& hi, const Lattice& l, Visit&& visit) {
    std::array<std::pair<long, long>, 3> range{};
    for (int k = 0; k < 3; ++k)
        range[k] = k < l.dim ? indexRange(lo[k], hi[k], l.dp) : std::pair<long, long>{0, -1};
    const int last = l.dim - 1;
    std::vector<Vec3> slab;
    for (long s = range[last].first; s <= range[last].second; ++s) {
        slab.clear();
        auto at = [&](long i) { return (static_cast<double>(i) + 0.5) * l.dp; };
        if (l.dim == 2) {
            for (long i = range[0].first; i <= range[0].second; ++i)
                slab.emplace_back(at(i), at(s), 0.0);
        } else {
            for (long j = range[1].first; j <= range[1].second; ++j)
                for (long i = range[0].first; i <= range[0].second; ++i)
                    slab.emplace_back(at(i), at(j), at(s));
        }
        visit(slab, static_cast<std::size_t>(range[0].second - range[0].first + 1));
    }
}

/// Whether each point of a slab (rows along x, dp apart) lies inside the surface, casting rays
/// from one point of each run of points that cannot lie on two sides: two neighbours are on
/// one side when either is further than dp from the surface (the ball that reaches the other
/// holds no part of it). Only the points near the surface, and one a run, cast rays.
std::vector<char> insideSurface(const Surface& s, const std::vector<Vec3>& slab,
                                std::size_t rowLength, double dp) {
    const double far = dp * (1.0 + 1e-6);
    const std::vector<double> d = s.distance(slab, 2.0 * dp);
    std::vector<std::size_t> runStart(slab.size()); // the first point of each point's run
    std::vector<Vec3> asked;
    std::vector<std::size_t> askedIndex(slab.size());
    for (std::size_t i = 0; i < slab.size(); ++i) {
        const bool rowStart = i % rowLength == 0;
        if (rowStart || (d[i - 1] <= far && d[i] <= far)) {
            runStart[i] = i;
            askedIndex[i] = asked.size();
            asked.push_back(slab[i]);
        } else {
            runStart[i] = runStart[i - 1];
        }
    }
    const std::vector<char> answer = s.contains(asked);
    std::vector<char> in(slab.size());
    for (std::size_t i = 0; i < slab.size(); ++i) in[i] = answer[askedIndex[runStart[i]]];
    return in;
}

/// Whether each point lies in the solid (a box with its faces, or inside a surface).
std::vector<char> solidContains(const Solid& solid, const std::vector<Vec3>& points, int dim) {
    std::vector<char> in(points.size(), 0);
    auto within = [dim](const Vec3& x, const Vec3& lo, const Vec3& hi) {
        for (int k = 0; k < dim; ++k)
            if (x[k] < lo[k] || x[k] > hi[k]) return false;
        return true;
    };
    if (const auto* box = std::get_if<LatticeBox>(&solid)) {
        for (std::size_t i = 0; i < points.size(); ++i)
            in[i] = within(points[i], box->min, box->max);
        return in;
    }
    const Surface& s = *std::get<std::shared_ptr<const Surface>>(solid);
    std::vector<std::size_t> near; // only the points in its box need casting rays
    std::vector<Vec3> asked;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (within(points[i], s.lower(), s.upper())) {
            near.push_back(i);
            asked.push_back(points[i]);
        }
    const std::vector<char> answer = s.contains(asked);
    for (std::size_t k = 0; k < near.size(); ++k) in[near[k]] = answer[k];
    return in;
}

void solidBounds(const Solid& solid, Vec3& lo, Vec3& hi) {
    if (const auto* box = std::get_if<LatticeBox>(&solid)) {
        lo = box->min;
        hi = box->max;
    } else {
        const Surface& s = *std::get<std::shared_ptr<const Surface>>(solid);
        lo = s.lower();
        hi = s.upper();
    }
}
} // namespace

double Lattice::count(const Vec3& lo, const Vec3& hi) const {
    // In floating point throughout: indexRange's longs overflow where a bound is far off (the
    // count is what tells a caller so).
    double n = 1.0;
    for (int k = 0; k < dim; ++k) {
        const double first = std::ceil(lo[k] / dp - 0.5 - 1e-9);
        const double last = std::floor(hi[k] / dp - 0.5 + 1e-9);
        n *= std::isnan(first - last) ? 0.0 : std::max(0.0, last - first + 1.0);
    }
    return n;
}

void regionBounds(const Region& region, int dim, Vec3& lo, Vec3& hi) {
    lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const Solid& s : region.inside) {
        Vec3 a, b;
        solidBounds(s, a, b);
        lo = lo.cwiseMin(a);
        hi = hi.cwiseMax(b);
    }
    for (int k = dim; k < 3; ++k) lo[k] = hi[k] = 0.0;
}

void wallBounds(const Surface& surface, WallSide side, double thickness, Vec3& lo, Vec3& hi) {
    const double grow = side == WallSide::inside ? 0.0 : thickness;
    lo = surface.lower() - Vec3::Constant(grow);
    hi = surface.upper() + Vec3::Constant(grow);
}

std::vector<Vec3> fillRegion(const Region& region, const Lattice& lattice) {
    std::vector<Vec3> filled;
    forEachRegionPoint(region, lattice, [&](const Vec3& x) { filled.push_back(x); });
    return filled;
}

void forEachRegionPoint(const Region& region, const Lattice& lattice,
                        const std::function<void(const Vec3&)>& fn) {
    Vec3 lo, hi;
    regionBounds(region, lattice.dim, lo, hi);
    forEachSlab(lo, hi, lattice, [&](const std::vector<Vec3>& slab, std::size_t rowLength) {
        std::vector<char> keep(slab.size(), 0);
        for (const Solid& s : region.inside) {
            const auto* surface = std::get_if<std::shared_ptr<const Surface>>(&s);
            const std::vector<char> in = surface
                                             ? insideSurface(**surface, slab, rowLength, lattice.dp)
                                             : solidContains(s, slab, lattice.dim);
            for (std::size_t i = 0; i < slab.size(); ++i) keep[i] = keep[i] || in[i];
        }
        for (const HalfSpace& h : region.below)
            for (std::size_t i = 0; i < slab.size(); ++i)
                keep[i] = keep[i] && (slab[i] - h.point).dot(h.normal) <= 0.0;
        std::vector<Vec3> kept;
        for (std::size_t i = 0; i < slab.size(); ++i)
            if (keep[i]) kept.push_back(slab[i]);
        for (const Solid& s : region.subtract) {
            const std::vector<char> out = solidContains(s, kept, lattice.dim);
            std::size_t n = 0;
            for (std::size_t i = 0; i < kept.size(); ++i)
                if (!out[i]) kept[n++] = kept[i];
            kept.resize(n);
        }
        for (const Vec3& x : kept) fn(x);
    });
}

namespace {
/// Whether each point lies in the region: in one of `inside`, below every plane, in none of
/// `subtract`.
std::vector<char> regionContains(const Region& region, const std::vector<Vec3>& points, int dim) {
    std::vector<char> in(points.size(), 0);
    for (const Solid& s : region.inside) {
        const std::vector<char> part = solidContains(s, points, dim);
        for (std::size_t i = 0; i < points.size(); ++i) in[i] = in[i] || part[i];
    }
    for (const HalfSpace& h : region.below)
        for (std::size_t i = 0; i < points.size(); ++i)
            in[i] = in[i] && (points[i] - h.point).dot(h.normal) <= 0.0;
    for (const Solid& s : region.subtract) {
        const std::vector<char> out = solidContains(s, points, dim);
        for (std::size_t i = 0; i < points.size(); ++i) in[i] = in[i] && !out[i];
    }
    return in;
}
} // namespace

double regionVolume(const Region& region, const Lattice& lattice) {
    const int sub = lattice.dim == 2 ? 8 : 4;
    Vec3 lo, hi;
    regionBounds(region, lattice.dim, lo, hi);
    const double dp = lattice.dp;
    for (int k = 0; k < lattice.dim; ++k) {
        lo[k] -= dp; // a ring of outside cells, so that every cell of the region has neighbours
        hi[k] += dp;
    }
    const double cell = std::pow(dp, lattice.dim);
    // The sub-points of a cell, as offsets from its lattice point.
    std::vector<Vec3> offsets;
    const auto at = [&](int i) { return ((i + 0.5) / sub - 0.5) * dp; };
    for (int i = 0; i < sub; ++i)
        for (int j = 0; j < sub; ++j)
            for (int k = 0; k < (lattice.dim == 3 ? sub : 1); ++k)
                offsets.emplace_back(at(i), at(j), lattice.dim == 3 ? at(k) : 0.0);
    // Slabs along the last axis, three at a time: a point's face neighbours along that axis
    // lie in the slabs before and after it.
    struct Slab {
        std::vector<Vec3> points;
        std::vector<char> in;
    };
    std::optional<Slab> before, current;
    std::size_t row = 0;
    double volume = 0.0;
    std::vector<Vec3> points;
    const auto add = [&](const Slab* lower, const Slab& slab, const Slab* upper) {
        const std::vector<char>& c = slab.in;
        const std::size_t n = c.size(), rows = row ? n / row : 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t x = i % row, y = i / row;
            bool cut = false;
            const auto differs = [&](char other) { cut = cut || other != c[i]; };
            if (x > 0) differs(c[i - 1]);
            if (x + 1 < row) differs(c[i + 1]);
            if (lattice.dim == 3) {
                if (y > 0) differs(c[i - row]);
                if (y + 1 < rows) differs(c[i + row]);
            }
            if (lower) differs(lower->in[i]);
            if (upper) differs(upper->in[i]);
            if (!cut) {
                if (c[i]) volume += cell;
                continue;
            }
            points.clear();
            for (const Vec3& o : offsets) points.push_back(slab.points[i] + o);
            const std::vector<char> in = regionContains(region, points, lattice.dim);
            volume += cell * static_cast<double>(std::count(in.begin(), in.end(), 1)) /
                      static_cast<double>(in.size());
        }
    };
    forEachSlab(lo, hi, lattice, [&](const std::vector<Vec3>& slab, std::size_t rowLength) {
        row = rowLength;
        Slab next{slab, regionContains(region, slab, lattice.dim)};
        if (current) add(before ? &*before : nullptr, *current, &next);
        before = std::move(current);
        current = std::move(next);
    });
    if (current) add(before ? &*before : nullptr, *current, nullptr);
    return volume;
}

std::vector<Vec3> surfaceWalls(const Surface& surface, WallSide side, int layers,
                               const Lattice& lattice) {
    std::vector<Vec3> walls;
    forEachSurfaceWallPoint(surface, side, layers, lattice,
                            [&](const Vec3& x) { walls.push_back(x); });
    return walls;
}

void forEachSurfaceWallPoint(const Surface& surface, WallSide side, int layers,
                             const Lattice& lattice, const std::function<void(const Vec3&)>& fn) {
    const double thickness = layers * lattice.dp;
    Vec3 lo, hi;
    wallBounds(surface, side, thickness, lo, hi);
    forEachSlab(lo, hi, lattice, [&](const std::vector<Vec3>& slab, std::size_t) {
        const std::vector<double> d = surface.distance(slab, thickness);
        std::vector<Vec3> near;
        for (std::size_t i = 0; i < slab.size(); ++i)
            if (d[i] < thickness) near.push_back(slab[i]);
        if (side != WallSide::both) {
            const std::vector<char> in = surface.contains(near);
            std::size_t n = 0;
            for (std::size_t i = 0; i < near.size(); ++i)
                if ((in[i] != 0) == (side == WallSide::inside)) near[n++] = near[i];
            near.resize(n);
        }
        for (const Vec3& x : near) fn(x);
    });
}

} // namespace sph
