#include "io/CsvPoints.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cctype>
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
/// A header cell is text, not a number gone wrong: it starts with a letter or '_' and is not
/// nan or inf in any case ("x", "Points:0"; not "nan", "1e-3x", "0.02;0.01").
bool isHeaderCell(std::string s) {
    const auto b = s.find_first_not_of(" \t\r\"");
    if (b == std::string::npos) return false;
    s = s.substr(b);
    if (!std::isalpha(static_cast<unsigned char>(s[0])) && s[0] != '_') return false;
    std::string lower;
    for (const char c : s)
        if (std::isalpha(static_cast<unsigned char>(c)))
            lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return lower != "nan" && lower != "inf" && lower != "infinity";
}
} // namespace

std::vector<std::vector<double>> readCsvTable(const std::filesystem::path& file, int columns,
                                              const std::string& columnNames) {
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) throw InputError(name, 0, "", "file not found");
    // Not a device or a pipe: /dev/zero would be read forever, a fifo would block.
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(name, 0, "", "not a regular file");
    std::ifstream in(file);
    if (!in) throw InputError(name, 0, "", "file not readable");
    std::vector<std::vector<double>> rows;
    std::string row;
    int line = 0;
    bool firstData = true;
    while (std::getline(in, row)) {
        ++line;
        // A UTF-8 byte-order mark, which spreadsheets write at the start: not data.
        if (line == 1 && row.rfind("\xEF\xBB\xBF", 0) == 0) row.erase(0, 3);
        if (row.find_first_not_of(" \t\r") == std::string::npos || row[0] == '#') continue;
        std::vector<std::string> cells;
        std::stringstream ss(row);
        for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
        std::vector<double> values(columns);
        bool ok = static_cast<int>(cells.size()) == columns;
        for (int k = 0; ok && k < columns; ++k) ok = parseNumber(cells[k], values[k]);
        if (!ok) {
            if (firstData && !cells.empty() &&
                std::all_of(cells.begin(), cells.end(), isHeaderCell)) {
                firstData = false; // a header row such as "x,y,z"
                continue;
            }
            throw InputError(name, line, "",
                             "row " + std::to_string(line) + " is not " + std::to_string(columns) +
                                 " comma-separated numbers (" + columnNames + "): '" + row + "'");
        }
        firstData = false;
        rows.push_back(std::move(values));
    }
    if (rows.empty()) throw InputError(name, 0, "", "the file holds no rows of numbers");
    return rows;
}

std::vector<Vec3> readCsvPoints(const std::filesystem::path& file, int dim) {
    std::vector<Vec3> points;
    try {
        for (const auto& r : readCsvTable(file, dim, dim == 2 ? "x,y" : "x,y,z"))
            points.emplace_back(r[0], r[1], dim == 3 ? r[2] : 0.0);
    } catch (const InputError& e) {
        if (e.line() == 0 && std::string(e.what()).find("no rows") != std::string::npos)
            throw InputError(file.string(), 0, "", "the file holds no particles");
        throw;
    }
    return points;
}

} // namespace sph
