#pragma once
// Smoothing kernels, written with h = the support radius (the seed's convention): W(r) = 0 for
// r >= h. Each kernel gives W(r) and F(r) = (1/r) dW/dr, so that grad_i W_ij = F(r_ij) x_ij with
// x_ij = x_i - x_j. The constants are precomputed once per run.

#include "core/Lanes.hpp"

#include <algorithm>
#include <numbers>
#include <string>
#include <variant>

namespace sph {

/// The seed's cubic spline: W = sigma_d { 6(q^3 - q^2) + 1, q <= 1/2; 2(1 - q)^3, q <= 1 }.
class CubicSpline {
public:
    CubicSpline(int dim, double h) : h_(h), invH_(1.0 / h) {
        const double pi = std::numbers::pi;
        sigma_ = dim == 1   ? 4.0 / (3.0 * h)
                 : dim == 2 ? 40.0 / (7.0 * pi * h * h)
                            : 8.0 / (pi * h * h * h);
        c_ = sigma_ * invH_ * invH_;
    }
    static constexpr const char* typeName = "cubicSpline";
    double supportRadius() const { return h_; }

    // Written without branches (max and select, core/Lanes.hpp), so that one template serves a
    // scalar and sixteen lanes:
    // W = sigma (2 max(0, 1 - q)^3 - 8 max(0, 1/2 - q)^3) is the piecewise form above.
    template <class T = double> T W(T r) const {
        const T q = r * T(invH_);
        const T a = maxOf(T(0), T(1) - q), b = maxOf(T(0), T(0.5) - q);
        return T(sigma_) * (T(2) * a * a * a - T(8) * b * b * b);
    }
    /// (1/r) dW/dr = sigma/h^2 * (1/q) dW/dq, the 1/q cancelled by hand on the inner piece so
    /// that r = 0 is safe: 6 (3q - 2) for q <= 1/2, -6 (1 - q)^2 / q up to q = 1, then 0.
    template <class T = double> T F(T r) const {
        const T q = r * T(invH_);
        const T a = maxOf(T(0), T(1) - q);
        const T inner = T(6) * (T(3) * q - T(2));
        const T outer = T(-6) * a * a / maxOf(q, T(0.25));
        return T(c_) * select(q <= T(0.5), inner, outer);
    }

private:
    double h_, invH_, sigma_, c_;
};

/// Wendland C2: W = sigma_d (1 - q)^4 (1 + 4q) in 2D and 3D, sigma_d (1 - q)^3 (1 + 3q) in 1D.
class WendlandC2 {
public:
    WendlandC2(int dim, double h) : dim_(dim), h_(h), invH_(1.0 / h) {
        const double pi = std::numbers::pi;
        sigma_ = dim == 1   ? 5.0 / (4.0 * h)
                 : dim == 2 ? 7.0 / (pi * h * h)
                            : 21.0 / (2.0 * pi * h * h * h);
    }
    static constexpr const char* typeName = "wendlandC2";
    double supportRadius() const { return h_; }

    // Written without branches on r (u = max(0, 1 - q)), so that pair loops vectorise.
    template <class T = double> T W(T r) const {
        const T q = r * T(invH_);
        const T u = maxOf(T(0), T(1) - q);
        const T u3 = u * u * u;
        return T(sigma_) * u3 * (dim_ == 1 ? T(1) + T(3) * q : u * (T(1) + T(4) * q));
    }
    /// (1/r) dW/dr: -20 (1 - q)^3 sigma/h^2 in 2D/3D, -12 (1 - q)^2 sigma/h^2 in 1D.
    template <class T = double> T F(T r) const {
        const T q = r * T(invH_);
        const T u = maxOf(T(0), T(1) - q);
        const T c = T(sigma_ * invH_ * invH_);
        return dim_ == 1 ? T(-12) * c * u * u : T(-20) * c * u * u * u;
    }

private:
    int dim_;
    double h_, invH_, sigma_;
};

/// The kernel chosen in system/sphSchemes.yaml. Pair loops visit it once per sweep, so the
/// kernel is inlined into the loop rather than called through a pointer per pair.
using Kernel = std::variant<CubicSpline, WendlandC2>;

/// Kernel by name ("cubicSpline", "wendlandC2"); an unknown name lists the valid ones.
Kernel makeKernel(const std::string& name, int dim, double supportRadius);
std::string kernelNames();

/// sum_j W(x_j) over a square (cubic) lattice of spacing dp around a particle, itself included.
/// Particles get m = rho0 / this sum, so a particle with full support on the lattice has
/// exactly the rest density (rho0 dp^d would leave the kernel's lattice-sum error, which the
/// equation of state turns into a pressure offset of rho0 c0^2 times that error).
double latticeKernelSum(const Kernel& kernel, double dp, int dim);

} // namespace sph
