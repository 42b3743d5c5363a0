#include "io/PvtpFile.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

#include <algorithm>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

namespace sph {

namespace fs = std::filesystem;

std::string processorDirectory(int rank) {
    return "processor" + std::to_string(rank);
}

void writePvtp(const fs::path& file, const std::vector<std::string>& pieces) {
    // The arrays of writeVtp, by name and type: ParaView checks each piece against them.
    std::string out =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n"
        "  <PPolyData GhostLevel=\"0\">\n"
        "    <PPointData Scalars=\"pressure\" Vectors=\"velocity\">\n"
        "      <PDataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\"/>\n"
        "      <PDataArray type=\"Float64\" Name=\"pressure\"/>\n"
        "      <PDataArray type=\"Float64\" Name=\"density\"/>\n"
        "      <PDataArray type=\"Float64\" Name=\"mass\"/>\n"
        "      <PDataArray type=\"Int64\" Name=\"id\"/>\n"
        "    </PPointData>\n"
        "    <PPoints>\n"
        "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
        "    </PPoints>\n";
    for (const std::string& p : pieces) out += "    <Piece Source=\"" + p + "\"/>\n";
    out += "  </PPolyData>\n</VTKFile>\n";
    writeFileAtomically(file, out);
}

std::vector<fs::path> pvtpPieces(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string(), 0, "", "parallel particle file not found");
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    if (s.find("type=\"PPolyData\"") == std::string::npos ||
        s.find("</VTKFile>") == std::string::npos)
        throw InputError(file.string(), 0, "", "not a whole VTK parallel PolyData (.pvtp) file");
    std::vector<fs::path> pieces;
    static const std::regex source("<Piece\\s+Source=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), source); it != std::sregex_iterator();
         ++it)
        pieces.push_back(file.parent_path() / (*it)[1].str());
    if (pieces.empty()) throw InputError(file.string(), 0, "", "the file names no pieces");
    return pieces;
}

VtpParticles readPvtp(const fs::path& file, double maxPoints, const KeepParticle& keep) {
    VtpParticles all;
    for (const fs::path& pieceFile : pvtpPieces(file)) {
        const fs::path piece = pieceFile.lexically_normal();
        VtpParticles p = readVtp(piece, maxPoints - static_cast<double>(all.inFile), true, keep);
        const std::size_t n = p.points.size();
        all.inFile += p.inFile;
        if (p.velocity.size() != n || p.pressure.size() != n || p.density.size() != n ||
            p.mass.size() != n || p.id.size() != n)
            throw InputError(piece.string(), 0, "",
                             "the piece lacks velocity, pressure, density, mass or id");
        const auto append = [](auto& to, const auto& from) {
            to.insert(to.end(), from.begin(), from.end());
        };
        append(all.points, p.points);
        append(all.velocity, p.velocity);
        append(all.pressure, p.pressure);
        append(all.density, p.density);
        append(all.mass, p.mass);
        append(all.id, p.id);
        if (p.hasTime) {
            all.hasTime = true;
            all.time = p.time;
        }
        if (p.deltaT > 0.0) all.deltaT = p.deltaT;
        all.timeIndex = std::max(all.timeIndex, p.timeIndex);
    }
    // As for a serial file of no points, which no reader takes (readVtp).
    if (all.inFile == 0) throw InputError(file.string(), 0, "", "its pieces hold no points");
    return all;
}

std::vector<fs::path> timeDirectorySetFiles(const fs::path& dir, const std::string& set) {
    const fs::path serial = dir / (set + ".vtp");
    std::error_code ec;
    if (fs::exists(serial, ec) || !fs::exists(dir / (set + ".pvtp"), ec)) return {serial};
    std::vector<fs::path> pieces = pvtpPieces(dir / (set + ".pvtp"));
    for (fs::path& p : pieces) p = p.lexically_normal();
    return pieces;
}

VtpParticles readTimeDirectorySet(const fs::path& dir, const std::string& set, double maxPoints,
                                  const KeepParticle& keep) {
    const fs::path serial = dir / (set + ".vtp");
    std::error_code ec;
    if (fs::exists(serial, ec) || !fs::exists(dir / (set + ".pvtp"), ec))
        return readVtp(serial, maxPoints, false, keep);
    return readPvtp(dir / (set + ".pvtp"), maxPoints, keep);
}

} // namespace sph
