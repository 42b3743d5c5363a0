#include "io/Log.hpp"

#include <chrono>
#include <ctime>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

namespace sph {

void printBanner(std::ostream& out, const std::string& exec, const std::filesystem::path& caseDir) {
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    const std::time_t now = std::time(nullptr);
    char date[64], time[64];
    std::strftime(date, sizeof date, "%b %d %Y", std::localtime(&now));
    std::strftime(time, sizeof time, "%H:%M:%S", std::localtime(&now));
    out << "/*---------------------------------------------------------------------------*\\\n"
        << "  sphFoam: weakly compressible SPH with ghost-particle walls\n"
        << "\\*---------------------------------------------------------------------------*/\n"
        << "Build  : " << __DATE__ << "\n"
        << "Exec   : " << exec << "\n"
        << "Date   : " << date << "\n"
        << "Time   : " << time << "\n"
        << "Host   : " << host << "\n"
        << "PID    : " << getpid() << "\n"
        << "Case   : " << std::filesystem::absolute(caseDir).lexically_normal().string() << "\n"
        << "nThreads : " << threadCount() << "\n"
        << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n";
}

double clockTime() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double executionTime() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

int threadCount() {
    return omp_get_max_threads();
}

} // namespace sph
