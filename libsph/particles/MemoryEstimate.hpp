#pragma once
// What a run needs in memory, estimated before anything is allocated, and what the machine
// can give: a case too large for it is refused with both figures instead of ending, minutes
// later, in a bare out-of-memory failure.

#include <optional>

namespace sph {

/// An upper estimate of the bytes a run holds per particle: its fields (22 arrays of 8 bytes),
/// the sorting and search scratch (half as much again), and its neighbour lists (4 bytes a
/// neighbour, half again for their growth) for the neighbours within a support of
/// `supportRatio` spacings in `dim` dimensions. bench/README.md measured 355 bytes at 3 dp in
/// 2D; this gives 450.
double estimatedBytesPerParticle(int dim, double supportRatio);

/// The memory this process may still take: /proc/meminfo's MemAvailable, or less under a
/// limit on the address space (ulimit -v); nullopt when neither is known.
std::optional<double> availableMemory();

} // namespace sph
