#include "boundary/WallVolume.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sph {

namespace {

/// Beyond this many cells from the origin along an axis a coordinate is refused (the keys and
/// the bitmap's indices would overflow); a case's domain is far smaller.
constexpr double maxCells = 1e15;

/// A particle's offset from the case's lattice along each axis, in spacings, in [-1/2, 1/2),
/// rounded to a millionth so that the particles of one lattice agree.
Vec3 latticeOffset(const Vec3& x, double dp, int dim) {
    Vec3 o = Vec3::Zero();
    for (int a = 0; a < dim; ++a) {
        const double u = x[a] / dp - 0.5;
        double f = u - std::floor(u + 0.5); // in [-1/2, 1/2)
        f = std::round(f * 1e6) * 1e-6;
        o[a] = f >= 0.5 ? f - 1.0 : f;
    }
    return o;
}

} // namespace

LatticeCells::LatticeCells(const std::vector<Vec3>& centres, const Vec3& offset, double dp, int dim,
                           const Communicator* comm, const std::function<bool(std::size_t)>& take)
    : offset_(offset), dp_(dp), invDp_(1.0 / dp), dim_(dim) {
    const bool parts = comm && comm->parallel();
    if (centres.empty() && !parts) return;
    // fn(cell) for each centre taken, its cell computed again each time (no copy of them).
    const auto forEachCell = [&](auto&& fn) {
        for (std::size_t q = 0; q < centres.size(); ++q) {
            if (take && !take(q)) continue;
            std::array<std::int64_t, 3> c{};
            for (int a = 0; a < dim; ++a) {
                const double f = cellCoordinate(centres[q], a);
                if (!(std::abs(f) < maxCells))
                    throw std::invalid_argument("a wall particle lies too far from the origin "
                                                "for its cell to be counted (" +
                                                std::to_string(centres[q][a]) + " m)");
                c[a] = static_cast<std::int64_t>(f);
            }
            fn(c);
        }
    };
    // The cells' bounding box, as numbers (exact: below maxCells), over every process's.
    std::array<double, 3> lo, hi;
    lo.fill(std::numeric_limits<double>::infinity());
    hi.fill(-std::numeric_limits<double>::infinity());
    std::int64_t particles = 0;
    forEachCell([&](const std::array<std::int64_t, 3>& c) {
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], static_cast<double>(c[a]));
            hi[a] = std::max(hi[a], static_cast<double>(c[a]));
        }
        ++particles;
    });
    if (parts) {
        comm->min(lo);
        comm->max(hi);
        particles = comm->sum(particles);
    }
    if (particles == 0) return;
    double count = 1.0;
    for (int a = 0; a < 3; ++a) {
        lo_[a] = static_cast<std::int64_t>(lo[a]);
        n_[a] = static_cast<std::int64_t>(hi[a]) - lo_[a] + 1;
        count *= static_cast<double>(n_[a]);
    }
    // Blocks of cells while the box has at most 64 cells a particle (a tank's walls: a few),
    // else the cells' keys (a wall of a few particles spread far apart).
    dense_ = count <= 64.0 * static_cast<double>(particles) + 4096.0;
    const auto relative = [&](const std::array<std::int64_t, 3>& c) {
        return std::array<std::int64_t, 3>{c[0] - lo_[0], c[1] - lo_[1], c[2] - lo_[2]};
    };
    if (dense_) {
        // The blocks that hold a cell, over every process's, numbered in the order of the box.
        for (int a = 0; a < 3; ++a) blocks_[a] = (n_[a] + blockSide - 1) / blockSide;
        const auto nBlocks = static_cast<std::size_t>(blocks_[0] * blocks_[1] * blocks_[2]);
        std::vector<std::uint64_t> used(nBlocks / 64 + 1, 0);
        forEachCell([&](const std::array<std::int64_t, 3>& c) {
            const std::size_t b = blockOf(relative(c));
            used[b / 64] |= std::uint64_t{1} << (b % 64);
        });
        if (parts) comm->bitOr(used);
        block_.assign(nBlocks, 0);
        std::uint32_t held = 0;
        for (std::size_t b = 0; b < nBlocks; ++b)
            if ((used[b / 64] >> (b % 64)) & 1u) block_[b] = ++held;
        wordsPerBlock_ = dim == 3 ? 8 : 1; // 8^3 or 8^2 cells, a bit each
        bits_.assign(static_cast<std::size_t>(held) * wordsPerBlock_, 0);
        forEachCell([&](const std::array<std::int64_t, 3>& c) {
            const auto [word, bit] = bitOf(relative(c));
            bits_[word] |= std::uint64_t{1} << bit;
        });
        if (parts) comm->bitOr(bits_);
        return;
    }
    std::vector<std::int64_t> keys;
    forEachCell([&](const std::array<std::int64_t, 3>& c) {
        if (parts)
            keys.push_back(key(c));
        else
            sparse_.insert(key(c));
    });
    if (parts)
        for (const std::int64_t k : comm->allGather(keys)) sparse_.insert(k);
}

