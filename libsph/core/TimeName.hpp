#pragma once
// OpenFOAM's time directory names: the time with timePrecision significant digits,
// no trailing zeros (0, 0.05, 0.1, 1, 1e-05).

#include <string>

namespace sph {

std::string timeName(double time, int precision);

} // namespace sph
