#include "kernels/Kernels.hpp"

#include "core/Registry.hpp"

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

} // namespace sph
