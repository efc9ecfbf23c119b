#include "sim/process_memory.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace seatsim {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  constexpr int kLimit = 256 * 1024 * 1024;  // bytes: above any one run's blocks
  mallopt(M_MMAP_THRESHOLD, kLimit);
  mallopt(M_TRIM_THRESHOLD, kLimit);
#endif
}

}  // namespace seatsim
