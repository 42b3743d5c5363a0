// sphBench: the speed of sphFoam's WCSPH step on the SPHERIC test 2 dam break in 3D (tank
// 3.22 x 1 x 1 m, water 1.228 x 1 x 0.55 m, a box obstacle; Kleefsman et al. 2005), with
// ghost-particle walls, the seed's support radius 2 dp, no output.
//   sphBench [--spacing dp ...] [--steps N] [--write-formats] [--continuity] [--kernel NAME]
//            [--ratio R] [--viscosity NAME] [--integrator NAME] [--recommended]
// Prints per spacing: particles (fluid, wall), steps, wall time, fluid particle-steps per
// second, neighbour pairs per second, the share of time per phase, threads, the peak memory
// per particle (getrusage), and the cost of writing one time directory (every set as a .vtp
// in the default encoding, binary, as the solver writes it) in steps. With --write-formats,
// then a table of every writeFormat and writeCompression: the time to write the time directory
// (the fastest of three), its size and bytes per particle. --continuity finds the density by
// continuity with Fourtakas et al.'s diffusion (delta 0.1) instead of the seed's summation;
// --kernel, --ratio (the support radius in spacings, 2 by default) and --viscosity (with the
// water's nu) choose the rest of the schemes; --recommended is the recommended 3D setup
// (--continuity --kernel wendlandC2 --ratio 3 --viscosity morris); --integrator, the time
// integrator (symplecticEuler by default; verlet takes the density rate in the accelerations'
// sweep).
// Run on purpose; CI does not.

#include "SphericDamBreak.hpp"
#include "core/MemoryPolicy.hpp"
#include "io/VtkParticleIO.hpp"
#include "simulation/Simulation.hpp"
#include "threads/ThreadGovernor.hpp"
#include "threads/WaitPolicy.hpp"
#include "time/TimeStep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <omp.h>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

using namespace sph;
using bench::Setup;
using bench::sphericDamBreak;

namespace {

/// Write every set of `sim` into `dir` as one time directory; returns the seconds it took.
double writeTimeDirectory(const Simulation& sim, const std::filesystem::path& dir,
                          VtpEncoding encoding, double dt) {
    std::filesystem::create_directories(dir);
    const auto start = std::chrono::steady_clock::now();
    for (const ParticleSet& set : sim.sets())
        writeVtp(set, dir / (set.name() + ".vtp"), sim.time(), encoding, dt);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::uintmax_t directorySize(const std::filesystem::path& dir) {
    std::uintmax_t bytes = 0;
    for (const auto& f : std::filesystem::directory_iterator(dir)) bytes += f.file_size();
    return bytes;
}

/// The time and size of one time directory in each encoding the solver can write.
void printWriteFormats(const Simulation& sim, const std::filesystem::path& dir, double dt,
                       double stepSeconds) {
    struct Row {
        const char* name;
        VtpEncoding encoding;
    };
    const Row rows[] = {{"ascii", {WriteFormat::ascii, false}},
                        {"binary", {WriteFormat::binary, false}},
                        {"binary+zlib", {WriteFormat::binary, true}},
                        {"appended", {WriteFormat::appended, false}},
                        {"appended+zlib", {WriteFormat::appended, true}}};
    const double n =
        static_cast<double>(sim.count(ParticleKind::fluid) + sim.count(ParticleKind::wall));
    std::printf("  %-14s %9s %9s %11s %10s\n", "format", "write[s]", "w/steps", "size[MB]",
                "B/particle");
    for (const Row& r : rows) {
        double best = 1e300;
        for (int k = 0; k < 3; ++k) {
            std::filesystem::remove_all(dir);
            best = std::min(best, writeTimeDirectory(sim, dir, r.encoding, dt));
        }
        const double bytes = static_cast<double>(directorySize(dir));
        std::printf("  %-14s %9.3f %9.1f %11.1f %10.1f\n", r.name, best, best / stepSeconds,
                    bytes / 1e6, bytes / n);
    }
    std::filesystem::remove_all(dir);
}

double peakMemoryBytes() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return 1024.0 * static_cast<double>(u.ru_maxrss); // ru_maxrss is in KiB on Linux
}

} // namespace

