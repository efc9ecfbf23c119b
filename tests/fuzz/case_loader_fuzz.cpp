// libFuzzer target for the case-file loader (issue 11): parse_case + compile_model on arbitrary
// bytes. Built only with -DSEATSIM_FUZZ=ON and clang (`make test` runs it for 60 s on a copy of
// tests/fuzz/corpus/ in the sanitizer build folder). A crash it finds goes into
// tests/fuzz/regressions/, which tests/io/fuzz_regression_test.cpp replays in every build.
#include <cstddef>
#include <cstdint>

#include "load_case_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  seatsim::load_case_input(data, size);
  return 0;
}
