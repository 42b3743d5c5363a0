#pragma once
// The solver log on stdout, in the layout of an OpenFOAM solver's.

#include <filesystem>
#include <ostream>
#include <string>

namespace sph {

/// The header: Exec, Date, Time, Host, PID, Case, threads.
void printBanner(std::ostream& out, const std::string& exec, const std::filesystem::path& caseDir);

/// Seconds since the Unix epoch of the wall clock, and CPU seconds used by this process.
double clockTime();
double executionTime();
/// The OpenMP threads a parallel loop runs on (OMP_NUM_THREADS, or every core).
int threadCount();

} // namespace sph
