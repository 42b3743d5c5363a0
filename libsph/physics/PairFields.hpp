#pragma once
// Single-precision copies of what a pair sweep gathers from its target sets, made once per
// sweep (one pass over the targets' particles) so that the sweep's gathers, one per neighbour
// and field, move half the bytes with twice the vector lanes of double precision.
//
// What keeps single precision from costing accuracy:
// - a position is kept as the tile it lies in (cubes of one support radius h, their indices
//   along each axis modulo 1024 packed in one int) and its float offset within that tile:
//   x_ij = (offset_i - offset_j) + (tile_i - tile_j) h, neighbours' tiles differing by at most
//   one. x_ij then keeps about 1e-7 of the support radius wherever the particles are (a float
//   of x itself keeps 1e-7 of the distance from the origin: 1e-3 of a spacing 10^4 spacings
//   away), at the cost of one more gather (the tile) per pair;
// - densities are stored as rho - rho0, so that the density differences of the diffusion term
//   keep their digits (rho itself would lose four of them);
// - each particle's sums come back to double, and everything the time integration holds
//   (positions, velocities, densities) stays double.

#include "physics/Interaction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sph {

/// A position as its tile and its offset in the tile.
struct TiledPosition {
    float x, y, z;     ///< the offset from the tile's lower corner
    std::int32_t tile; ///< the tile's indices along x, y, z, modulo 1024, 10 bits each

    TiledPosition(double px, double py, double pz, double tileSize, double invTileSize) {
        const double tx = tileOf(px, invTileSize), ty = tileOf(py, invTileSize),
                     tz = tileOf(pz, invTileSize);
        x = static_cast<float>(px - tx * tileSize);
        y = static_cast<float>(py - ty * tileSize);
        z = static_cast<float>(pz - tz * tileSize);
        tile = static_cast<std::int32_t>(bits(tx) | bits(ty) << 10 | bits(tz) << 20);
    }
    /// The tile index, kept within +-2^40 so that it converts to an integer (a fluid particle
    /// that far out has left the domain's box, and been removed, before any sweep).
    static double tileOf(double p, double invTileSize) {
        return std::clamp(std::floor(p * invTileSize), -0x1p40, 0x1p40);
    }
    static std::uint32_t bits(double t) {
        return static_cast<std::uint32_t>(static_cast<std::int64_t>(t) & 1023);
    }
};

/// tile_i - tile_j along the axis whose bits start at `shift`: the 10-bit difference,
/// sign-extended (neighbours' tiles differ by -1, 0 or 1).
inline float tileDifference(std::int32_t a, std::int32_t b, int shift) {
    const std::uint32_t d =
        (static_cast<std::uint32_t>(a) >> shift) - (static_cast<std::uint32_t>(b) >> shift);
    return static_cast<float>(static_cast<std::int32_t>(d << 22) >> 22);
}

/// What one target set shows a pair sweep, in float: positions (tile and offset), then up to
/// six fields of the sweep's own.
struct PairFields {
    std::vector<float> x, y, z;
    std::vector<std::int32_t> tile;
    std::vector<float> f[6];
};

/// The storage of the single-precision copies, one PairFields per target of a query set, kept
/// from sweep to sweep (the time loop does not allocate once it has grown to fit).
class PairScratch {
public:
    /// Tiles of `tileSize`: the support radius, so that neighbours lie in adjacent tiles.
    explicit PairScratch(double tileSize) : tileSize_(tileSize), invTileSize_(1.0 / tileSize) {}

    /// Room for `n` targets' copies.
    std::vector<PairFields>& forTargets(std::size_t n) {
        if (targets_.size() < n) targets_.resize(n);
        return targets_;
    }
    std::vector<PairFields>& targets() { return targets_; }
    TiledPosition position(const ParticleSet& s, std::size_t i) const {
        return {s.x[i], s.y[i], s.z[i], tileSize_, invTileSize_};
    }
    double tileSize() const { return tileSize_; }

private:
    double tileSize_, invTileSize_;
    std::vector<PairFields> targets_;
};

/// What a pair loop reads of one target's copies, as plain pointers (so that it vectorises).
struct PairPositions {
    const float *x, *y, *z;
    const std::int32_t* tile;
    float tileSize;
    explicit PairPositions(const PairFields& c, double tileSize)
        : x(c.x.data()), y(c.y.data()), z(c.z.data()), tile(c.tile.data()),
          tileSize(static_cast<float>(tileSize)) {}
    /// x_ij = x_i - x_j from particle i's tiled position.
    float dx(const TiledPosition& i, std::uint32_t j) const {
        return (i.x - x[j]) + tileDifference(i.tile, tile[j], 0) * tileSize;
    }
    float dy(const TiledPosition& i, std::uint32_t j) const {
        return (i.y - y[j]) + tileDifference(i.tile, tile[j], 10) * tileSize;
    }
    float dz(const TiledPosition& i, std::uint32_t j) const {
        return (i.z - z[j]) + tileDifference(i.tile, tile[j], 20) * tileSize;
    }
};

/// Copy the positions of every target of `with` into `scratch`, and the fields that
/// `field(k, j, values)` gives for target k's particle j into f[0 .. nFields). Run inside a
/// parallel region (an `omp for` over each target's particles, then a barrier).
template <class Field>
void copyPairFields(const std::vector<Interaction>& with, PairScratch& scratch, int nFields,
                    Field&& field) {
    std::vector<PairFields>& copies = scratch.targets();
    for (std::size_t k = 0; k < with.size(); ++k) {
        const ParticleSet& t = with[k].target;
        PairFields& c = copies[k];
        const std::size_t n = t.size();
#pragma omp single
        {
            for (std::vector<float>* v : {&c.x, &c.y, &c.z}) v->resize(n);
            c.tile.resize(n);
            for (int a = 0; a < nFields; ++a) c.f[a].resize(n);
        }
#pragma omp for schedule(static)
        for (std::size_t j = 0; j < n; ++j) {
            const TiledPosition x = scratch.position(t, j);
            c.x[j] = x.x;
            c.y[j] = x.y;
            c.z[j] = x.z;
            c.tile[j] = x.tile;
            float values[6];
            field(k, j, values);
            for (int a = 0; a < nFields; ++a) c.f[a][j] = values[a];
        }
    }
}

} // namespace sph
