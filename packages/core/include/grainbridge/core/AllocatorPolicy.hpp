#pragma once
/// \file AllocatorPolicy.hpp
/// \brief The process's heap policy: large work buffers are reused instead of being mapped and
/// unmapped (and page-faulted) again for every linear solve.

namespace grainbridge {

/// \brief Keeps freed memory in the heap for reuse (glibc malloc).
///
/// Every Newton iteration builds a new factorization or preconditioner (Amesos2 KLU2: the CCS
/// copy, L and U; Ifpack2 RILUK: L and U), and Kokkos zero-fills each new View. By default glibc
/// serves blocks above its mmap threshold (128 KiB, adapting up to 32 MiB) with fresh mmap()ed
/// pages, so each of those buffers is page-faulted and zeroed again in every iteration: measured
/// (docs/performance.md, "Cost growth") a third of a KLU2 setup at 1e5 dofs was kernel page-fault
/// handling. With mmap disabled (M_MMAP_MAX = 0) and trimming only above 2 GiB (the largest value mallopt takes), freed blocks
/// stay in the heap and the next solve reuses them; the resident set does not shrink after a
/// peak (summary.json's peak_memory_mib is unchanged, it is the high-water mark).
///
/// Called first thing by the drivers. Does nothing if the user set glibc's own variables
/// (MALLOC_MMAP_MAX_, MALLOC_TRIM_THRESHOLD_, MALLOC_MMAP_THRESHOLD_) or
/// GRAINBRIDGE_DEFAULT_MALLOC=1, and nothing on a C library other than glibc. Returns whether
/// the policy was applied.
bool reuseFreedMemory();

}  // namespace grainbridge
