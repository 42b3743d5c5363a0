// libFuzzer target on the case reader (bin/fuzzCheck runs it).
//
// The input is one file of a small, valid case: its first byte picks which (controlDict,
// sphSchemes, physicalProperties, g, particleProperties, particles, a CSV particle file, a CSV
// motion table), the rest is the file's text; the other files stay as in the base case below.
// sph::readCase then reads the whole case, as the solver does. Rejecting the input with an
// sph::InputError is the expected outcome; any other exception escapes and is reported as a
// crash, as are a sanitizer report, a leak, a timeout and running out of memory.

#include "case/CaseConfig.hpp"
#include "core/Error.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct CaseFile {
    const char* path;
    const char* text;
};

// 5 x 10 water particles in a tank, 2 more from a CSV file, walls moved by a motion table.
const std::array<CaseFile, 8> baseCase = {{
    {"system/controlDict.yaml", "endTime: 1\ndeltaT: 1.0e-4\nwriteInterval: 0.1\n"
                                "functions:\n  p:\n    type: probes\n"
                                "    probeLocations: [[0.05, 0.01]]\n    frame: walls\n"},
    {"system/sphSchemes.yaml", "kernel: cubicSpline\nviscosity: {model: artificial}\n"},
    {"constant/physicalProperties.yaml", "rho0: 1000\nequationOfState:\n  c0: 20\n"},
    {"constant/g.yaml", "value: [0, -9.81]\n"},
    {"constant/particleProperties.yaml", "dimension: 2\nspacing: 0.01\n"},
    {"0/particles.yaml", "water:\n  type: fluid\n  shapes:\n"
                         "    - box: {min: [0, 0], max: [0.05, 0.1]}\n"
                         "drops:\n  type: fluid\n  shapes:\n    - file: constant/points.csv\n"
                         "walls:\n  type: wall\n  motion: {table: constant/motion.csv}\n"
                         "  shapes:\n    - boxWalls: {min: [0, 0], max: [0.1, 0.1]}\n"},
    {"constant/points.csv", "x,y\n0.075,0.005\n0.085,0.005\n"},
    {"constant/motion.csv", "t,dx,dy,angle\n0,0,0,0\n1,0.01,0,1\n"},
}};

// Small enough that no input can fill the memory (-rss_limit_mb) or take seconds.
const sph::ReadLimits limits{1.0e5, "the fuzz target's 1e5"};

fs::path caseDir;

void writeFile(const fs::path& file, const char* data, std::size_t size) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(data, static_cast<std::streamsize>(size));
}

void writeBase(std::size_t k) {
    const std::string text = baseCase[k].text;
    writeFile(caseDir / baseCase[k].path, text.data(), text.size());
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    caseDir = fs::temp_directory_path() / ("sphFoam-fuzz-" + std::to_string(::getpid()));
    for (const char* d : {"system", "constant", "0"}) fs::create_directories(caseDir / d);
    for (std::size_t k = 0; k < baseCase.size(); ++k) writeBase(k);
    std::atexit([] {
        std::error_code ec;
        fs::remove_all(caseDir, ec);
    });
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::size_t k = data[0] % baseCase.size();
    writeFile(caseDir / baseCase[k].path, reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        const sph::CaseConfig c = sph::readCase(caseDir, limits);
    } catch (const sph::InputError&) {
        // the expected outcome for a broken case
    }
    writeBase(k);
    return 0;
}
