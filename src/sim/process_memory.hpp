#pragma once
// How the process keeps memory between runs (glibc malloc tuning).

namespace seatsim {

// A run allocates a few large blocks (the aircraft trajectory at 10 us: about 2.7 MB for 0.2 s;
// the output channels) and frees them at its end. By default glibc serves blocks above 128 kB
// by mmap and returns freed memory at the top of the heap to the system, so each run (each run of
// a sweep) faults the same pages in again: half of a sweep's per-run overhead and about a tenth
// of a cami-sled run (docs/performance.md, bench_sweep_overhead). Serving blocks up to 256 MB
// from the heap and keeping up to 256 MB of freed memory lets the next run reuse the pages. The
// peak footprint is unchanged (freed memory is reused, not added to). No effect on the results.
void keep_freed_memory_for_reuse();

}  // namespace seatsim
