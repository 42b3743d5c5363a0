#pragma once
// Particle positions from a CSV file: one particle a row, "x,y" (2D) or "x,y,z" (3D);
// an optional header row, blank rows and rows starting with '#' are skipped.

#include "core/Vector.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

/// Rows of exactly `columns` comma-separated numbers, with the same rules; `columnNames`
/// (such as "t,dx,dy,angle") goes into the message for a bad row.
std::vector<std::vector<double>> readCsvTable(const std::filesystem::path& file, int columns,
                                              const std::string& columnNames);

/// Throws InputError naming the file and the row for a row that is not `dim` numbers.
std::vector<Vec3> readCsvPoints(const std::filesystem::path& file, int dim);

} // namespace sph
