#include "threads/WaitPolicy.hpp"

#include <cstdlib>
#include <unistd.h>

namespace sph {

void useShortSpinWait(char** argv) {
    if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
    if (::setenv("GOMP_SPINCOUNT", defaultSpinCount, 0) != 0) return;
    ::execv("/proc/self/exe", argv); // returns only if it failed: go on as we are
}

} // namespace sph
