// A process of a parallel run reads only its part of the case (ReadLimits::keep): every
// particle is made, counted and bounded, and only those it keeps are stored, with their index
// in the set; a moving wall or one with a surface shape is read whole (readWhole). What it
// keeps is the whole read's, point for point: the parallel tests then check that the runs are
// bitwise the serial ones.

#include "case/CaseConfig.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace sph {
namespace {

/// The particles `keep` takes, read whole and in a part, compared.
void expectThePartOfTheWhole(const std::filesystem::path& dir, const ParticleSelection& keep) {
    const CaseConfig whole = readCase(dir);
    ReadLimits limits;
    limits.keep = keep;
    const CaseConfig part = readCase(dir, limits);
    ASSERT_EQ(part.sets.size(), whole.sets.size());
    for (std::size_t s = 0; s < whole.sets.size(); ++s) {
        const ParticleSetSpec& w = whole.sets[s];
        const ParticleSetSpec& p = part.sets[s];
        SCOPED_TRACE(w.name);
        EXPECT_EQ(p.count(), w.count());
        EXPECT_EQ(p.readWhole, w.readWhole);
        if (w.readWhole) {
            EXPECT_FALSE(p.part) << "a wall set read whole";
            EXPECT_EQ(p.positions, w.positions);
            continue;
        }
        ASSERT_TRUE(p.part);
        std::vector<Vec3> kept;
        std::vector<std::int64_t> index;
        Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
        for (std::size_t i = 0; i < w.positions.size(); ++i) {
            lo = lo.cwiseMin(w.positions[i]);
            hi = hi.cwiseMax(w.positions[i]);
            if (keep(w, static_cast<std::int64_t>(i), w.positions[i])) {
                kept.push_back(w.positions[i]);
                index.push_back(static_cast<std::int64_t>(i));
            }
        }
        EXPECT_GT(kept.size(), 0u);
        EXPECT_LT(kept.size(), w.positions.size());
        EXPECT_EQ(p.positions, kept);
        EXPECT_EQ(p.part->index, index);
        EXPECT_EQ(p.part->lo, lo);
        EXPECT_EQ(p.part->hi, hi);
        Vec3 a = Vec3::Constant(std::numeric_limits<double>::max()), b = -a;
        p.addBounds(a, b);
        EXPECT_EQ(a, lo);
        EXPECT_EQ(b, hi);
    }
}

TEST(CaseReadingParts, EveryThirdParticleOfABoxAndOfAFill) {
    // damBreak: a box of water; sloshingTank2D: a fill of an STL surface up to a level.
    const auto third = [](const ParticleSetSpec&, std::int64_t i, const Vec3&) {
        return i % 3 == 1;
    };
    expectThePartOfTheWhole(SPH_SOURCE_DIR "/tutorials/damBreak", third);
    expectThePartOfTheWhole(SPH_SOURCE_DIR "/tutorials/sloshingTank2D", third);
}

TEST(CaseReadingParts, AWallThatStandsStillIsReadInPartsAMovingOneOrASurfaceWhole) {
    // damBreak's and damBreak3D's tanks (boxWalls) stand still; damBreak3D's obstacle is an
    // STL surface; sloshingTank2D's tank is one, and moves.
    const std::vector<std::pair<std::string, std::vector<std::string>>> wholeWalls = {
        {"damBreak", {}}, {"damBreak3D", {"obstacle"}}, {"sloshingTank2D", {"tank"}}};
    for (const auto& [tutorial, whole] : wholeWalls) {
        const CaseConfig c =
            readCase(std::filesystem::path(SPH_SOURCE_DIR "/tutorials") / tutorial);
        for (const ParticleSetSpec& s : c.sets)
            EXPECT_EQ(s.readWhole, std::find(whole.begin(), whole.end(), s.name) != whole.end())
                << tutorial << " " << s.name;
    }
    const auto half = [](const ParticleSetSpec&, std::int64_t, const Vec3& x) {
        return x.y() < 0.5;
    };
    expectThePartOfTheWhole(SPH_SOURCE_DIR "/tutorials/damBreak3D", half);
}

TEST(CaseReadingParts, TheParticlesInABoxOfAFill) {
    const auto box = [](const ParticleSetSpec&, std::int64_t, const Vec3& x) {
        return x.x() >= -5.0 && x.x() < 7.5 && x.y() < -4.0;
    };
    expectThePartOfTheWhole(SPH_SOURCE_DIR "/tutorials/sloshingTank2D", box);
}

} // namespace
} // namespace sph
