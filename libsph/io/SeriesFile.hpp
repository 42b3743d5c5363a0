#pragma once
// The ParaView collection (.pvd) at the case root that lists every written time and particle
// set, so the whole run opens in one click. It is rewritten whole (io/AtomicFile.hpp) after
// every write, so ParaView can open a run that is still going; names are XML-escaped.

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

class SeriesFile {
public:
    SeriesFile(std::filesystem::path file, std::vector<std::string> setNames);

    /// Add a written time whose files are <timeName>/<set><extension> (.vtp, or a parallel
    /// run's .pvtp), replacing an entry of the same time, and rewrite the file.
    void add(double time, const std::string& timeName, const std::string& extension = ".vtp");
    /// List exactly these (time, time name) entries, written once: what a restart found on disk
    /// (each a .vtp where its directory has one, else a .pvtp).
    void reset(const std::vector<std::pair<double, std::string>>& times);
    /// Drop the entry of this time name (purgeWrite) and rewrite the file.
    void remove(const std::string& timeName);

    const std::filesystem::path& path() const { return file_; }

private:
    void rewrite() const;

    std::filesystem::path file_;
    std::vector<std::string> setNames_;
    struct Entry {
        double time;
        std::string name, extension;
        bool operator<(const Entry& o) const { return time < o.time; }
    };
    std::vector<Entry> times_;
};

} // namespace sph
