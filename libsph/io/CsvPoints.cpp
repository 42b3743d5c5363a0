#include "io/CsvPoints.hpp"

#include "core/Error.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace sph {

namespace {
bool parseNumber(std::string s, double& v) {
    const auto b = s.find_first_not_of(" \t\r");
    const auto e = s.find_last_not_of(" \t\r");
    if (b == std::string::npos) return false;
    s = s.substr(b, e - b + 1);
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(v);
}
} // namespace

std::vector<Vec3> readCsvPoints(const std::filesystem::path& file, int dim) {
    const std::string name = file.string();
    std::ifstream in(file);
    if (!in) throw InputError(name, 0, "", "particle file not found or not readable");
    std::vector<Vec3> points;
    std::string row;
    int line = 0;
    bool firstData = true;
    while (std::getline(in, row)) {
        ++line;
        if (row.find_first_not_of(" \t\r") == std::string::npos || row[0] == '#') continue;
        std::vector<std::string> cells;
        std::stringstream ss(row);
        for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
        Vec3 p = Vec3::Zero();
        bool ok = static_cast<int>(cells.size()) == dim;
        for (int k = 0; ok && k < dim; ++k) ok = parseNumber(cells[k], p[k]);
        if (!ok) {
            double dummy;
            if (firstData && !cells.empty() && !parseNumber(cells[0], dummy)) {
                firstData = false; // a header row such as "x,y,z"
                continue;
            }
            throw InputError(name, line, "",
                             "row " + std::to_string(line) + " is not " + std::to_string(dim) +
                                 " comma-separated numbers (" + (dim == 2 ? "x,y" : "x,y,z") +
                                 "): '" + row + "'");
        }
        firstData = false;
        points.push_back(p);
    }
    if (points.empty()) throw InputError(name, 0, "", "the file holds no particles");
    return points;
}

} // namespace sph
