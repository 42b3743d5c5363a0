#include "boundary/WallVolume.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sph {

namespace {

/// The lattice cell along one axis that holds coordinate x: floor(x / dp).
std::int64_t cellOf(double x, double dp) {
    return static_cast<std::int64_t>(std::floor(x / dp));
}

/// Beyond this many cells from the origin along an axis a coordinate is refused (the keys and
/// the bitmap's indices would overflow); a case's domain is far smaller.
constexpr double maxCells = 1e15;

} // namespace

WallVolume::WallVolume(const std::vector<Vec3>& positions, double dp, int dim)
    : dp_(dp), dim_(dim) {
    if (positions.empty()) return;
    std::array<std::int64_t, 3> hi{};
    lo_ = {std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max(),
           std::numeric_limits<std::int64_t>::max()};
    hi = {std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::min(),
          std::numeric_limits<std::int64_t>::min()};
    for (const Vec3& x : positions)
        for (int a = 0; a < 3; ++a) {
            const double c = a < dim ? std::floor(x[a] / dp) : 0.0;
            if (!(std::abs(c) < maxCells))
                throw std::invalid_argument("a wall particle lies too far from the origin for "
                                            "its cell to be counted (" +
                                            std::to_string(x[a]) + " m)");
            lo_[a] = std::min(lo_[a], static_cast<std::int64_t>(c));
            hi[a] = std::max(hi[a], static_cast<std::int64_t>(c));
        }
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
        n_[a] = hi[a] - lo_[a] + 1;
        cells *= static_cast<double>(n_[a]);
    }
    // A bitmap while it costs at most 64 bits a particle (a tank's walls: a few bits each),
    // else the cells' keys (a wall of a few particles spread far apart).
    dense_ = cells <= 64.0 * static_cast<double>(positions.size()) + 4096.0;
    if (dense_) bits_.assign(static_cast<std::size_t>(cells) / 64 + 1, 0);
    for (const Vec3& x : positions) {
        const std::int64_t k =
            key(cellOf(x[0], dp), cellOf(x[1], dp), dim == 3 ? cellOf(x[2], dp) : 0);
        if (dense_)
            bits_[static_cast<std::size_t>(k) / 64] |= std::uint64_t{1} << (k % 64);
        else
            sparse_.insert(k);
    }
}

std::int64_t WallVolume::key(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return ((k - lo_[2]) * n_[1] + (j - lo_[1])) * n_[0] + (i - lo_[0]);
}

bool WallVolume::occupied(std::int64_t i, std::int64_t j, std::int64_t k) const {
    if (i < lo_[0] || j < lo_[1] || k < lo_[2] || i >= lo_[0] + n_[0] || j >= lo_[1] + n_[1] ||
        k >= lo_[2] + n_[2])
        return false;
    const std::int64_t c = key(i, j, k);
    return dense_ ? (bits_[static_cast<std::size_t>(c) / 64] >> (c % 64)) & 1u
                  : sparse_.count(c) != 0;
}

bool WallVolume::contains(const Vec3& x) const {
    if (n_[0] == 0) return false;
    // Outside the box of cells (or not a finite number): not inside; only then the cell index.
    std::array<std::int64_t, 3> c{};
    for (int a = 0; a < dim_; ++a) {
        const double f = std::floor(x[a] / dp_);
        if (!(f >= static_cast<double>(lo_[a]) && f < static_cast<double>(lo_[a] + n_[a])))
            return false;
        c[a] = static_cast<std::int64_t>(f);
    }
    return occupied(c[0], c[1], c[2]);
}

std::optional<Vec3> WallVolume::nearestOutside(const Vec3& x, int reach) const {
    std::array<std::int64_t, 3> c{};
    for (int a = 0; a < 3; ++a) c[a] = a < dim_ ? cellOf(x[a], dp_) : 0;
    // A hair inside the free cell: a millionth of a spacing from its faces.
    const double hair = 1e-6 * dp_;
    std::optional<Vec3> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    const std::int64_t rz = dim_ == 3 ? reach : 0;
    for (std::int64_t dk = -rz; dk <= rz; ++dk)
        for (std::int64_t dj = -reach; dj <= reach; ++dj)
            for (std::int64_t di = -reach; di <= reach; ++di) {
                const std::array<std::int64_t, 3> n = {c[0] + di, c[1] + dj, c[2] + dk};
                if (occupied(n[0], n[1], n[2])) continue;
                // The cell's nearest point: x itself along the axes where x lies within the
                // cell's extent (a tangential coordinate stays bit for bit), else the face a
                // hair inside; the hair along every axis where the first lies in a wall's cell
                // (x on a face between this cell and one of the wall's).
                Vec3 p = x, q = x;
                for (int a = 0; a < dim_; ++a) {
                    const double lo = static_cast<double>(n[a]) * dp_;
                    q[a] = std::clamp(x[a], lo + hair, lo + dp_ - hair);
                    if (x[a] < lo || x[a] > lo + dp_) p[a] = q[a];
                }
                if (contains(p)) p = q;
                const double d = (p - x).squaredNorm();
                if (d < bestDistance) {
                    bestDistance = d;
                    best = p;
                }
            }
    return best;
}

