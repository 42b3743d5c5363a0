// The cell-list neighbour search returns the brute-force neighbour sets, on random points, in
// 2D and 3D, between two different sets, with points far outside the initial box; the pair
// sweeps' cluster search (ClusterPairs.hpp) gives every one of them among its candidates, in
// the cell list's order. Distances
// are compared in single precision (NeighbourList.cpp): a pair within 1e-6 of the radius
// may fall either side of it (its kernel terms are some 1e-18 of a neighbour's), every other
// pair as in double precision.

#include "neighbors/CellList.hpp"
#include "neighbors/ClusterPairs.hpp"
#include "neighbors/NeighbourList.hpp"
#include "simulation/Simulation.hpp"

#include <algorithm>
#include <array>
#include <gtest/gtest.h>
#include <map>
#include <omp.h>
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

/// The lists match the brute force's pairs within h, except pairs within 1e-6 h of h, which
/// may be in or out.
void expectNeighbours(const PairSet& found, const ParticleSet& q, const ParticleSet& t, double h) {
    const PairSet surely = bruteForce(q, t, h * (1.0 - 1e-6));
    const PairSet maybe = bruteForce(q, t, h * (1.0 + 1e-6));
    EXPECT_TRUE(std::includes(found.begin(), found.end(), surely.begin(), surely.end()))
        << "a pair within the radius is missing";
    EXPECT_TRUE(std::includes(maybe.begin(), maybe.end(), found.begin(), found.end()))
        << "a pair beyond the radius is listed";
}

enum class GridKind {
    coarsened, // over every point, with few cells allowed: the far points make the cells large
    bulk,      // over the random box only, cells of h: the far points sit in its edge cells
};

/// The one grid both sets are binned on, as the solver does.
CellGrid sharedGrid(const ParticleSet& q, const ParticleSet& t, double h, int dim, GridKind kind) {
    Vec3 lo = Vec3::Constant(1e30), hi = -lo;
    for (const ParticleSet* s : {&q, &t})
        for (std::size_t i = 0; i < s->size(); ++i) {
            lo = lo.cwiseMin(s->position(i));
            hi = hi.cwiseMax(s->position(i));
        }
    return kind == GridKind::coarsened
               ? CellGrid(lo, hi, 0.5 * h, dim, 20000)
               : CellGrid(Vec3::Constant(-0.2), Vec3::Constant(1.0), h, dim, 1u << 30);
}

