#include "core/MemoryPolicy.hpp"

#include <cstdlib> // defines __GLIBC__ where the C library is glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace sph {

void returnFreedMemoryToTheSystem() {
#if defined(__GLIBC__)
    constexpr int threshold = 256 * 1024; // bytes: a fixed threshold also fixes the trim's
    mallopt(M_MMAP_THRESHOLD, threshold);
#endif
}

} // namespace sph
