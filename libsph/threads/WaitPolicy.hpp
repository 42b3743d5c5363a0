#pragma once
// How OpenMP's threads wait at the end of a parallel loop: sphFoam's default is a short spin,
// then sleep (GOMP_SPINCOUNT below), not libgomp's own default of spinning some 300 000 times
// first. With that default, on a machine where anything else runs, a waiting thread spins on a
// core that the thread it waits for needs. A short spin still catches the waits of a quiet
// machine, which are short; what is left of the cost of sharing cores, ThreadGovernor.hpp
// avoids by using fewer threads (bench/README.md has the measurements).
//
// libgomp reads its settings once, when the program is loaded, so the setting is made by
// running the program again with it in the environment, before anything else happens. A user's
// own OMP_WAIT_POLICY or GOMP_SPINCOUNT is kept as it is.

namespace sph {

/// The spin count sphFoam sets (GOMP_SPINCOUNT): libgomp's own when it has more threads than
/// cores, a few microseconds of spinning.
inline constexpr const char* defaultSpinCount = "1000";

/// If neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set, set GOMP_SPINCOUNT and execute the
/// program again (/proc/self/exe, the same arguments); returns only when nothing is to be done
/// or the program cannot be run again (it then goes on with libgomp's default). Call first
/// thing in main, before any OpenMP or MPI call.
void useShortSpinWait(char** argv);

} // namespace sph