std::size_t LatticeCells::blockOf(const std::array<std::int64_t, 3>& r) const {
    return static_cast<std::size_t>(
        ((r[2] / blockSide) * blocks_[1] + r[1] / blockSide) * blocks_[0] + r[0] / blockSide);
}

std::pair<std::size_t, unsigned> LatticeCells::bitOf(const std::array<std::int64_t, 3>& r) const {
    const std::size_t b = block_[blockOf(r)] - 1; // a block that holds a cell
    const auto inBlock = static_cast<unsigned>(
        ((r[2] % blockSide) * blockSide + r[1] % blockSide) * blockSide + r[0] % blockSide);
    return {b * static_cast<std::size_t>(wordsPerBlock_) + inBlock / 64, inBlock % 64};
}

double LatticeCells::cellCoordinate(const Vec3& x, int a) const {
    return std::floor(x[a] * invDp_ - offset_[a]);
}

std::int64_t LatticeCells::key(const std::array<std::int64_t, 3>& c) const {
    return ((c[2] - lo_[2]) * n_[1] + (c[1] - lo_[1])) * n_[0] + (c[0] - lo_[0]);
}

bool LatticeCells::occupied(const std::array<std::int64_t, 3>& c) const {
    for (int a = 0; a < 3; ++a)
        if (c[a] < lo_[a] || c[a] >= lo_[a] + n_[a]) return false;
    return holds({c[0] - lo_[0], c[1] - lo_[1], c[2] - lo_[2]});
}

bool LatticeCells::holds(const std::array<std::int64_t, 3>& r) const {
    if (!dense_) return sparse_.count((r[2] * n_[1] + r[1]) * n_[0] + r[0]) != 0;
    if (block_[blockOf(r)] == 0) return false;
    const auto [word, bit] = bitOf(r);
    return (bits_[word] >> bit) & 1u;
}

bool LatticeCells::contains(const Vec3& x) const {
    // Outside the box of cells (or not a finite number): not inside; only then the cell's.
    std::array<std::int64_t, 3> r{0, 0, 0};
    for (int a = 0; a < dim_; ++a) {
        const double f = cellCoordinate(x, a) - static_cast<double>(lo_[a]);
        if (!(f >= 0.0 && f < static_cast<double>(n_[a]))) return false;
        r[a] = static_cast<std::int64_t>(f);
    }
    return holds(r);
}

template <class Fn> void LatticeCells::forEachFreeNear(const Vec3& x, int reach, Fn&& fn) const {
    std::array<std::int64_t, 3> c{};
    for (int a = 0; a < dim_; ++a) {
        const double f = cellCoordinate(x, a);
        if (!(std::abs(f) < maxCells)) return;
        c[a] = static_cast<std::int64_t>(f);
    }
    // A hair inside the free cell: a millionth of a spacing from its faces.
    const double hair = 1e-6 * dp_;
    const std::int64_t rz = dim_ == 3 ? reach : 0;
    for (std::int64_t dk = -rz; dk <= rz; ++dk)
        for (std::int64_t dj = -reach; dj <= reach; ++dj)
            for (std::int64_t di = -reach; di <= reach; ++di) {
                const std::array<std::int64_t, 3> n = {c[0] + di, c[1] + dj, c[2] + dk};
                if (occupied(n)) continue;
                // The cell's nearest point: x itself along the axes where x lies within the
                // cell's extent (a tangential coordinate stays bit for bit), else the face a
                // hair inside; and the hair along every axis as well, for the case where the
                // first lies on a face of a wall's cell.
                Vec3 p = x, q = x;
                for (int a = 0; a < dim_; ++a) {
                    const double lo = (static_cast<double>(n[a]) + offset_[a]) * dp_;
                    q[a] = std::clamp(x[a], lo + hair, lo + dp_ - hair);
                    if (x[a] < lo || x[a] > lo + dp_) p[a] = q[a];
                }
                fn(p);
                fn(q);
            }
}

