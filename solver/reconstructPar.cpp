// reconstructPar: a parallel run's time directories merged into serial ones, as OpenFOAM's.
//   reconstructPar [-case DIR] [-time RANGE | -latestTime] [-help]
// The work is in libsph (simulation/DecomposeReconstruct.hpp); this reads the options.

#include "core/Error.hpp"
#include "core/MemoryPolicy.hpp"
#include "io/AtomicFile.hpp"
#include "io/CaseLock.hpp"
#include "simulation/DecomposeReconstruct.hpp"

#include <filesystem>
#include <iostream>
#include <new>
#include <string>

namespace {

void printUsage(std::ostream& out) {
    out << "Usage: reconstructPar [OPTIONS]\n"
           "Merges each parallel time directory of a case (<time>/<set>.pvtp and the pieces\n"
           "processor<N>/<time>/<set>.vtp it names) into <time>/<set>.vtp, particles in id\n"
           "order, as a serial sphFoam writes it: a serial run restarts from it and every\n"
           "ParaView opens it. Then rewrites <case>.pvd to name the .vtp files. The processor\n"
           "directories are left as they are.\n\n"
           "Options:\n"
           "  -case <dir>     Case directory (default: the current directory)\n"
           "  -time <range>   The times to reconstruct, t, a:b, a: or :b (default: all)\n"
           "  -latestTime     The latest parallel time only\n"
           "  -help           Print this usage and exit\n\n"
           "Exit status: 0 done (or nothing to do), 1 bad input (a missing or broken piece:\n"
           "nothing is written; a -time or -latestTime that selects no parallel time), 4 a\n"
           "file could not be written, 5 the case is in use.\n";
}

} // namespace

int main(int argc, char** argv) {
    sph::reportFileSizeLimitsAsWriteErrors(); // ulimit -f: exit 4 naming the file, not SIGXFSZ
    sph::returnFreedMemoryToTheSystem();      // a set at a time: each set's arrays leave
    std::filesystem::path caseDir = ".";
    sph::TimeSelection selection;
    bool selected = false;
    auto fatal = [](const std::string& what) {
        std::cerr << "--> FOAM FATAL ERROR: " << what << "\n";
        return 1;
    };
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-help" || a == "--help" || a == "-h") {
            printUsage(std::cout);
            return 0;
        } else if (a == "-case") {
            if (i + 1 >= argc) return fatal("-case needs a directory");
            caseDir = argv[++i];
        } else if (a == "-latestTime" || a == "-time") {
            if (selected) return fatal("give one of -time and -latestTime, once");
            selected = true;
            if (a == "-latestTime") {
                selection.latestOnly = true;
            } else if (i + 1 >= argc || !sph::parseTimeSelection(argv[++i], selection)) {
                return fatal("-time needs a time or a range: 0.5, 0.1:0.3, 0.2: or :0.4");
            }
        } else {
            std::cerr << "--> FOAM FATAL ERROR: unknown option '" << a << "'\n\n";
            printUsage(std::cerr);
            return 1;
        }
    }

    try {
        sph::requireCaseDirectory(caseDir);
        // Not under a running sphFoam, which rewrites the series file at each write.
        const sph::CaseLock lock(caseDir);
        sph::reconstructPar(caseDir, selection, std::cout);
        std::cout << "End\n";
        return 0;
    } catch (const sph::InputError& e) {
        std::cerr << "\n--> FOAM FATAL IO ERROR:\n" << e.what() << "\n";
        return 1;
    } catch (const sph::WriteError& e) {
        std::cerr << "\n--> FOAM FATAL ERROR:\n"
                  << e.what()
                  << "\nThe time directory being written is left as it was; free space (or "
                     "lift the limit) and run reconstructPar again.\n";
        return 4;
    } catch (const sph::CaseLockedError& e) {
        std::cerr << "\n--> FOAM FATAL ERROR:\n" << e.what() << "\n";
        return 5;
    } catch (const std::bad_alloc&) {
        std::cerr << "\n--> FOAM FATAL ERROR:\nout of memory: reconstructPar holds one time "
                     "directory of the case at a time\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "\n--> FOAM FATAL ERROR:\n" << e.what() << "\n";
        return 3;
    }
}