std::size_t WallVolume::bytes() const {
    return bits_.capacity() * sizeof(std::uint64_t) + sparse_.size() * 3 * sizeof(std::int64_t);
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

    PlacedWall(const WallBody& w, double t) : wall(w) {
        velocity = w.velocity;
        if (!w.motion) return;
        const RigidPose pose = w.motion->pose(t);
        R = w.motion->rotation(pose);
        origin = w.motion->origin();
        shift = origin + pose.displacement;
        velocity = pose.velocity;
        omega = pose.angularVelocity * w.motion->axis();
    }
    Vec3 toBody(const Vec3& x) const {
        return wall.motion ? Vec3(origin + R.transpose() * (x - shift)) : x;
    }
    Vec3 fromBody(const Vec3& x0) const {
        return wall.motion ? Vec3(shift + R * (x0 - origin)) : x0;
    }
    Vec3 velocityAt(const Vec3& x) const {
        return wall.motion ? Vec3(velocity + omega.cross(x - shift)) : velocity;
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

} // namespace

WallContacts NoPenetration::apply(std::vector<ParticleSet>& sets, double t) const {
    WallContacts total;
    if (walls_.empty()) return total;
    std::vector<PlacedWall> placed;
    placed.reserve(walls_.size());
    for (const WallBody& w : walls_) placed.emplace_back(w, t);
    for (ParticleSet& s : sets) {
        if (s.isWall()) continue;
        const std::size_t n = s.owned();
        const bool lagged = s.vxPrev.size() >= n;
        std::size_t stopped = 0, inside = 0;
#pragma omp parallel for schedule(static) reduction(+ : stopped, inside)
        for (std::size_t i = 0; i < n; ++i) {
            // A particle at a corner of two walls may be put out of one into the other: a few
            // rounds over the walls, each round only while it is inside one.
            bool moved = false, stuck = false;
            for (int round = 0; round < 3; ++round) {
                bool again = false;
                for (const PlacedWall& w : placed) {
                    const Vec3 x = s.position(i);
                    const Vec3 x0 = w.toBody(x);
                    if (!w.wall.volume.contains(x0)) continue;
                    const std::optional<Vec3> out = w.wall.volume.nearestOutside(x0, reach);
                    if (!out) {
                        stuck = true;
                        continue;
                    }
                    const Vec3 back = w.fromBody(*out);
                    const Vec3 step = back - x;
                    const double length = step.norm();
                    s.x[i] = back.x();
                    s.y[i] = back.y();
                    s.z[i] = back.z();
                    if (length > 0.0) {
                        const Vec3 normal = step / length;
                        const Vec3 vWall = w.velocityAt(back);
                        removeInward(s.vx[i], s.vy[i], s.vz[i], normal, vWall);
                        if (lagged)
                            removeInward(s.vxPrev[i], s.vyPrev[i], s.vzPrev[i], normal, vWall);
                    }
                    moved = again = true;
                }
                if (!again) break;
            }
            if (moved) ++stopped;
            if (stuck) ++inside;
        }
        total.stopped += stopped;
        total.inside += inside;
    }
    return total;
}

std::size_t NoPenetration::countInside(const std::vector<ParticleSet>& sets, double t) const {
    if (walls_.empty()) return 0;
    std::vector<PlacedWall> placed;
    placed.reserve(walls_.size());
    for (const WallBody& w : walls_) placed.emplace_back(w, t);
    std::size_t inside = 0;
    for (const ParticleSet& s : sets) {
        if (s.isWall()) continue;
        const std::size_t n = s.owned();
#pragma omp parallel for schedule(static) reduction(+ : inside)
        for (std::size_t i = 0; i < n; ++i)
            for (const PlacedWall& w : placed)
                if (w.wall.volume.contains(w.toBody(s.position(i)))) {
                    ++inside;
                    break;
                }
    }
    return inside;
}

} // namespace sph
