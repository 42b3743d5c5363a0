// parallelBench: the speed of a parallel run (MPI processes, each with its OpenMP threads) on
// the SPHERIC test 2 dam break in 3D (bench/SphericDamBreak.hpp), and what the processes
// exchange: ghosts, migrated particles and bytes per step.
//   mpirun -np P parallelBench [--spacing dp] [--steps N] [--n nx ny nz] [--maxMemoryImbalance b]
//                              [--recommended]
// --n: the hierarchical cuts (default P x 1 x 1: the tank is long in x); --maxMemoryImbalance:
// decomposeParDict's bound on the particles (default 0.1; 10: the work alone); --recommended: the
// recommended 3D schemes (Wendland C2 at 3 dp, continuity with Fourtakas diffusion, the water's
// viscosity) instead of the seed's. Prints one line (the master's): processes, threads, fluid
// and wall particles, steps, wall time, fluid particle-steps per second (all processes), the
// halo's share of a step (the largest process's), ghosts per process (mean and largest) and per
// owned particle, particles migrated and megabytes sent per process per step, the work
// imbalance, and the peak memory per particle (the largest process's resident memory over its
// owned particles). Run on purpose; CI does not.

#include "SphericDamBreak.hpp"
#include "core/MemoryPolicy.hpp"
#include "parallel/Communicator.hpp"
#include "simulation/Simulation.hpp"
#include "threads/WaitPolicy.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <omp.h>
#include <string>
#include <sys/resource.h>

using namespace sph;

int main(int argc, char** argv) {
    useShortSpinWait(argv);         // as sphFoam: libgomp reads its settings as the program loads
    returnFreedMemoryToTheSystem(); // freed blocks leave the resident memory
    const MpiSession mpi(argc, argv);
    const Communicator comm = Communicator::world();
    double dp = 0.025;
    int steps = 30;
    std::array<int, 3> n{comm.size(), 1, 1};
    bench::Setup setup;
    double memoryBound = DecompositionConfig{}.maxMemoryImbalance;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--spacing" && i + 1 < argc) {
            dp = std::atof(argv[++i]);
        } else if (a == "--steps" && i + 1 < argc) {
            steps = std::atoi(argv[++i]);
        } else if (a == "--n" && i + 3 < argc) {
            for (int k = 0; k < 3; ++k) n[k] = std::atoi(argv[++i]);
        } else if (a == "--maxMemoryImbalance" && i + 1 < argc) {
            memoryBound = std::atof(argv[++i]);
        } else if (a == "--recommended") {
            setup = {true, "wendlandC2", "laplacian", 3.0};
        } else {
            if (comm.master())
                std::fprintf(stderr, "usage: mpirun -np P parallelBench [--spacing dp] [--steps N] "
                                     "[--n nx ny nz] [--maxMemoryImbalance b] [--recommended]\n");
            return 1;
        }
    }
    CaseConfig config = bench::sphericDamBreak(dp, setup);
    if (comm.parallel()) {
        DecompositionConfig d;
        d.numberOfSubdomains = comm.size();
        d.method = DecompositionConfig::Method::hierarchical;
        d.n = n;
        d.maxMemoryImbalance = memoryBound;
        if (n[0] * n[1] * n[2] != comm.size()) {
            if (comm.master()) std::fprintf(stderr, "--n makes another number of subdomains\n");
            return 1;
        }
        config.decomposition = d;
    }
    Simulation sim(config, comm);
    const double inf = std::numeric_limits<double>::infinity();
    sim.advance(inf, inf); // one step to settle the lists' storage
    const PhaseTimes before = sim.phaseTimes();
    const HaloTraffic trafficBefore = sim.haloTraffic();
    comm.barrier();
    const auto start = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) sim.advance(inf, inf);
    comm.barrier();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    double owned = 0.0;
    for (const ParticleSet& s : sim.sets()) owned += static_cast<double>(s.owned());
    double ghosts = 0.0;
    for (const ParticleSet& s : sim.sets()) ghosts += static_cast<double>(s.ghosts());
    const HaloTraffic& t = sim.haloTraffic();
    const double migrated = static_cast<double>(t.migrated - trafficBefore.migrated) / steps;
    const double bytes = (t.bytesSent - trafficBefore.bytesSent) / steps;
    const double halo = (sim.phaseTimes().halo - before.halo) / seconds;
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const double memory = 1024.0 * static_cast<double>(u.ru_maxrss) / std::max(owned, 1.0);
    const Imbalance imbalance = sim.imbalance();
    const double fluid = static_cast<double>(sim.count(ParticleKind::fluid));
    const double wall = static_cast<double>(sim.count(ParticleKind::wall));
    const double P = comm.size();
    const double ghostsMean = comm.sum(ghosts) / P, ghostsMax = comm.max(ghosts);
    const double ownedSum = comm.sum(owned);
    const double migratedMean = comm.sum(migrated) / P, bytesMean = comm.sum(bytes) / P;
    const double bytesMax = comm.max(bytes), haloMax = comm.max(halo);
    const double memoryMax = comm.max(memory);
    if (!comm.master()) return 0;
    std::printf("%5s %4s %9s %9s %6s %8s %12s %6s %9s %9s %8s %9s %9s %9s %6s %8s %10s\n", "procs",
                "thr", "fluid", "wall", "steps", "time[s]", "fluidPS/s", "halo%", "ghosts",
                "ghostMax", "ghost/own", "migr/step", "MB/step", "MBmax/step", "imbal", "memImbal",
                "B/particle");
    std::printf("%5d %4d %9.0f %9.0f %6d %8.2f %12.3e %6.1f %9.0f %9.0f %8.3f %9.1f %9.3f %9.3f "
                "%6.3f %8.3f %10.0f\n",
                comm.size(), omp_get_max_threads(), fluid, wall, steps, seconds,
                fluid * steps / seconds, 100.0 * haloMax, ghostsMean, ghostsMax,
                ghostsMean / (ownedSum / P), migratedMean, bytesMean / 1e6, bytesMax / 1e6,
                imbalance.work, imbalance.memory, memoryMax);
    return 0;
}
