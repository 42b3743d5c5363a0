// Kernels: normalisation (the integral of W over its support is 1) and a gradient consistent
// with W (F(r) x against a central finite difference of W), in 1D, 2D and 3D, for each kernel.

#include "kernels/Kernels.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace sph;

namespace {

// The integral of W over R^d for a radial W: int_0^h W(r) S_d r^(d-1) dr, with S_d the area of
// the unit sphere (2, 2 pi, 4 pi), by composite Simpson with 20000 intervals.
template <class K> double integral(const K& k, int dim, double h) {
    const double s[] = {0.0, 2.0, 2.0 * std::numbers::pi, 4.0 * std::numbers::pi};
    const int n = 20000;
    const double dr = h / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double r = i * dr;
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * k.W(r) * std::pow(r, dim - 1);
    }
    return s[dim] * sum * dr / 3.0;
}

struct KernelCase {
    std::string name;
    int dim;
};

void PrintTo(const KernelCase& c, std::ostream* os) {
    *os << c.name << " " << c.dim << "D";
}

class EachKernel : public ::testing::TestWithParam<KernelCase> {};

TEST_P(EachKernel, IntegratesToOne) {
    const double h = 0.37;
    const Kernel k = makeKernel(GetParam().name, GetParam().dim, h);
    // Simpson's error on this piecewise polynomial is O(dr^2) at the cubic's kinks, ~1e-8.
    std::visit([&](const auto& W) { EXPECT_NEAR(integral(W, GetParam().dim, h), 1.0, 1e-6); }, k);
}

TEST_P(EachKernel, GradientMatchesFiniteDifference) {
    const double h = 0.37;
    const Kernel k = makeKernel(GetParam().name, GetParam().dim, h);
    std::visit(
        [&](const auto& W) {
            for (double q = 0.02; q < 0.999; q += 0.0137) {
                const double r = q * h, e = 1e-6 * h;
                const double dWdr = (W.W(r + e) - W.W(r - e)) / (2.0 * e);
                // F = (1/r) dW/dr; central differences are accurate to O(e^2) ~ 1e-12 relative,
                // the tolerance leaves room for round-off in W's difference.
                EXPECT_NEAR(W.F(r) * r, dWdr, 1e-6 * std::abs(W.F(0.5 * h) * 0.5 * h) + 1e-9)
                    << "q = " << q;
            }
        },
        k);
}

TEST_P(EachKernel, CompactSupportAndPositive) {
    const double h = 0.37;
    const Kernel k = makeKernel(GetParam().name, GetParam().dim, h);
    std::visit(
        [&](const auto& W) {
            EXPECT_EQ(W.W(h), 0.0);
            EXPECT_EQ(W.W(1.5 * h), 0.0);
            EXPECT_EQ(W.F(1.5 * h), 0.0);
            for (double q = 0.0; q < 1.0; q += 0.01) {
                EXPECT_GT(W.W(q * h), 0.0);
                EXPECT_LE(W.F(q * h), 0.0) << "W must not increase with r";
            }
        },
        k);
}

INSTANTIATE_TEST_SUITE_P(
    AllKernelsAndDimensions, EachKernel,
    ::testing::Values(KernelCase{"cubicSpline", 1}, KernelCase{"cubicSpline", 2},
                      KernelCase{"cubicSpline", 3}, KernelCase{"wendlandC2", 1},
                      KernelCase{"wendlandC2", 2}, KernelCase{"wendlandC2", 3}),
    [](const auto& info) { return info.param.name + std::to_string(info.param.dim) + "D"; });

TEST(Kernel, SeedCubicSplineValues) {
    // The seed's sigma_2 = 40/(7 pi h^2) at q = 0 and q = 1/2 (W = sigma/4 there).
    const CubicSpline W(2, 1.0);
    const double sigma = 40.0 / (7.0 * std::numbers::pi);
    EXPECT_DOUBLE_EQ(W.W(0.0), sigma);
    EXPECT_DOUBLE_EQ(W.W(0.5), sigma * 0.25);
}

TEST(Kernel, UnknownNameListsValidOnes) {
    try {
        makeKernel("gaussian", 2, 1.0);
        FAIL() << "expected an error";
    } catch (const std::exception& e) {
        EXPECT_STREQ(
            e.what(),
            "Unknown kernel type 'gaussian'. Valid kernel types are: cubicSpline wendlandC2");
    }
}

} // namespace

TEST(Kernel, LatticeSumGivesTheMassForRestDensity) {
    // m = rho0 / sum_j W_j makes a full-support lattice particle exactly rho0; the sum is near
    // 1/dp^d, within the lattice-sum error (8.6e-4 for the cubic spline at h = 2 dp in 2D).
    const double dp = 0.01;
    const double sum = latticeKernelSum(makeKernel("cubicSpline", 2, 2 * dp), dp, 2);
    EXPECT_NEAR(sum * dp * dp, 1.0008618, 1e-6);
    const double sum3 = latticeKernelSum(makeKernel("cubicSpline", 3, 2 * dp), dp, 3);
    EXPECT_NEAR(sum3 * dp * dp * dp, 0.9999725, 1e-6);
}
