// Domain decomposition (parallel/Decomposition.hpp) and system/decomposeParDict.yaml: equal
// counts by each method, the subdomains' shapes, and the dictionary's errors.

#include "CaseReadingFixture.hpp"
#include "parallel/Decomposition.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <numeric>
#include <random>
#include <set>

namespace sph {
namespace {

using test::checkInputError;
using test::TempCase;

/// A collapsed dam break's shape: most points low and to one side, a few in a thin layer.
std::vector<Vec3> unevenCloud(std::size_t n) {
    std::mt19937 random(7);
    std::exponential_distribution<double> heap(8.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec3> p;
    for (std::size_t i = 0; i < n; ++i)
        p.emplace_back(std::min(1.0, heap(random)), u(random) * 0.3, u(random) * 0.2);
    return p;
}

/// 6000 fluid points heaped to one side (weight 1) and 12000 wall points spread evenly (weight
/// wallParticleWork), and their weights.
std::pair<std::vector<Vec3>, std::vector<double>> fluidHeapedAndWallsSpread() {
    auto points = unevenCloud(6000);
    std::vector<double> weight(points.size(), 1.0);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 12000; ++i) {
        points.emplace_back(u(random), u(random) * 0.3, u(random) * 0.2);
        weight.push_back(wallParticleWork);
    }
    return {points, weight};
}

std::vector<std::size_t> counts(const std::vector<int>& id, int parts) {
    std::vector<std::size_t> n(static_cast<std::size_t>(parts), 0);
    for (int i : id) {
        EXPECT_GE(i, 0);
        EXPECT_LT(i, parts);
        if (i >= 0 && i < parts) ++n[static_cast<std::size_t>(i)];
    }
    return n;
}

TEST(Decomposition, HierarchicalGivesEverySubdomainTheSameCount) {
    const auto points = unevenCloud(10007);
    DecompositionConfig c;
    c.method = DecompositionConfig::Method::hierarchical;
    c.numberOfSubdomains = 12;
    c.n = {3, 2, 2};
    const auto n = counts(decompose(points, c), 12);
    // 10007 / 12 = 833.9: every subdomain 833 or 834 (the nested cuts' remainders).
    for (std::size_t k : n) {
        EXPECT_GE(k, 833u);
        EXPECT_LE(k, 835u);
    }
}

TEST(Decomposition, WeightedCutsBalanceTheWork) {
    // Fluid (weight 1) heaped to one side, walls (a twelfth) spread evenly: each subdomain's
    // work is the mean to within one fluid particle a cut, while its counts are far apart.
    const auto [points, weight] = fluidHeapedAndWallsSpread();
    for (const auto method :
         {DecompositionConfig::Method::simple, DecompositionConfig::Method::hierarchical}) {
        DecompositionConfig c;
        c.method = method;
        c.numberOfSubdomains = 4;
        c.n = {4, 1, 1};
        c.maxMemoryImbalance = 10.0; // no memory bound: the work alone
        const auto id = decompose(points, weight, c);
        std::vector<double> work(4, 0.0);
        std::vector<std::size_t> count(4, 0);
        for (std::size_t i = 0; i < id.size(); ++i) {
            work[id[i]] += weight[i];
            ++count[id[i]];
        }
        const double mean = (6000 + 12000 * wallParticleWork) / 4;
        for (int s = 0; s < 4; ++s) EXPECT_NEAR(work[s], mean, 1.0) << "subdomain " << s;
        EXPECT_GT(*std::max_element(count.begin(), count.end()),
                  2 * *std::min_element(count.begin(), count.end()));
    }
}

TEST(Decomposition, TheMemoryBoundHoldsTheCutsOffTheWorksWhereItMust) {
    // The cloud above: fluid heaped to one side, walls (a twelfth of the work) spread evenly.
    // Balancing the work alone, a wall subdomain holds more than twice the particles of
    // another; with maxMemoryImbalance 0.1 none holds more than 1.1 times the mean (random
    // points: no lattice rows to hold a cut), and the work is balanced as well as that
    // allows: better than by the count's cuts (maxMemoryImbalance 0), worse than by the work's.
    const auto [points, weight] = fluidHeapedAndWallsSpread();
    struct Split {
        DecompositionConfig::Method method;
        std::array<int, 3> n;
    };
    for (const Split split : {Split{DecompositionConfig::Method::simple, {2, 1, 1}},
                              Split{DecompositionConfig::Method::simple, {4, 1, 1}},
                              Split{DecompositionConfig::Method::hierarchical, {2, 2, 1}}}) {
        DecompositionConfig c;
        c.method = split.method;
        c.n = split.n;
        c.numberOfSubdomains = split.n[0] * split.n[1] * split.n[2];
        SCOPED_TRACE(c.numberOfSubdomains);
        const auto p = static_cast<std::size_t>(c.numberOfSubdomains);
        // The largest subdomain's particles and work over their means, with a bound.
        const auto largest = [&](double bound) {
            c.maxMemoryImbalance = bound;
            const auto id = decompose(points, weight, c);
            std::vector<double> count(p, 0.0), work(p, 0.0);
            for (std::size_t i = 0; i < id.size(); ++i) {
                count[id[i]] += 1.0;
                work[id[i]] += weight[i];
            }
            const double n = static_cast<double>(p);
            return std::pair{*std::max_element(count.begin(), count.end()) * n /
                                 static_cast<double>(points.size()),
                             *std::max_element(work.begin(), work.end()) * n /
                                 std::accumulate(work.begin(), work.end(), 0.0)};
        };
        const auto [countOfWorkCuts, workOfWorkCuts] = largest(10.0);
        const auto [countOfCountCuts, workOfCountCuts] = largest(0.0);
        const auto [count, work] = largest(0.1);
        EXPECT_GT(countOfWorkCuts, 1.3);               // the work alone: far off in memory
        EXPECT_LE(countOfCountCuts, 1.0 + 4.0 / 4500); // the count's cuts: within a point a cut
        EXPECT_LE(count, 1.1 + 4.0 / 4500);
        EXPECT_LT(workOfWorkCuts, 1.0 + 0.01);
        EXPECT_LT(work, workOfCountCuts - 0.05);
        EXPECT_GT(work, workOfWorkCuts);
    }
}

TEST(Decomposition, SimpleCutsEachAxisIntoEqualSlabs) {
    const auto points = unevenCloud(9000);
    DecompositionConfig c;
    c.method = DecompositionConfig::Method::simple;
    c.numberOfSubdomains = 6;
    c.n = {3, 2, 1};
    const auto id = decompose(points, c);
    // Along x: every point of slab ix = id % 3 lies at or left of every point of slab ix + 1,
    // and each slab holds a third of the points.
    std::array<double, 3> lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
    std::array<std::size_t, 3> inSlab{};
    for (std::size_t i = 0; i < points.size(); ++i) {
        const int ix = id[i] % 3;
        lo[ix] = std::min(lo[ix], points[i].x());
        hi[ix] = std::max(hi[ix], points[i].x());
        ++inSlab[ix];
    }
    for (int s = 0; s < 3; ++s) EXPECT_EQ(inSlab[s], 3000u);
    EXPECT_LE(hi[0], lo[1]);
    EXPECT_LE(hi[1], lo[2]);
    // Along y independently: half the points each side of one cut.
    std::size_t upper = 0;
    for (int i : id) upper += i / 3;
    EXPECT_EQ(upper, 4500u);
}

TEST(Decomposition, HierarchicalOrderChangesTheFirstCut) {
    const auto points = unevenCloud(4000);
    DecompositionConfig c;
    c.method = DecompositionConfig::Method::hierarchical;
    c.numberOfSubdomains = 4;
    c.n = {2, 2, 1};
    c.order = {1, 0, 2}; // yxz: first by y into 2, then each half by x
    const auto id = decompose(points, c);
    double lowHalfTop = -1e9, highHalfBottom = 1e9;
    for (std::size_t i = 0; i < points.size(); ++i)
        (id[i] / 2 == 0 ? lowHalfTop : highHalfBottom) =
            id[i] / 2 == 0 ? std::max(lowHalfTop, points[i].y())
                           : std::min(highHalfBottom, points[i].y());
    EXPECT_LE(lowHalfTop, highHalfBottom); // one plane of y splits the halves
}

TEST(Decomposition, OneSubdomainAndFewerPointsThanSubdomains) {
    DecompositionConfig c;
    EXPECT_EQ(decompose(unevenCloud(50), c), std::vector<int>(50, 0));
    c.method = DecompositionConfig::Method::hierarchical;
    c.numberOfSubdomains = 8;
    c.n = {2, 2, 2};
    const auto n = counts(decompose(unevenCloud(5), c), 8);
    EXPECT_EQ(std::count(n.begin(), n.end(), 1u), 5);
}

TEST(Decomposition, DecomposeParDictReadsOpenFoamsKeys) {
    TempCase c("dec");
    c.write("system/decomposeParDict.yaml", "numberOfSubdomains: 8\n"
                                            "method: hierarchical\n"
                                            "hierarchicalCoeffs:\n"
                                            "  n: [2, 2, 2]\n"
                                            "  order: zxy\n");
    const DecompositionConfig d = readDecomposeParDict(c.path("system/decomposeParDict.yaml"), 3);
    EXPECT_EQ(d.numberOfSubdomains, 8);
    EXPECT_EQ(d.method, DecompositionConfig::Method::hierarchical);
    EXPECT_EQ(d.n, (std::array<int, 3>{2, 2, 2}));
    EXPECT_EQ(d.order, (std::array<int, 3>{2, 0, 1}));
    EXPECT_EQ(d.maxMemoryImbalance, 0.1); // the default
    c.write("system/decomposeParDict.yaml",
            "numberOfSubdomains: 2\nmethod: simple\ncoeffs: {n: [1, 2, 1]}\n"
            "maxMemoryImbalance: 0.25\n");
    const DecompositionConfig simple =
        readDecomposeParDict(c.path("system/decomposeParDict.yaml"), 2);
    EXPECT_EQ(simple.n, (std::array<int, 3>{1, 2, 1}));
    EXPECT_EQ(simple.maxMemoryImbalance, 0.25);
}

TEST(Decomposition, DecomposeParDictErrorsNameTheLineAndKey) {
    TempCase c("dec");
    const auto file = c.path("system/decomposeParDict.yaml");
    const auto read = [&](const std::string& text, int dim = 3) {
        c.write("system/decomposeParDict.yaml", text);
        readDecomposeParDict(file, dim);
    };
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 3\nmethod: simple\ncoeffs: {n: [2, 2, 1]}\n"),
                       "decomposeParDict.yaml", 3, "coeffs.n", "n makes 4 subdomains",
                       "numberOfSubdomains is 3");
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 4\nmethod: scotch\n"), "decomposeParDict.yaml", 2,
                       "method", "simple hierarchical");
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 0\nmethod: simple\n"), "decomposeParDict.yaml", 1,
                       "numberOfSubdomains", "at least 1");
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 2\nmethod: simple\ncoeffs: {n: [1, 1, 2]}\n", 2),
                       "decomposeParDict.yaml", 3, "coeffs.n", "2D", "[nx, ny, 1]");
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 2\nmethod: simple\ncoeffs: {n: [2, 1.5, 1]}\n"),
                       "decomposeParDict.yaml", 3, "coeffs.n", "whole numbers");
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 2\nmethod: hierarchical\n"
                            "hierarchicalCoeffs: {n: [2, 1, 1], order: xxz}\n"),
                       "decomposeParDict.yaml", 3, "hierarchicalCoeffs.order", "each once");
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 2\nmethod: simple\n"
                            "coeffs: {n: [2, 1, 1], delta: 0.001}\n"),
                       "decomposeParDict.yaml", 3, "coeffs.delta");
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 2\nmethod: simple\nsimpleCoeffs: {n: [2, 1, 1]}\n"
                            "coeffs: {n: [2, 1, 1]}\n"),
                       "decomposeParDict.yaml", 4, "coeffs", "once");
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 2\nmethod: simple\n"), "decomposeParDict.yaml", 1,
                       "simpleCoeffs", "missing");
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 2\nmethod: simple\ncoeffs: {n: [2, 1, 1]}\n"
                            "maxMemoryImbalance: -0.1\n"),
                       "decomposeParDict.yaml", 4, "maxMemoryImbalance", "at least 0");
    EXPECT_INPUT_ERROR(read("numberOfSubdomains: 2\nmethod: simple\ncoeffs: {n: [2, 1, 1]}\n"
                            "maxMemoryImbalance: lots\n"),
                       "decomposeParDict.yaml", 4, "maxMemoryImbalance");
}

} // namespace
} // namespace sph
