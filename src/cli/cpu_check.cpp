// Stops an AVX build (SEATSIM_AVX, CMakeLists.txt) on a processor without AVX with a message that
// says what to do, instead of an illegal-instruction signal somewhere in the first simulation.
// A constructor of the highest user priority, so it runs before the program's own static
// initialisers; this file is compiled without AVX and outside the unity batches (CMakeLists.txt).
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "version.hpp"

namespace seatsim::cpu_check {

__attribute__((constructor(101))) void require_instruction_set() {
#if defined(__x86_64__) || defined(__i386__)
  if (std::string_view(kInstructionSet) != "avx") return;
  __builtin_cpu_init();  // GCC: needed before __builtin_cpu_supports in a constructor
  if (__builtin_cpu_supports("avx")) return;
  std::fputs(
      "seatsim: this build uses AVX instructions and this processor has none; rebuild with\n"
      "  cmake -DSEATSIM_AVX=OFF (CMakeLists.txt, SEATSIM_AVX)\n",
      stderr);
  std::_Exit(1);
#endif
}

}  // namespace seatsim::cpu_check
