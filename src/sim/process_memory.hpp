#pragma once
// How the process keeps memory between runs (glibc malloc tuning).

namespace seatsim {

// A run allocates a few large blocks (the aircraft trajectory at 10 us: about 2.7 MB for 0.2 s;
// the output channels) and frees them at its end. By default glibc serves blocks above 128 kB
// by mmap and returns freed memory at the top of the heap to the system, so each run (each run of
// a sweep) faults the same pages in again: half of a sweep's per-run overhead and about a tenth
// of a cami-sled run (docs/performance.md, bench_sweep_overhead). Serving blocks up to 256 MB
// from the heap and keeping up to 256 MB of freed memory lets the next run reuse the pages. The
// peak footprint is unchanged (freed memory is reused, not added to).
// The first 32 MB of heap the run's blocks come from are also advised for transparent huge pages
// (MADV_HUGEPAGE; the kernel's THP mode "madvise" or "always"): on a virtual machine each 4 kB
// page touched for the first time costs 2-5 us (measured here: 1000 fresh pages in 1.9-2.3 ms,
// 4 MB in 1.7 ms as 4 kB pages and 0.6 ms as 2 MB pages), and a cami-sled run touches ~1400
// (aircraft trajectory, 20 kHz injury record, channel table, report); with the advice ~500.
// The heap pages then come 2 MB at a time: RSS may be up to 2 MB higher. No effect on the results.
void keep_freed_memory_for_reuse();

}  // namespace seatsim