std::optional<Vec3> LatticeCells::nearestOccupied(const Vec3& x) const {
    std::array<std::int64_t, 3> c{};
    for (int a = 0; a < dim_; ++a) {
        const double f = cellCoordinate(x, a);
        if (!(std::abs(f) < maxCells)) return std::nullopt;
        c[a] = static_cast<std::int64_t>(f);
    }
    if (occupied(c)) return x;
    std::optional<Vec3> best;
    double nearest = std::numeric_limits<double>::infinity();
    const std::int64_t rz = dim_ == 3 ? 1 : 0;
    for (std::int64_t dk = -rz; dk <= rz; ++dk)
        for (std::int64_t dj = -1; dj <= 1; ++dj)
            for (std::int64_t di = -1; di <= 1; ++di) {
                const std::array<std::int64_t, 3> n = {c[0] + di, c[1] + dj, c[2] + dk};
                if (!occupied(n)) continue;
                Vec3 p = x; // x clamped to the cell
                for (int a = 0; a < dim_; ++a) {
                    const double lo = (static_cast<double>(n[a]) + offset_[a]) * dp_;
                    p[a] = std::clamp(x[a], lo, lo + dp_);
                }
                if (const double d = (p - x).squaredNorm(); d < nearest) {
                    nearest = d;
                    best = p;
                }
            }
    return best;
}

std::size_t LatticeCells::bytes() const {
    return bits_.capacity() * sizeof(std::uint64_t) + block_.capacity() * sizeof(std::uint32_t) +
           sparse_.size() * 3 * sizeof(std::int64_t);
}

WallVolume::WallVolume(const std::vector<Vec3>& positions, const std::vector<WallSolid>& solids,
                       double dp, int dim,
                       std::vector<std::shared_ptr<const SurfaceSolid>> surfaces)
    : solids_(solids), surfaces_(std::move(surfaces)), dp_(dp), dim_(dim) {
    // Each particle's lattice, in the order the lattices first appear.
    std::vector<Vec3> offsets;
    std::vector<std::uint8_t> lattice(positions.size());
    for (std::size_t q = 0; q < positions.size(); ++q) {
        const Vec3 o = latticeOffset(positions[q], dp, dim);
        std::size_t g = 0;
        while (g < offsets.size() && offsets[g] != o) ++g;
        if (g == offsets.size()) {
            if (offsets.size() == maxLattices) {
                // Not a wall generated on lattices: every particle on the case's lattice.
                cells_.emplace_back(positions, Vec3::Zero(), dp, dim);
                return;
            }
            offsets.push_back(o);
        }
        lattice[q] = static_cast<std::uint8_t>(g);
    }
    for (std::size_t g = 0; g < offsets.size(); ++g)
        cells_.emplace_back(positions, offsets[g], dp, dim, nullptr,
                            [&](std::size_t q) { return lattice[q] == g; });
}

