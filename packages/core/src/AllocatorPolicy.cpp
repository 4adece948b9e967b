#include "grainbridge/core/AllocatorPolicy.hpp"

#include <cstdlib>
#include <initializer_list>
#include <limits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace grainbridge {

bool reuseFreedMemory() {
#if defined(__GLIBC__)
  for (const char* name : {"MALLOC_MMAP_MAX_", "MALLOC_TRIM_THRESHOLD_", "MALLOC_MMAP_THRESHOLD_",
                           "GRAINBRIDGE_DEFAULT_MALLOC"})
    if (std::getenv(name) != nullptr) return false;
  const bool noMmap = mallopt(M_MMAP_MAX, 0) == 1;
  const bool noTrim = mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max()) == 1;
  return noMmap && noTrim;
#else
  return false;
#endif
}

}  // namespace grainbridge
