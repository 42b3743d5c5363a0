#pragma once
// No fluid inside a wall (system/sphSchemes.yaml `noPenetration`, on by default).
//
// A wall's volume is the union of the cubes of side dp around its particles (the lattice of
// geometry/Region.hpp: a particle at (i + 1/2) dp stands for the cell [i dp, (i + 1) dp]) and
// of the solids of its box and boxWalls shapes and of its closed surfaces (an obstacle's
// inside, a container's outside, geometry/SurfaceSolid.hpp), taken at t = 0 and carried along
// by the wall's rigid motion. Its boundary is the wall's surface: a box tank's faces, a box
// obstacle's and a closed surface's exactly where the cubes fall short of them (a baffle's, as
// its particles make them, to within dp/2: the lattice's staircase).
//
// The kinematic no-penetration condition, with n the direction from a point inside to the
// nearest point outside every wall (among the cells within two of its own, and the solids'
// faces) and v_wall the wall's velocity there:
//   before the drift (symplecticEuler, approach()): a particle whose drift would end inside
//     loses its velocity into the wall, v <- v - min(0, (v - v_wall) . n) n, so that its
//     density rate, taken next, is not that of going in;
//   after the drift (apply()): a particle still inside goes to the nearest point outside,
//     x <- x_out, and loses its velocity into the wall the same way (for verlet, its velocity
//     a step back too).
// A free-slip, inelastic contact. Mass and density stay: nothing is lost; the momentum taken
// out is the wall's reaction to the contact. The Adami pressure keeps the fluid off the walls;
// this stops what gets past it in a violent impact, which one drift (some 0.05 dp at the
// acoustic time step) takes only a little way in, so that the way back is short and across
// the face it crossed.
//
// Cost: a bit of a bitmap looked up for each fluid particle, wall and step (a wall of N
// particles: some bits each in the blocks of 8^3 cells its particles lie in, 4 bytes a block
// of its bounding box, or a hash set when that box is mostly empty), twice with symplecticEuler;
// the search for the way out only for a particle found inside or going in. About 2 % of a step
// (docs/validation.md).

#include "core/Vector.hpp"
#include "geometry/Shapes.hpp"
#include "geometry/SurfaceSolid.hpp"
#include "motion/RigidBody.hpp"
#include "motion/RigidMotion.hpp"
#include "parallel/Communicator.hpp"
#include "particles/ParticleSet.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <unordered_set>
#include <utility>
#include <vector>

namespace sph {

/// Cubes of side dp on one lattice: cell (i, j, k) is [(i + o) dp, (i + 1 + o) dp] along each
/// axis, o the lattice's offset (0 for the case's lattice, whose points are at (i + 1/2) dp).
class LatticeCells {
public:
    /// The cells centred on `centres` (those `take` takes, by index; none: all), all on the
    /// lattice of offset `offset` (in spacings). `comm`: the wall's particles lie on several
    /// processes, the centres taken this one's (each particle on one): the cells of all of
    /// them, the same on every process (collective).
    LatticeCells(const std::vector<Vec3>& centres, const Vec3& offset, double dp, int dim,
                 const Communicator* comm = nullptr,
                 const std::function<bool(std::size_t)>& take = {});

    const Vec3& offset() const { return offset_; }
    bool contains(const Vec3& x) const;
    /// Each free cell within `reach` cells of x's, its nearest point to x: fn(point), the point
    /// x itself along the axes where x lies within the cell, else a hair inside the face.
    template <class Fn> void forEachFreeNear(const Vec3& x, int reach, Fn&& fn) const;
    /// The nearest point to x of the cells within one of x's (x itself when its own is one).
    std::optional<Vec3> nearestOccupied(const Vec3& x) const;
    std::size_t bytes() const;

private:
    bool occupied(const std::array<std::int64_t, 3>& c) const;
    /// The cell at `r` from the box's first (lo_) is one of them.
    bool holds(const std::array<std::int64_t, 3>& r) const;
    /// Dense: the block of the cell at r from lo_, and the word and bit of it (in a block
    /// that holds a cell).
    std::size_t blockOf(const std::array<std::int64_t, 3>& r) const;
    std::pair<std::size_t, unsigned> bitOf(const std::array<std::int64_t, 3>& r) const;
    std::int64_t key(const std::array<std::int64_t, 3>& c) const;
    /// The cell of x along axis a, as a real number (floor(x / dp - offset)).
    double cellCoordinate(const Vec3& x, int a) const;
    Vec3 offset_;
    double dp_, invDp_;
    int dim_;
    std::array<std::int64_t, 3> lo_{}, n_{}; // the cells' bounding box: lo_ .. lo_ + n_ - 1
    bool dense_ = true;
    // Dense: the box in blocks of blockSide^dim cells; a block that holds a cell has its
    // number + 1 in block_ (0: none) and wordsPerBlock_ words of bits_, a bit a cell. A tank's
    // walls hold a shell of blocks: some bits a wall particle and 4 bytes a block of the box
    // (a bitmap of the whole box took a bit a cell of it, the water's space included).
    static constexpr std::int64_t blockSide = 8;
    std::array<std::int64_t, 3> blocks_{1, 1, 1};
    std::vector<std::uint32_t> block_;
    int wordsPerBlock_ = 1;
    std::vector<std::uint64_t> bits_;
    std::unordered_set<std::int64_t> sparse_; // else: the keys of the cells
};

/// What a wall stands for, in its frame at t = 0: the cubes of its particles, one LatticeCells
/// for each lattice they lie on (boxWalls lays the layers beyond a box's max faces from the
/// faces, so a box whose sides are not multiples of dp has its walls on up to eight lattices;
/// a wall read from a file whose particles lie on more than eight is taken on the case's
/// lattice), and the solids of its box-shaped parts (geometry/Shapes.hpp's WallSolid), whose
/// faces are the geometry's where the lattice's cubes fall short of them or leave a slot (the
/// corner of two walls of a box whose sides are not multiples of dp).
class WallVolume {
public:
    WallVolume(const std::vector<Vec3>& positions, const std::vector<WallSolid>& solids, double dp,
               int dim, std::vector<std::shared_ptr<const SurfaceSolid>> surfaces = {});
    /// The volume of a wall read in parts (a parallel run): `positions` what this process
    /// read of it, `index` each one's in the set, `own` whether it is this process's (each of
    /// the wall's particles one process's). The same volume on every process, and the serial
    /// run's, with the lattices in the order their particles first appear in the set
    /// (collective).
    WallVolume(const std::vector<Vec3>& positions, const std::vector<std::int64_t>& index,
               const std::function<bool(const Vec3&)>& own, const std::vector<WallSolid>& solids,
               double dp, int dim, std::vector<std::shared_ptr<const SurfaceSolid>> surfaces,
               const Communicator& comm);

