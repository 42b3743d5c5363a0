#pragma once
// No fluid inside a wall (system/sphSchemes.yaml `noPenetration`, on by default).
//
// A wall's volume is the union of its particles' lattice cells: the cube of side dp around each
// particle (geometry/Region.hpp's lattice: a particle at (i + 1/2) dp stands for the cell
// [i dp, (i + 1) dp]), taken at t = 0 and carried along by the wall's rigid motion. Its boundary
// is the wall's surface as its particles make it: a box tank's faces and a lattice-aligned
// obstacle's exactly, a surface's to within dp/2 (the lattice's staircase).
//
// The kinematic no-penetration condition, after every drift: a fluid particle whose centre is
// inside a wall's volume goes back to the nearest point outside it (among the cells within two
// of its own), and the part of its velocity into the wall, relative to the wall's own velocity
// there, is removed:
//   x_out = the nearest point outside,   n = (x_out - x) / |x_out - x|,   x <- x_out,
//   v <- v - min(0, (v - v_wall) . n) n              (a free-slip, inelastic contact),
// and the same for the leapfrog's velocity a step back (verlet). Its mass and density stay:
// nothing is lost; the momentum taken out is the wall's reaction to the contact. The Adami
// pressure keeps the fluid off the walls; this stops only what gets past it in a violent
// impact, which one drift (some 0.05 dp at the acoustic time step) takes only a little way in,
// so that the way back is short and across the face it crossed.
//
// Cost: one bit of a bitmap of the wall's cells looked up for each fluid particle, wall and
// step (a wall of N particles: N bits over its bounding box of cells, or a hash set when that
// box is mostly empty); the search for the way out only for a particle found inside.

#include "core/Vector.hpp"
#include "motion/RigidMotion.hpp"
#include "particles/ParticleSet.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <unordered_set>
#include <vector>

namespace sph {

/// The cells a wall's particles stand for, in its frame at t = 0.
class WallVolume {
public:
    /// The cells of `positions` (a wall's particles at t = 0) on the lattice of spacing dp.
    WallVolume(const std::vector<Vec3>& positions, double dp, int dim);

    /// Whether the point (in the frame of t = 0) lies in one of the cells.
    bool contains(const Vec3& x) const;
    /// The point nearest x that lies in none of the cells, among the cells within `reach` cells
    /// of x's (a hair inside that cell, never on a face); none when all of them are the wall's.
    std::optional<Vec3> nearestOutside(const Vec3& x, int reach) const;
    /// The memory the cells take [bytes].
    std::size_t bytes() const;

private:
    bool occupied(std::int64_t i, std::int64_t j, std::int64_t k) const;
    std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k) const;
    double dp_;
    int dim_;
    std::array<std::int64_t, 3> lo_{}, n_{}; // the cells' bounding box: lo_ .. lo_ + n_ - 1
    bool dense_ = true;
    std::vector<std::uint64_t> bits_;         // dense: one bit a cell of the box
    std::unordered_set<std::int64_t> sparse_; // else: the keys of the cells
};

/// A wall whose volume the fluid must stay out of, and how it moves.
struct WallBody {
    WallVolume volume;
    const RigidMotion* motion = nullptr; ///< none: fixed
    Vec3 velocity = Vec3::Zero();        ///< a fixed wall's own velocity (a sliding lid)
};

/// What the condition did in one step.
struct WallContacts {
    std::size_t stopped = 0; ///< fluid particles put back outside a wall
    std::size_t inside = 0;  ///< found inside with no way out within reach: left where they are
};

/// The walls' volumes and the condition on the fluid.
class NoPenetration {
public:
    NoPenetration() = default;
    explicit NoPenetration(std::vector<WallBody> walls) : walls_(std::move(walls)) {}

    bool empty() const { return walls_.empty(); }
    /// Put every owned fluid particle that is inside a wall at time t back outside it.
    WallContacts apply(std::vector<ParticleSet>& sets, double t) const;
    /// The owned fluid particles inside a wall at time t.
    std::size_t countInside(const std::vector<ParticleSet>& sets, double t) const;

    /// Cells around a particle's own searched for the way out.
    static constexpr int reach = 2;

private:
    std::vector<WallBody> walls_;
};

} // namespace sph
