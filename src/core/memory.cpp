#include "lvdot/core/memory.hpp"

// Any C library header defines __GLIBC__ (through <features.h>); without one before the
// check below, the tuning compiles to nothing.
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace lvdot {

bool keepFreedMemory() {
#if defined(__GLIBC__)
  // mallopt returns 1 on success.
  return mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024) == 1 &&
         mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024) == 1;
#else
  return false;
#endif
}

}  // namespace lvdot
