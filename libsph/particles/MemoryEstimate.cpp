#include "particles/MemoryEstimate.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <sys/resource.h>

namespace sph {

double estimatedBytesPerParticle(int dim, double supportRatio) {
    const double neighbours = dim == 3 ? 4.0 / 3.0 * std::numbers::pi * std::pow(supportRatio, 3)
                                       : std::numbers::pi * supportRatio * supportRatio;
    constexpr double fields = 22 * 8.0, scratch = 0.5 * fields, cells = 16.0;
    return fields + scratch + cells + 1.5 * 4.0 * neighbours;
}

std::optional<double> availableMemory() {
    std::optional<double> available;
    std::ifstream meminfo("/proc/meminfo");
    for (std::string key; meminfo >> key;) {
        double kB = 0.0;
        meminfo >> kB;
        if (key == "MemAvailable:") available = kB * 1024.0;
        meminfo.ignore(256, '\n');
    }
    rlimit limit{};
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        // Less what the process has mapped already (its libraries, VTK's among them).
        double mapped = 0.0;
        std::ifstream status("/proc/self/status");
        for (std::string key; status >> key;) {
            double kB = 0.0;
            status >> kB;
            if (key == "VmSize:") mapped = kB * 1024.0;
            status.ignore(256, '\n');
        }
        const double cap = std::max(0.0, static_cast<double>(limit.rlim_cur) - mapped);
        available = available ? std::min(*available, cap) : cap;
    }
    return available;
}

} // namespace sph