PairSet cellList(ParticleSet& q, ParticleSet& t, double h, int dim,
                 GridKind kind = GridKind::coarsened) {
    const CellGrid grid = sharedGrid(q, t, h, dim, kind);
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

/// The pairs within h among the clusters' candidates (in double precision), each candidate
/// checked to come once and in the cell list's order.
PairSet clusterPairs(ParticleSet& q, ParticleSet& t, double h, int dim,
                     GridKind kind = GridKind::coarsened) {
    const CellGrid grid = sharedGrid(q, t, h, dim, kind);
    CellList qc, tc;
    qc.sortAndBuild(q, grid);
    tc.build(t, grid);
    std::vector<std::uint32_t> binnedAt(t.size());
    for (std::size_t k = 0; k < t.size(); ++k)
        binnedAt[tc.order()[k]] = static_cast<std::uint32_t>(k);
    ClusterPairs clusters;
    PairSet pairs;
    std::size_t visited = 0;
#pragma omp parallel
    clusters.forEach(qc, q.size(), {&tc}, h, [&](const PairCluster& c) {
        EXPECT_GE(c.n, 1u);
        EXPECT_LE(c.n, 16u);
        for (std::uint32_t k = c.begin[0]; k + 1 < c.begin[1]; ++k)
            EXPECT_LT(binnedAt[c.cj[k]], binnedAt[c.cj[k + 1]]) << "candidates out of order";
        for (std::uint32_t l = 0; l < c.n; ++l) {
            const std::size_t i = c.i[l];
#pragma omp critical
            ++visited;
            for (std::uint32_t k = c.begin[0]; k < c.begin[1]; ++k) {
                const std::uint32_t j = c.cj[k];
                if ((q.position(i) - t.position(j)).squaredNorm() < h * h) {
#pragma omp critical
                    pairs.insert({q.id[i], t.id[j]});
                }
            }
        }
    });
    EXPECT_EQ(visited, q.size()) << "every query particle in one cluster";
    return pairs;
}

class NeighbourSearch : public ::testing::TestWithParam<int> {};

TEST_P(NeighbourSearch, MatchesBruteForceWithinOneSet) {
    const int dim = GetParam();
    ParticleSet a = randomSet("a", 3000, dim, 7);
    const double h = dim == 3 ? 0.13 : 0.061;
    ASSERT_GT(bruteForce(a, a, h).size(), 3 * a.size()) << "the test should have real neighbours";
    expectNeighbours(cellList(a, a, h, dim), a, a, h);
}

TEST_P(NeighbourSearch, MatchesBruteForceBetweenSets) {
    const int dim = GetParam();
    ParticleSet a = randomSet("a", 2000, dim, 11);
    ParticleSet b = randomSet("b", 1500, dim, 13);
    const double h = 0.083;
    expectNeighbours(cellList(a, b, h, dim), a, b, h);
}

TEST_P(NeighbourSearch, ExactWhenTheGridCoversOnlyTheBulk) {
    // The solver clips the grid to the bulk when a few particles are far away; those sit in the
    // edge cells, and clamping never separates two neighbours by more than one cell.
    const int dim = GetParam();
    ParticleSet a = randomSet("a", 2000, dim, 29);
    ParticleSet b = randomSet("b", 1500, dim, 31);
    const double h = 0.083;
    expectNeighbours(cellList(a, b, h, dim, GridKind::bulk), a, b, h);
    expectNeighbours(cellList(a, a, h, dim, GridKind::bulk), a, a, h);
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

// A simulation with one particle far from the rest, inside a large domain: the grid covers the
// bulk with cells of the support radius (not a grid stretched to the far particle, nor cells
// grown to keep it small), and the bulk's densities are bitwise those without the far particle.
TEST(NeighbourSearchInASimulation, AFarParticleDoesNotStretchTheGrid) {
    auto config = [](bool withOutlier) {
        CaseConfig c;
        c.particles.dimension = 3;
        c.particles.spacing = 0.01;
        c.particles.supportRadius = 0.02;
        c.particles.domainMin = Vec3::Constant(-1000.0);
        c.particles.domainMax = Vec3::Constant(1000.0);
        c.physics.eos.stiffness = EquationOfState::stiffnessFor("tait", 1000.0, 20.0, 7.0);
        ParticleSetSpec water;
        water.name = "water";
        for (int k = 0; k < 10; ++k)
            for (int j = 0; j < 10; ++j)
                for (int i = 0; i < 10; ++i)
                    water.positions.emplace_back(0.01 * i, 0.01 * j, 0.01 * k);
        if (withOutlier) water.positions.emplace_back(500.0, 0.0, 0.0);
        c.sets = {water};
        return c;
    };
    Simulation far(config(true)), near(config(false));
    EXPECT_DOUBLE_EQ(far.grid().cellSize(), 0.02);
    EXPECT_LT(far.grid().nCells(), 1000u);
    std::map<std::int64_t, double> rho;
    const ParticleSet& n = near.sets()[0];
    for (std::size_t i = 0; i < n.size(); ++i) rho[n.id[i]] = n.rho[i];
    const ParticleSet& f = far.sets()[0];
    for (std::size_t i = 0; i < f.size(); ++i)
        if (f.id[i] < 1000) {
            EXPECT_EQ(f.rho[i], rho.at(f.id[i])) << "particle " << f.id[i];
        }
}

TEST_P(NeighbourSearch, ClustersHaveEveryNeighbourAmongTheirCandidates) {
    const int dim = GetParam();
    ParticleSet a = randomSet("a", 3000, dim, 37);
    ParticleSet b = randomSet("b", 1500, dim, 41);
    const double h = dim == 3 ? 0.13 : 0.061;
    // Every pair within h: the clusters' candidates are a superset of the neighbours, so pairs
    // at the radius itself are in too.
    EXPECT_EQ(clusterPairs(a, a, h, dim), bruteForce(a, a, h));
    EXPECT_EQ(clusterPairs(a, b, h, dim), bruteForce(a, b, h));
    EXPECT_EQ(clusterPairs(a, b, h, dim, GridKind::bulk), bruteForce(a, b, h));
    EXPECT_EQ(clusterPairs(a, a, h, dim, GridKind::bulk), bruteForce(a, a, h));
}

// The threads' ranges of cells follow their speed. A thread made far slower (it spins 50 us on
// every cluster: some fifty times a cluster's own work here, a few times under a sanitizer)
// ends with the least share a thread can have after a few sweeps: a quarter of an equal share
// in the sweep's measure of work, 0.10 of the candidates here (beside a busy process too).
// Every query particle is still in exactly one cluster of every sweep. The bound is the slow
// thread's share below 0.35, where equal ranges give 0.5. It holds however the two threads
// are scheduled, unless the fast one runs at less than a third of its speed.
TEST(ClusterPairsThreads, ShareTheCellsByTheThreadsSpeeds) {
    ParticleSet a = randomSet("a", 20000, 3, 43);
    const double h = 0.06;
    const CellGrid grid = sharedGrid(a, a, h, 3, GridKind::bulk);
    CellList cells;
    cells.sortAndBuild(a, grid);
    ClusterPairs clusters;
    std::array<double, 2> work{};
    int team = 0;
    for (int sweep = 0; sweep < 8; ++sweep) {
        std::size_t visited = 0;
        work = {};
#pragma omp parallel num_threads(2) reduction(+ : visited)
        {
#pragma omp single
            team = omp_get_num_threads();
            const int me = omp_get_thread_num();
            clusters.forEach(cells, a.size(), {&cells}, h, [&](const PairCluster& c) {
                visited += c.n;
                if (me == 0)
                    for (const double until = omp_get_wtime() + 50e-6; omp_get_wtime() < until;) {
                    }
                work[static_cast<std::size_t>(me)] += c.begin[1] - c.begin[0];
            });
        }
        ASSERT_EQ(visited, a.size()) << "sweep " << sweep;
    }
    if (team < 2) GTEST_SKIP() << "one thread only";
    const double slowShare = work[0] / (work[0] + work[1]);
    EXPECT_LT(slowShare, 0.35);
    EXPECT_GT(slowShare, 0.05); // never starved (no share below a quarter of an equal one)
}

INSTANTIATE_TEST_SUITE_P(Dimensions, NeighbourSearch, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

} // namespace