WallVolume::WallVolume(const std::vector<Vec3>& positions, const std::vector<std::int64_t>& index,
                       const std::function<bool(const Vec3&)>& own,
                       const std::vector<WallSolid>& solids, double dp, int dim,
                       std::vector<std::shared_ptr<const SurfaceSolid>> surfaces,
                       const Communicator& comm)
    : solids_(solids), surfaces_(std::move(surfaces)), dp_(dp), dim_(dim) {
    // This process's own particles' lattices, each with the first index of its particles
    // here (one more than maxLattices at most: then the wall is on none), gathered from every
    // process: the lattices of the set in the order their first particles come in it, as the
    // serial run's.
    std::vector<char> mine(positions.size());
    std::vector<std::uint8_t> lattice(positions.size(), 0);
    std::vector<Vec3> offsets;
    std::vector<std::int64_t> first;
    for (std::size_t q = 0; q < positions.size(); ++q) {
        mine[q] = own(positions[q]);
        if (!mine[q] || offsets.size() > maxLattices) continue;
        const Vec3 o = latticeOffset(positions[q], dp, dim);
        const auto g = static_cast<std::size_t>(std::find(offsets.begin(), offsets.end(), o) -
                                                offsets.begin());
        if (g == offsets.size()) {
            offsets.push_back(o);
            first.push_back(index[q]);
        } else {
            first[g] = std::min(first[g], index[q]);
        }
    }
    std::vector<double> sent;
    for (std::size_t g = 0; g < offsets.size(); ++g)
        sent.insert(sent.end(), {offsets[g].x(), offsets[g].y(), offsets[g].z(),
                                 static_cast<double>(first[g])});
    const std::vector<double> all = comm.allGather(sent);
    std::vector<std::pair<std::int64_t, Vec3>> lattices; // (first index, offset)
    for (std::size_t k = 0; k + 3 < all.size(); k += 4) {
        const Vec3 o(all[k], all[k + 1], all[k + 2]);
        const auto at = static_cast<std::int64_t>(all[k + 3]);
        const auto it = std::find_if(lattices.begin(), lattices.end(),
                                     [&](const auto& l) { return l.second == o; });
        if (it == lattices.end())
            lattices.emplace_back(at, o);
        else
            it->first = std::min(it->first, at);
    }
    if (lattices.size() > maxLattices) { // every particle on the case's lattice
        cells_.emplace_back(positions, Vec3::Zero(), dp, dim, &comm,
                            [&](std::size_t q) { return mine[q] != 0; });
        return;
    }
    std::sort(lattices.begin(), lattices.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t q = 0; q < positions.size(); ++q) {
        if (!mine[q]) continue;
        const Vec3 o = latticeOffset(positions[q], dp, dim);
        lattice[q] =
            static_cast<std::uint8_t>(std::find_if(lattices.begin(), lattices.end(),
                                                   [&](const auto& l) { return l.second == o; }) -
                                      lattices.begin());
    }
    for (std::size_t g = 0; g < lattices.size(); ++g)
        cells_.emplace_back(positions, lattices[g].second, dp, dim, &comm,
                            [&](std::size_t q) { return mine[q] != 0 && lattice[q] == g; });
}

bool WallVolume::contains(const Vec3& x) const {
    for (const LatticeCells& c : cells_)
        if (c.contains(x)) return true;
    for (const WallSolid& s : solids_)
        if (s.contains(x, dim_)) return true;
    for (const auto& s : surfaces_)
        if (s->contains(x)) return true;
    return false;
}

template <class Fn> void WallVolume::forEachWayOut(const Vec3& x, int reach, Fn&& fn) const {
    for (const LatticeCells& c : cells_) c.forEachFreeNear(x, reach, fn);
    for (const WallSolid& s : solids_) s.forEachWayOut(x, dim_, dp_, fn);
    for (const auto& s : surfaces_) s->forEachWayOut(x, fn);
}

std::optional<Vec3> WallVolume::nearestOutside(const Vec3& x, int reach) const {
    std::optional<Vec3> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    const auto consider = [&](const Vec3& p) {
        const double d = (p - x).squaredNorm();
        if (d < bestDistance && !contains(p)) {
            bestDistance = d;
            best = p;
        }
    };
    forEachWayOut(x, reach, consider);
    return best;
}

std::optional<WallVolume::Surface> WallVolume::nearestSurface(const Vec3& x) const {
    if (contains(x)) {
        const std::optional<Vec3> out = nearestOutside(x, NoPenetration::reach);
        if (!out) return std::nullopt;
        return Surface{*out, -(*out - x).norm()};
    }
    std::optional<Surface> best;
    for (const LatticeCells& c : cells_)
        if (const std::optional<Vec3> p = c.nearestOccupied(x)) {
            const double d = (*p - x).norm();
            if (!best || d < best->distance) best = Surface{*p, d};
        }
    return best;
}

