#include "io/SeriesFile.hpp"

#include "io/AtomicFile.hpp"

#include <algorithm>
#include <cstdio>

namespace sph {

namespace {
/// Text for an XML attribute value: & < > " ' as entities.
std::string xmlEscaped(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            out += c;
        }
    }
    return out;
}
} // namespace

SeriesFile::SeriesFile(std::filesystem::path file, std::vector<std::string> setNames)
    : file_(std::move(file)), setNames_(std::move(setNames)) {}

void SeriesFile::add(double time, const std::string& timeName, const std::string& extension) {
    // A run restarted from an earlier time drops the entries beyond it.
    std::erase_if(times_, [&](const Entry& t) { return t.time >= time; });
    times_.push_back({time, timeName, extension});
    rewrite();
}

void SeriesFile::reset(const std::vector<std::pair<double, std::string>>& times) {
    times_.clear();
    for (const auto& [time, name] : times) {
        std::error_code ec;
        const bool serial =
            setNames_.empty() ||
            std::filesystem::exists(file_.parent_path() / name / (setNames_[0] + ".vtp"), ec);
        times_.push_back({time, name, serial ? ".vtp" : ".pvtp"});
    }
    std::stable_sort(times_.begin(), times_.end());
    rewrite();
}

void SeriesFile::remove(const std::string& timeName) {
    std::erase_if(times_, [&](const Entry& t) { return t.name == timeName; });
    rewrite();
}

void SeriesFile::rewrite() const {
    std::string out = "<?xml version=\"1.0\"?>\n"
                      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                      "  <Collection>\n";
    for (const auto& [time, name, extension] : times_) {
        char t[64];
        std::snprintf(t, sizeof t, "%.12g", time);
        for (std::size_t k = 0; k < setNames_.size(); ++k) {
            const std::string set = xmlEscaped(setNames_[k]);
            out += "    <DataSet timestep=\"" + std::string(t) + "\" part=\"" + std::to_string(k) +
                   "\" name=\"" + set + "\" file=\"" + xmlEscaped(name) + "/" + set + extension +
                   "\"/>\n";
        }
    }
    out += "  </Collection>\n</VTKFile>\n";
    writeFileAtomically(file_, out);
}

} // namespace sph
