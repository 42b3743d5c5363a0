#include "core/TimeName.hpp"

#include <cmath>
#include <cstdio>

namespace sph {

std::string timeName(double time, int precision) {
    if (std::abs(time) < 1e-300) return "0";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, time);
    return buf;
}

} // namespace sph