std::size_t WallVolume::bytes() const {
    std::size_t b = 0;
    for (const LatticeCells& c : cells_) b += c.bytes();
    for (const auto& s : surfaces_) b += s->bytes();
    return b;
}

namespace {

/// A wall where it is at time t: from the case's frame to its frame at t = 0, and its
/// velocity at a point.
struct PlacedWall {
    const WallBody& wall;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity(); // the body's rotation at t
    Vec3 shift = Vec3::Zero();                       // origin + displacement at t
    Vec3 origin = Vec3::Zero();
    Vec3 velocity = Vec3::Zero(), omega = Vec3::Zero();

    bool moving = false;

    PlacedWall(const WallBody& w, double t) : wall(w) {
        velocity = w.velocity;
        if (w.body) { // a rigid body: where it is now, t being its time
            const RigidBodyState& s = w.body->state();
            moving = true;
            R = w.body->rotation();
            origin = w.body->centre0();
            shift = s.centre;
            velocity = s.velocity;
            omega = s.angularVelocity;
            return;
        }
        if (!w.motion) return;
        moving = true;
        const RigidPose pose = w.motion->pose(t);
        R = w.motion->rotation(pose);
        origin = w.motion->origin();
        shift = origin + pose.displacement;
        velocity = pose.velocity;
        omega = pose.angularVelocity * w.motion->axis();
    }
    Vec3 toBody(const Vec3& x) const {
        return moving ? Vec3(origin + R.transpose() * (x - shift)) : x;
    }
    Vec3 fromBody(const Vec3& x0) const { return moving ? Vec3(shift + R * (x0 - origin)) : x0; }
    Vec3 velocityAt(const Vec3& x) const {
        return moving ? Vec3(velocity + omega.cross(x - shift)) : velocity;
    }
};

/// Remove from v the part into the wall (along -n) relative to the wall's velocity.
void removeInward(double& vx, double& vy, double& vz, const Vec3& n, const Vec3& vWall) {
    const double vn = (Vec3(vx, vy, vz) - vWall).dot(n);
    if (vn >= 0.0) return;
    vx -= vn * n.x();
    vy -= vn * n.y();
    vz -= vn * n.z();
}

/// The first wall x is inside, if any.
const PlacedWall* wallAt(const std::vector<PlacedWall>& walls, const Vec3& x) {
    for (const PlacedWall& w : walls)
        if (w.wall.volume->contains(w.toBody(x))) return &w;
    return nullptr;
}

/// The way out of the walls from x: the nearest of every wall's candidates that is in no wall
/// (at the corner of two walls, or of a wall and an obstacle on it, out of both at once).
std::optional<Vec3> wayOut(const std::vector<PlacedWall>& walls, const Vec3& x) {
    std::optional<Vec3> best;
    double nearest = std::numeric_limits<double>::infinity();
    for (const PlacedWall& w : walls)
        w.wall.volume->forEachWayOut(w.toBody(x), NoPenetration::reach, [&](const Vec3& out0) {
            const Vec3 out = w.fromBody(out0);
            const double d = (out - x).squaredNorm();
            if (d < nearest && !wallAt(walls, out)) {
                nearest = d;
                best = out;
            }
        });
    return best;
}

std::vector<PlacedWall> placeWalls(const std::vector<WallBody>& walls, double t) {
    std::vector<PlacedWall> placed;
    placed.reserve(walls.size());
    for (const WallBody& w : walls) placed.emplace_back(w, t);
    return placed;
}

} // namespace

void NoPenetration::touches(const std::vector<Vec3>& centres, double dp, double t,
                            const RigidBody* self, std::vector<WallTouch>& found) const {
    found.clear();
    const std::vector<PlacedWall> placed = placeWalls(walls_, t);
    for (std::size_t i = 0; i < centres.size(); ++i)
        for (std::size_t w = 0; w < placed.size(); ++w) {
            const PlacedWall& p = placed[w];
            if (p.wall.body == self) continue;
            const std::optional<WallVolume::Surface> s =
                p.wall.volume->nearestSurface(p.toBody(centres[i]));
            if (!s || !(s->distance < 0.5 * dp)) continue;
            const Vec3 point = p.fromBody(s->point);
            const Vec3 d = centres[i] - point;
            const double length = d.norm();
            if (!(length > 0.0)) continue; // on the surface: no direction
            found.push_back({i, 0.5 * dp - s->distance,
                             (s->distance < 0.0 ? -1.0 : 1.0) * d / length, point,
                             p.velocityAt(point)});
        }
}

