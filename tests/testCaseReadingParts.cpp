// A process of a parallel run reads only its part of the case's fluid (ReadLimits::keep):
// every particle is made, counted and bounded, and only those it keeps are stored, with their
// index in the set; wall sets are read whole. What it keeps is the whole read's, point for
// point: the parallel tests then check that the runs are bitwise the serial ones.

#include "case/CaseConfig.hpp"

#include <gtest/gtest.h>
#include <limits>

namespace sph {
namespace {

/// The fluid particles `keep` takes, read whole and in a part, compared.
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
        if (w.kind == ParticleKind::wall) {
            EXPECT_FALSE(p.part) << "a wall set is read whole";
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

TEST(CaseReadingParts, TheParticlesInABoxOfAFill) {
    const auto box = [](const ParticleSetSpec&, std::int64_t, const Vec3& x) {
        return x.x() >= -5.0 && x.x() < 7.5 && x.y() < -4.0;
    };
    expectThePartOfTheWhole(SPH_SOURCE_DIR "/tutorials/sloshingTank2D", box);
}

} // namespace
} // namespace sph
