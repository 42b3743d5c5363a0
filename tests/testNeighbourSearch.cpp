// The cell-list neighbour search returns exactly the brute-force neighbour sets, on random
// points, in 2D and 3D, between two different sets, with points far outside the initial box.

#include "neighbors/CellList.hpp"
#include "neighbors/NeighbourList.hpp"

#include <gtest/gtest.h>
#include <map>
#include <random>
#include <set>

using namespace sph;

namespace {

ParticleSet randomSet(const std::string& name, int n, int dim, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.2, 1.0);
    ParticleSet s(name, ParticleKind::fluid);
    for (int i = 0; i < n; ++i) {
        Vec3 x(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
        s.add(x, Vec3::Zero(), 1.0, 1.0, i);
    }
    // Points far outside the box the others fill, and a cluster sharing one cell.
    s.add(Vec3(57.3, -12.0, dim == 3 ? 3.0 : 0.0), Vec3::Zero(), 1.0, 1.0, n);
    s.add(Vec3(57.35, -12.01, dim == 3 ? 3.02 : 0.0), Vec3::Zero(), 1.0, 1.0, n + 1);
    s.add(Vec3(-1e4, 2e4, 0.0), Vec3::Zero(), 1.0, 1.0, n + 2);
    return s;
}

using PairSet = std::set<std::pair<std::int64_t, std::int64_t>>;

PairSet bruteForce(const ParticleSet& q, const ParticleSet& t, double h) {
    PairSet pairs;
    for (std::size_t i = 0; i < q.size(); ++i)
        for (std::size_t j = 0; j < t.size(); ++j)
            if ((q.position(i) - t.position(j)).squaredNorm() < h * h)
                pairs.insert({q.id[i], t.id[j]});
    return pairs;
}

// Both sets binned on one grid, as the solver does, with cells of h/2 (searched 2 cells out).
PairSet cellList(ParticleSet& q, ParticleSet& t, double h, int dim) {
    Vec3 lo = Vec3::Constant(1e30), hi = -lo;
    for (const ParticleSet* s : {&q, &t})
        for (std::size_t i = 0; i < s->size(); ++i) {
            lo = lo.cwiseMin(s->position(i));
            hi = hi.cwiseMax(s->position(i));
        }
    // Few cells allowed: the points far outside make the grid coarsen, which must stay exact.
    const CellGrid grid(lo, hi, 0.5 * h, dim, 20000);
    CellList qc, tc;
    qc.sortAndBuild(q, grid);
    tc.build(t, grid);
    NeighbourLists lists;
    lists.build(q, {&tc}, h);
    const Neighbourhood nb(q, t, lists, 0);
    PairSet pairs;
    for (std::size_t i = 0; i < q.size(); ++i)
        nb.forEach(i, [&](std::uint32_t j, double dx, double dy, double dz, double r) {
            EXPECT_NEAR(dx, q.x[i] - t.x[j], 1e-15);
            EXPECT_NEAR(dy, q.y[i] - t.y[j], 1e-15);
            EXPECT_NEAR(dz, q.z[i] - t.z[j], 1e-15);
            EXPECT_NEAR(r * r, dx * dx + dy * dy + dz * dz, 1e-14);
            EXPECT_TRUE(pairs.insert({q.id[i], t.id[j]}).second) << "a neighbour visited twice";
        });
    return pairs;
}

class NeighbourSearch : public ::testing::TestWithParam<int> {};

TEST_P(NeighbourSearch, MatchesBruteForceWithinOneSet) {
    const int dim = GetParam();
    ParticleSet a = randomSet("a", 3000, dim, 7);
    const double h = dim == 3 ? 0.13 : 0.061;
    const PairSet expected = bruteForce(a, a, h);
    ASSERT_GT(expected.size(), 3 * a.size()) << "the test should have real neighbours";
    EXPECT_EQ(cellList(a, a, h, dim), expected);
}

TEST_P(NeighbourSearch, MatchesBruteForceBetweenSets) {
    const int dim = GetParam();
    ParticleSet a = randomSet("a", 2000, dim, 11);
    ParticleSet b = randomSet("b", 1500, dim, 13);
    const double h = 0.083;
    const PairSet expected = bruteForce(a, b, h);
    EXPECT_EQ(cellList(a, b, h, dim), expected);
}

TEST_P(NeighbourSearch, SortingKeepsEveryParticleAndItsFields) {
    const int dim = GetParam();
    ParticleSet a = randomSet("a", 500, dim, 17);
    std::map<std::int64_t, Vec3> before;
    for (std::size_t i = 0; i < a.size(); ++i) before[a.id[i]] = a.position(i);
    CellList c;
    c.sortAndBuild(a, 0.05, dim);
    ASSERT_EQ(a.size(), before.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.position(i), before.at(a.id[i]));
    // Sorted: cell numbers ascend along the arrays, ids within a cell, and the binned order is
    // the memory order.
    const CellGrid& g = c.grid();
    for (std::size_t i = 1; i < a.size(); ++i) {
        const auto prev = g.indexOf(a.x[i - 1], a.y[i - 1], a.z[i - 1]);
        const auto cell = g.indexOf(a.x[i], a.y[i], a.z[i]);
        EXPECT_TRUE(prev < cell || (prev == cell && a.id[i - 1] < a.id[i])) << i;
    }
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(c.order()[k], k);
}

TEST_P(NeighbourSearch, PointQueriesMatchBruteForce) {
    const int dim = GetParam();
    ParticleSet a = randomSet("a", 2000, dim, 19);
    const double h = dim == 3 ? 0.13 : 0.061;
    CellList cells;
    cells.sortAndBuild(a, h, dim);
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-0.5, 1.3); // some points outside every particle
    for (int k = 0; k < 200; ++k) {
        const Vec3 p(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
        std::set<std::int64_t> expected, found;
        for (std::size_t j = 0; j < a.size(); ++j)
            if ((p - a.position(j)).squaredNorm() < h * h) expected.insert(a.id[j]);
        cells.forEachNear(a, p, h, [&](std::uint32_t j, double, double, double, double) {
            found.insert(a.id[j]);
        });
        EXPECT_EQ(found, expected) << "point " << p.transpose();
    }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, NeighbourSearch, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

} // namespace