WallContacts NoPenetration::apply(std::vector<ParticleSet>& sets, double t) {
    WallContacts total;
    if (walls_.empty()) return total;
    const std::vector<PlacedWall> placed = placeWalls(walls_, t);
    const bool onlyMarked = checkMarked_;
    checkMarked_ = false;
    for (std::size_t k = 0; k < sets.size(); ++k) {
        ParticleSet& s = sets[k];
        if (s.isWall()) continue;
        const std::size_t n = s.owned();
        const bool lagged = s.vxPrev.size() >= n;
        const char* marked = onlyMarked ? marked_[k].data() : nullptr;
        std::size_t stopped = 0, inside = 0;
#pragma omp parallel for schedule(static) reduction(+ : stopped, inside)
        for (std::size_t i = 0; i < n; ++i) {
            if (marked && !marked[i]) continue; // the drift took it where approach() found free
            const Vec3 x = s.position(i);
            const PlacedWall* in = wallAt(placed, x);
            if (!in) continue;
            const std::optional<Vec3> back = wayOut(placed, x);
            if (!back) {
                ++inside;
                continue;
            }
            ++stopped;
            const Vec3 step = *back - x;
            s.x[i] = back->x();
            s.y[i] = back->y();
            s.z[i] = back->z();
            if (const double length = step.norm(); length > 0.0) {
                const Vec3 normal = step / length;
                const Vec3 vWall = in->velocityAt(*back);
                removeInward(s.vx[i], s.vy[i], s.vz[i], normal, vWall);
                if (lagged) removeInward(s.vxPrev[i], s.vyPrev[i], s.vzPrev[i], normal, vWall);
            }
        }
        total.stopped += stopped;
        total.inside += inside;
    }
    return total;
}

std::size_t NoPenetration::approach(std::vector<ParticleSet>& sets, double dt, double t) {
    if (walls_.empty()) return 0;
    const std::vector<PlacedWall> placed = placeWalls(walls_, t);
    std::size_t turned = 0;
    marked_.resize(sets.size());
    for (std::size_t k = 0; k < sets.size(); ++k) {
        ParticleSet& s = sets[k];
        if (s.isWall()) continue;
        const std::size_t n = s.owned();
        std::vector<char>& marked = marked_[k];
        marked.resize(n); // grown, not shrunk: the time loop allocates only while a set grows
#pragma omp parallel for schedule(static) reduction(+ : turned)
        for (std::size_t i = 0; i < n; ++i) {
            // Where the drift takes it, in the drift's own arithmetic.
            const Vec3 next(s.x[i] + dt * (s.vx[i] + s.sx[i]), s.y[i] + dt * (s.vy[i] + s.sy[i]),
                            s.z[i] + dt * (s.vz[i] + s.sz[i]));
            const PlacedWall* in = wallAt(placed, next);
            marked[i] = in != nullptr;
            if (!in) continue;
            const std::optional<Vec3> out = wayOut(placed, next);
            if (!out) continue;
            const Vec3 step = *out - next;
            if (const double length = step.norm(); length > 0.0) {
                removeInward(s.vx[i], s.vy[i], s.vz[i], step / length, in->velocityAt(*out));
                ++turned;
            }
        }
    }
    checkMarked_ = true;
    return turned;
}

std::size_t NoPenetration::countInside(const std::vector<ParticleSet>& sets, double t) const {
    if (walls_.empty()) return 0;
    const std::vector<PlacedWall> placed = placeWalls(walls_, t);
    std::size_t inside = 0;
    for (const ParticleSet& s : sets) {
        if (s.isWall()) continue;
        const std::size_t n = s.owned();
#pragma omp parallel for schedule(static) reduction(+ : inside)
        for (std::size_t i = 0; i < n; ++i)
            if (wallAt(placed, s.position(i))) ++inside;
    }
    return inside;
}

} // namespace sph
