#pragma once
// How the C library gives memory back: every block of 256 KiB or more (a particle field of
// more than 32 768 particles, an exchange buffer, a VTK array) is mapped from the system on its
// own and unmapped when freed, so that what a run frees (the reader's positions, a repartition's
// buffers, a write's arrays) leaves its resident memory at once.
//
// glibc's own default starts there too but raises its threshold, up to 32 MiB, each time such a
// block is freed: after the first few, the fields of a parallel run's subdomain come from the
// heap, where a freed block stays resident and the heap fragments as the ghosts' fields grow
// and shrink. bench/AllrunMemory at dp 0.01 on 4 processes: a process's peak 189 MB with
// glibc's default, 178 MB with this (bench/README.md, "Memory per process"). The time loop
// allocates nothing, so nothing of a step is slower.

namespace sph {

/// Set the policy (a no-op where the C library is not glibc). Call first thing in main.
void returnFreedMemoryToTheSystem();

} // namespace sph
