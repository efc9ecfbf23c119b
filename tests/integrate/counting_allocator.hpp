#pragma once
// Test-only: a count of heap allocations in this test program (counting_allocator.cpp
// replaces the global operator new and, on glibc, malloc, through which Eigen allocates).

namespace seatsim::test {

long allocation_count();
// False when malloc cannot be counted (not glibc, or under AddressSanitizer, which owns malloc).
bool malloc_is_counted();

}  // namespace seatsim::test