    /// Whether the point (in the frame of t = 0) lies in one of the cubes or solids.
    bool contains(const Vec3& x) const;
    /// The point nearest x that lies in none of the cubes, among the cells within `reach` of
    /// x's on each lattice (never on a face); none when there is none within reach.
    std::optional<Vec3> nearestOutside(const Vec3& x, int reach) const;
    /// The candidates for it: fn(point) for the nearest point of every free cell within reach
    /// on each lattice and every way out of each solid (some of them in other cubes).
    template <class Fn> void forEachWayOut(const Vec3& x, int reach, Fn&& fn) const;
    /// The nearest point of the wall's surface to x: the nearest point outside when x is
    /// inside (its distance negative), else the nearest point of the cubes within a spacing
    /// (the solids' faces are the cubes' there, to within dp/2 for a baffle); none when none.
    struct Surface {
        Vec3 point;
        double distance; ///< signed: negative inside
    };
    std::optional<Surface> nearestSurface(const Vec3& x) const;
    /// The memory the cells take [bytes].
    std::size_t bytes() const;
    std::size_t lattices() const { return cells_.size(); }

    /// Most lattices a wall's particles may lie on before they are taken on the case's.
    static constexpr std::size_t maxLattices = 8;

private:
    std::vector<LatticeCells> cells_;
    std::vector<WallSolid> solids_;
    std::vector<std::shared_ptr<const SurfaceSolid>> surfaces_;
    double dp_;
    int dim_;
};

/// A wall whose volume the fluid must stay out of, and how it moves.
struct WallBody {
    std::shared_ptr<const WallVolume> volume;
    const RigidMotion* motion = nullptr; ///< none: fixed
    Vec3 velocity = Vec3::Zero();        ///< a fixed wall's own velocity (a sliding lid)
    const RigidBody* body = nullptr;     ///< moved by the fluid (then no motion): where it is now
};

/// What the condition did in one step.
struct WallContacts {
    std::size_t stopped = 0; ///< fluid particles put back outside a wall
    std::size_t inside = 0;  ///< found inside with no way out within reach: left where they are
};

/// A wall that a rigid body's particle, a sphere of diameter dp, overlaps (motion/Contact.hpp).
struct WallTouch {
    std::size_t particle; ///< the index in the list of centres
    double overlap;       ///< dp/2 less the centre's signed distance to the wall's surface
    Vec3 normal;          ///< out of the wall, towards the centre
    Vec3 point;           ///< the wall's surface point nearest the centre
    Vec3 velocity;        ///< the wall's there
};

/// The walls' volumes and the condition on the fluid.
class NoPenetration {
public:
    NoPenetration() = default;
    explicit NoPenetration(std::vector<WallBody> walls) : walls_(std::move(walls)) {}

    bool empty() const { return walls_.empty(); }
    /// Put every owned fluid particle that is inside a wall at time t back outside it. Right
    /// after approach() and a drift, only the particles whose drift approach() found going
    /// into a wall are looked at: the others landed where it found no wall.
    WallContacts apply(std::vector<ParticleSet>& sets, double t);
    /// Before a drift of dt that would take a fluid particle into a wall where it is at t (the
    /// end of the drift), remove its velocity into the wall (relative to the wall's), so that
    /// its density rate and its drift do not carry it in; how many. apply() after the drift
    /// catches what this does not (a shift, a corner).
    std::size_t approach(std::vector<ParticleSet>& sets, double dt, double t);
    /// The owned fluid particles inside a wall at time t.
    std::size_t countInside(const std::vector<ParticleSet>& sets, double t) const;
    /// The walls but `self` that the spheres of diameter dp at `centres` overlap at time t, in
    /// the order of the centres and then of the walls, into `found` (its storage kept).
    void touches(const std::vector<Vec3>& centres, double dp, double t, const RigidBody* self,
                 std::vector<WallTouch>& found) const;

    /// Cells around a particle's own searched for the way out.
    static constexpr int reach = 2;

private:
    std::vector<WallBody> walls_;
    std::vector<std::vector<char>> marked_; // per set: approach() found its drift going in
    bool checkMarked_ = false;              // apply() next looks at the marked ones only
};

} // namespace sph