int main(int argc, char** argv) {
    useShortSpinWait(argv);         // as sphFoam: libgomp reads its settings as the program loads
    returnFreedMemoryToTheSystem(); // freed blocks leave the resident memory
    std::vector<double> spacings;
    int steps = 50;
    bool writeFormats = false;
    Setup setup;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--spacing" && i + 1 < argc) {
            while (i + 1 < argc && argv[i + 1][0] != '-') spacings.push_back(std::atof(argv[++i]));
        } else if (a == "--steps" && i + 1 < argc) {
            steps = std::atoi(argv[++i]);
        } else if (a == "--write-formats") {
            writeFormats = true;
        } else if (a == "--continuity") {
            setup.continuity = true;
        } else if (a == "--recommended") { // docs/validation.md's recommended 3D setup
            setup.continuity = true;
            setup.kernel = "wendlandC2";
            setup.viscosity = "morris";
            setup.ratio = 3.0;
        } else if (a == "--kernel" && i + 1 < argc) {
            setup.kernel = argv[++i];
        } else if (a == "--viscosity" && i + 1 < argc) {
            setup.viscosity = argv[++i];
        } else if (a == "--integrator" && i + 1 < argc) {
            setup.integrator = argv[++i];
        } else if (a == "--ratio" && i + 1 < argc) {
            setup.ratio = std::atof(argv[++i]);
        } else {
            std::fprintf(stderr, "usage: sphBench [--spacing dp ...] [--steps N] [--write-formats] "
                                 "[--continuity] [--kernel NAME] [--ratio R] [--viscosity NAME] "
                                 "[--integrator NAME] [--recommended]\n");
            return 1;
        }
    }
    if (spacings.empty()) spacings = {0.04, 0.025, 0.016};

    std::printf("%-8s %9s %9s %6s %8s %12s %12s %6s %6s %6s %6s %6s %4s %10s %7s %7s\n", "dp[m]",
                "fluid", "wall", "steps", "time[s]", "fluidPS/s", "pairs/s", "nbr%", "rho%",
                "wall%", "force%", "int%", "thr", "B/particle", "write[s]", "w/steps");
    for (const double dp : spacings) {
        Simulation sim(sphericDamBreak(dp, setup));
        const double neighbours = sim.meanNeighbourCount();
        const PhaseTimes before = sim.phaseTimes();
        const auto start = std::chrono::steady_clock::now();
        // The solver's own time control (no write time to land on, no end time).
        const double inf = std::numeric_limits<double>::infinity();
        // The threads as sphFoam chooses them (threads/ThreadGovernor.hpp).
        ThreadGovernor threads = ThreadGovernor::fromEnvironment();
        for (int s = 0; s < steps; ++s) threads.timed([&] { return sim.advance(inf, inf); });
        const double dt = sim.previousDeltaT();
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const PhaseTimes t = sim.phaseTimes();
        const double phases[] = {t.neighbourSearch - before.neighbourSearch,
                                 t.density - before.density, t.walls - before.walls,
                                 t.forces - before.forces, t.integration - before.integration};
        const double nFluid = static_cast<double>(sim.count(ParticleKind::fluid));
        const double nAll = nFluid + static_cast<double>(sim.count(ParticleKind::wall));
        std::printf("%-8g %9.0f %9.0f %6d %8.2f %12.3e %12.3e", dp, nFluid, nAll - nFluid, steps,
                    seconds, nFluid * steps / seconds, neighbours * nFluid * steps / seconds);
        for (double p : phases) std::printf(" %6.1f", 100.0 * p / seconds);
        const double memory = peakMemoryBytes() / nAll; // before writing: VTK's copies are not
                                                        // the solver's memory
        // One time directory in the default encoding, as TimeLoop writes it.
        const auto dir =
            std::filesystem::temp_directory_path() / ("sphBench-" + std::to_string(::getpid()));
        const double write = writeTimeDirectory(sim, dir, VtpEncoding{}, dt);
        std::filesystem::remove_all(dir);
        std::printf(" %4d %10.0f %8.3f %7.1f\n", omp_get_max_threads(), memory, write,
                    write / (seconds / steps));
        if (writeFormats) printWriteFormats(sim, dir, dt, seconds / steps);
    }
}
