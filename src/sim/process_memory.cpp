#include "sim/process_memory.hpp"

// Under AddressSanitizer malloc is its allocator (mallopt is a no-op there), and a 32 MB block
// would cost 4 MB of shadow writes in every process: no reserve.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SEATSIM_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SEATSIM_ASAN 1
#endif

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#endif

namespace seatsim {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  constexpr int kLimit = 256 * 1024 * 1024;  // bytes: above any one run's blocks
  mallopt(M_MMAP_THRESHOLD, kLimit);
  mallopt(M_TRIM_THRESHOLD, kLimit);
  // The heap's next 32 MB advised for transparent huge pages (process_memory.hpp says why): a
  // block that size now comes from the heap (brk), its 2 MB-aligned inside is advised, and
  // freeing it leaves it at the heap's top (below the trim threshold) for the run's blocks. The
  // part below the first 2 MB boundary shares its huge-page extent with memory already in use,
  // so it would fault in 4 kB pages: a block that is never freed nor touched holds it. Only
  // address space until touched; with THP off ("never") madvise has no effect.
#if !defined(SEATSIM_ASAN)
  constexpr std::size_t kReserve = 32u << 20, kHuge = 2u << 20;
  if (void* block = std::malloc(kReserve)) {
    const auto start = reinterpret_cast<std::uintptr_t>(block);
    const std::uintptr_t begin = (start + kHuge - 1) & ~(kHuge - 1), end = (start + kReserve) & ~(kHuge - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    std::free(block);
    // The head [start, begin) less malloc's 16-byte chunk overhead, so the next block's memory
    // starts near the boundary.
    if (begin - start > 64) {
      [[maybe_unused]] static void* const head = std::malloc(begin - start - 32);
    }
  }
#endif
#endif
}

}  // namespace seatsim
