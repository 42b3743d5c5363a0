#pragma once
// OpenFOAM's time directory names: the time with timePrecision significant digits,
// no trailing zeros (0, 0.05, 0.1, 1, 1e-05).

#include <optional>
#include <string>

namespace sph {

std::string timeName(double time, int precision);

/// The time a directory's name stands for, if it is a time directory's: a non-negative
/// decimal number as timeName writes them (digits, one optional point, an optional exponent
/// e or E with its sign), finite and not an underflow (1e-400). Not hexadecimal (0x10), not
/// signed (-1, +1), not inf or nan.
std::optional<double> timeOfName(const std::string& name);

} // namespace sph
