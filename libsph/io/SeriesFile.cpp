#include "io/SeriesFile.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace sph {

SeriesFile::SeriesFile(std::filesystem::path file, std::vector<std::string> setNames)
    : file_(std::move(file)), setNames_(std::move(setNames)) {}

void SeriesFile::add(double time, const std::string& timeName) {
    // A run restarted from an earlier time drops the entries beyond it.
    std::erase_if(times_, [&](const auto& t) { return t.first >= time; });
    times_.emplace_back(time, timeName);
    rewrite();
}

void SeriesFile::rewrite() const {
    std::filesystem::path tmp = file_;
    tmp += ".tmp";
    {
        std::ofstream out(tmp);
        out << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
            << "  <Collection>\n";
        for (const auto& [time, name] : times_) {
            char t[64];
            std::snprintf(t, sizeof t, "%.12g", time);
            for (std::size_t k = 0; k < setNames_.size(); ++k)
                out << "    <DataSet timestep=\"" << t << "\" part=\"" << k << "\" name=\""
                    << setNames_[k] << "\" file=\"" << name << "/" << setNames_[k] << ".vtp\"/>\n";
        }
        out << "  </Collection>\n</VTKFile>\n";
        if (!out) throw SimulationError("cannot write " + tmp.string());
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file_, ec);
    if (ec) throw SimulationError("cannot write " + file_.string() + ": " + ec.message());
}

} // namespace sph
