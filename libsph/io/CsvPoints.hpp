#pragma once
// Particle positions from a CSV file: one particle a row, "x,y" (2D) or "x,y,z" (3D);
// an optional header row, blank rows and rows starting with '#' are skipped.

#include "core/Vector.hpp"

#include <filesystem>
#include <vector>

namespace sph {

/// Throws InputError naming the file and the row for a row that is not `dim` numbers.
std::vector<Vec3> readCsvPoints(const std::filesystem::path& file, int dim);

} // namespace sph
