#include "kernels/Kernels.hpp"

#include "core/Registry.hpp"

#include <cmath>

namespace sph {

namespace {
// Built on demand when a case is read: a table, not global state.
Registry<Kernel, int, double> kernelRegistry() {
    Registry<Kernel, int, double> r("kernel");
    r.add(CubicSpline::typeName, [](int d, double h) { return Kernel{CubicSpline(d, h)}; });
    r.add(WendlandC2::typeName, [](int d, double h) { return Kernel{WendlandC2(d, h)}; });
    return r;
}
} // namespace

Kernel makeKernel(const std::string& name, int dim, double supportRadius) {
    return kernelRegistry().create(name, dim, supportRadius);
}

std::string kernelNames() {
    return kernelRegistry().validNames();
}

double latticeKernelSum(const Kernel& kernel, double dp, int dim) {
    return std::visit(
        [&](const auto& W) {
            const int n = static_cast<int>(std::ceil(W.supportRadius() / dp));
            const int nz = dim == 3 ? n : 0, ny = dim >= 2 ? n : 0;
            double sum = 0.0;
            for (int k = -nz; k <= nz; ++k)
                for (int j = -ny; j <= ny; ++j)
                    for (int i = -n; i <= n; ++i)
                        sum += W.W(dp * std::sqrt(static_cast<double>(i * i + j * j + k * k)));
            return sum;
        },
        kernel);
}

} // namespace sph
