#include "core/TimeName.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sph {

std::string timeName(double time, int precision) {
    if (std::abs(time) < 1e-300) return "0";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, time);
    return buf;
}

std::optional<double> timeOfName(const std::string& name) {
    std::size_t i = 0, digits = 0, nonZero = 0;
    const auto isDigit = [&](std::size_t k) {
        return k < name.size() && std::isdigit(static_cast<unsigned char>(name[k]));
    };
    for (; isDigit(i); ++i, ++digits) nonZero += name[i] != '0';
    if (i < name.size() && name[i] == '.')
        for (++i; isDigit(i); ++i, ++digits) nonZero += name[i] != '0';
    if (digits == 0) return std::nullopt;
    if (i < name.size() && (name[i] == 'e' || name[i] == 'E')) {
        ++i;
        if (i < name.size() && (name[i] == '+' || name[i] == '-')) ++i;
        if (!isDigit(i)) return std::nullopt;
        while (isDigit(i)) ++i;
    }
    if (i != name.size()) return std::nullopt;
    const double t = std::strtod(name.c_str(), nullptr);
    if (!std::isfinite(t) || (t == 0.0 && nonZero > 0)) return std::nullopt;
    return t;
}

} // namespace sph
