// Density summation of an interior lattice particle, and the equation of state with its inverse.

#include "neighbors/CellList.hpp"
#include "physics/EquationOfState.hpp"
#include "physics/FluidEquations.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace sph;

namespace {

struct LatticeCase {
    std::string kernel;
    int dim;
    double ratio;     // support radius / spacing
    double tolerance; // relative, see the instantiation
};

void PrintTo(const LatticeCase& c, std::ostream* os) {
    *os << c.kernel << " " << c.dim << "D, h = " << c.ratio << " dp";
}

class LatticeDensity : public ::testing::TestWithParam<LatticeCase> {};

TEST_P(LatticeDensity, InteriorParticleHasRestDensity) {
    const auto [name, dim, ratio, tolerance] = GetParam();
    const double dp = 0.01, rho0 = 1000.0, h = ratio * dp;
    const int n = 2 * static_cast<int>(std::ceil(ratio)) + 3;
    ParticleSet s("fluid", ParticleKind::fluid);
    const double m = rho0 * std::pow(dp, dim);
    std::int64_t id = 0;
    for (int k = 0; k < (dim == 3 ? n : 1); ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                s.add(Vec3(i * dp, j * dp, dim == 3 ? k * dp : 0.0), Vec3::Zero(), m, 0.0, id++);
    const std::int64_t centre =
        dim == 3 ? (n / 2) * n * n + (n / 2) * n + n / 2 : (n / 2) * n + n / 2;

    CellList cells;
    cells.sortAndBuild(s, h, dim);
    NeighbourLists lists;
    lists.build(s, {&cells}, h);
    const Kernel kernel = makeKernel(name, dim, h);
    sumDensity(s, {Interaction{s, Neighbourhood(s, s, lists, 0), nullptr, nullptr, nullptr, true}},
               kernel);
    const auto it = std::find(s.id.begin(), s.id.end(), centre);
    ASSERT_NE(it, s.id.end());
    EXPECT_NEAR(s.rho[it - s.id.begin()] / rho0, 1.0, tolerance);
}

// The tolerance is the kernel's lattice-sum error m sum_j W_ij / rho0 - 1 on a square (cubic)
// lattice at that support ratio, rounded up: 8.6e-4 (cubic 2D, h = 2 dp), 2.8e-5 (cubic 3D),
// 1.2e-3 / 5.5e-4 (Wendland 2D / 3D at h = 4 dp; Wendland needs a wider support than the
// cubic spline to sum to one). A wrong sigma or a missing self-term is off by percent.
INSTANTIATE_TEST_SUITE_P(Kernels, LatticeDensity,
                         ::testing::Values(LatticeCase{"cubicSpline", 2, 2.0, 1.0e-3},
                                           LatticeCase{"cubicSpline", 3, 2.0, 1.0e-4},
                                           LatticeCase{"wendlandC2", 2, 4.0, 1.5e-3},
                                           LatticeCase{"wendlandC2", 3, 4.0, 1.0e-3}),
                         [](const auto& info) {
                             return info.param.kernel + std::to_string(info.param.dim) + "D";
                         });

TEST(EquationOfState, SeedTaitFormAndClamp) {
    EquationOfStateConfig c;
    c.rho0 = 1000.0;
    c.stiffness = 500.0; // the seed's stiffness and exponent
    c.exponent = 7.0;
    const EquationOfState eos(c);
    EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
    EXPECT_NEAR(eos.pressure(1010.0), 500.0 * (std::pow(1.01, 7.0) - 1.0), 1e-9);
    EXPECT_EQ(eos.pressure(990.0), 0.0) << "negative pressure is clamped";
    c.clampNegativePressure = false;
    EXPECT_LT(EquationOfState(c).pressure(990.0), 0.0);
}

TEST(EquationOfState, InverseRecoversDensity) {
    for (const std::string model : {"tait", "linear"}) {
        EquationOfStateConfig c;
        c.model = model;
        c.rho0 = 998.0;
        c.stiffness = EquationOfState::stiffnessFor(model, c.rho0, 30.0, 7.0);
        const EquationOfState eos(c);
        EXPECT_NEAR(eos.soundSpeed(), 30.0, 1e-12);
        for (double rho = 998.0; rho < 1100.0; rho += 7.3)
            EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-9 * rho) << model;
    }
}

} // namespace
